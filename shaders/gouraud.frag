#version 450
// Gouraud shading, fragment stage: the interpolated vertex colour as it is (the back-face colour
// on a back face with two-sided lighting); gamma-twice encodes it here, before the sRGB target does.
// The gouraud_flat variant (VKSHADE_FLAT_SHADING, flat shading) takes the provoking vertex's.
#extension GL_GOOGLE_include_directive : require
layout(constant_id = 3) const bool kTwoSided = false;
#include "mistakes.glsl"

#ifdef VKSHADE_FLAT_SHADING
#define VKSHADE_INTERPOLATION flat
#else
#define VKSHADE_INTERPOLATION
#endif

layout(location = 0) VKSHADE_INTERPOLATION in vec3 in_color;
layout(location = 1) VKSHADE_INTERPOLATION in vec3 in_back_color;
layout(location = 0) out vec4 out_color;

void main() {
    vec3 color = (kTwoSided && !gl_FrontFacing) ? in_back_color : in_color;
    if (kMistake == kMistakeGammaTwice) {
        color = srgb_encode(color);
    }
    out_color = vec4(color, 1.0);
}
