#version 450
// Gouraud shading, vertex stage: the reflection model per vertex; the rasteriser interpolates
// the colour (perspective-correct). The gouraud_flat variant (VKSHADE_FLAT_SHADING) is flat
// shading: its colours are flat varyings, so each triangle takes its first (provoking) vertex's.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

#ifdef VKSHADE_FLAT_SHADING
#define VKSHADE_INTERPOLATION flat
#else
#define VKSHADE_INTERPOLATION
#endif

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) VKSHADE_INTERPOLATION out vec3 out_color;
// Lit with the flipped normal (two-sided only).
layout(location = 1) VKSHADE_INTERPOLATION out vec3 out_back_color;

void main() {
    vec4 p = draw.model * vec4(in_position, 1.0);
    vec3 n = transform_normal(in_normal);
    Light light = draw_light();
    Material material = draw_material();
    out_color = phong_reflection(material, light, p.xyz, n, frame.view_pos);
    // A vertex does not know which side of its triangles will be seen: with two-sided lighting it
    // lights both, and the fragment stage picks (as fixed-function GL two-sided lighting did).
    out_back_color =
        kTwoSided ? phong_reflection(material, light, p.xyz, -n, frame.view_pos) : out_color;
    gl_Position = frame.view_proj * p;
}
