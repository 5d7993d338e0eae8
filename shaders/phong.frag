#version 450
// Phong shading, fragment stage: the Phong reflection model per pixel with the interpolated normal
// (re-normalised inside phong_terms); gamma-twice encodes it here, before the sRGB target does.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
#ifdef VKSHADE_FLAT_LIGHTING
layout(location = 2) flat in vec4 in_lighting[kLightingVaryings];
#endif
#ifdef VKSHADE_VERTEX_SPECULAR
layout(location = 6) in vec3 in_specular;  // the vertices' specular term, interpolated
#endif

layout(location = 0) out vec4 out_color;

void main() {
    // gl_FrontFacing follows the pipeline's front face, so a mirrored transform is handled too.
    vec3 n = (kTwoSided && !gl_FrontFacing) ? -in_normal : in_normal;
#ifdef VKSHADE_FLAT_LIGHTING
    Light light = unpack_light(in_lighting);
    Material material = unpack_material(in_lighting);
    vec3 view_pos = unpack_view_pos(in_lighting);
#else
    Light light = draw_light();
    Material material = draw_material();
    vec3 view_pos = frame.view_pos;
#endif
#ifdef VKSHADE_VERTEX_SPECULAR
    vec3 color = tinted(
        material, phong_terms(material, light, in_position, n, view_pos, kAmbient, kDiffuse, false),
        in_specular);
#else
    vec3 color = phong_reflection(material, light, in_position, n, view_pos);
#endif
    if (kMistake == kMistakeGammaTwice) {
        color = srgb_encode(color);
    }
    out_color = vec4(color, 1.0);
}
