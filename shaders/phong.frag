#version 450
// Phong shading, fragment stage: the lighting model per pixel with the interpolated normal
// (re-normalised inside phong_lighting); gamma-twice encodes it here, before the sRGB target does.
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
    Lighting lighting = unpack_lighting(in_lighting);
#else
    Lighting lighting = draw_lighting();
#endif
#ifdef VKSHADE_VERTEX_SPECULAR
    vec3 color = (lighting_terms(lighting, in_position, n, kAmbient, kDiffuse, false) + in_specular) *
                 lighting.object_color;
#else
    vec3 color = phong_lighting(lighting, in_position, n);
#endif
    if (kMistake == kMistakeGammaTwice) {
        color = srgb_encode(color);
    }
    out_color = vec4(color, 1.0);
}
