#version 450
// Gouraud shading, vertex stage: the lighting model per vertex; the rasteriser interpolates the
// colour (perspective-correct).
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 out_color;
layout(location = 1) out vec3 out_back_color;  // lit with the flipped normal (two-sided only)

void main() {
    vec4 p = draw.model * vec4(in_position, 1.0);
    vec3 n = transform_normal(in_normal);
    Lighting lighting = draw_lighting();
    out_color = phong_lighting(lighting, p.xyz, n);
    // A vertex does not know which side of its triangles will be seen: with two-sided lighting it
    // lights both, and the fragment stage picks (as fixed-function GL two-sided lighting did).
    out_back_color = kTwoSided ? phong_lighting(lighting, p.xyz, -n) : out_color;
    gl_Position = frame.view_proj * p;
}
