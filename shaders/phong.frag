#version 450
// Phong shading, fragment stage: the lighting model per pixel with the interpolated normal
// (re-normalised inside phong_lighting).
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(phong_lighting(in_position, in_normal, draw.color.rgb), 1.0);
}
