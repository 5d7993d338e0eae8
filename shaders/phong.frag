#version 450
// Phong shading, fragment stage: the lighting model per pixel with the interpolated normal
// (re-normalised inside phong_lighting).
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
#ifdef VKSHADE_FLAT_LIGHTING
layout(location = 2) flat in vec4 in_lighting[kLightingVaryings];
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
    out_color = vec4(phong_lighting(lighting, in_position, n), 1.0);
}
