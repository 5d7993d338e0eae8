#version 450
// Gouraud shading, fragment stage: the interpolated vertex colour as it is (the back-face colour
// on a back face with two-sided lighting); gamma-twice encodes it here, before the sRGB target does.
#extension GL_GOOGLE_include_directive : require
layout(constant_id = 3) const bool kTwoSided = false;
#include "mistakes.glsl"

layout(location = 0) in vec3 in_color;
layout(location = 1) in vec3 in_back_color;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 color = (kTwoSided && !gl_FrontFacing) ? in_back_color : in_color;
    if (kMistake == kMistakeGammaTwice) {
        color = srgb_encode(color);
    }
    out_color = vec4(color, 1.0);
}
