#version 450
// Gouraud shading, vertex stage: the lighting model per vertex; the rasteriser interpolates the
// colour (perspective-correct).
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 out_color;

void main() {
    vec4 p = draw.model * vec4(in_position, 1.0);
    out_color = phong_lighting(p.xyz, transform_normal(in_normal), draw.color.rgb);
    gl_Position = frame.view_proj * p;
}
