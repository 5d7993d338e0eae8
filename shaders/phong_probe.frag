#version 450
// Phong shading's probe variant, fragment stage (`vkshade probe`): writes the fragment's
// camera-relative position or its interpolated normal (flipped on a back face, as phong.frag
// flips it) instead of its colour; probe.glsl says which and why.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
#include "probe.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec4 out_color;

void main() {
    vec3 n = (kTwoSided && !gl_FrontFacing) ? -in_normal : in_normal;
    out_color = vec4(kProbeOutput == kProbePosition ? in_position : n, kProbeObjectAlpha);
}
