#version 450
// Gouraud shading's probe variant, fragment stage (`vkshade probe`): writes the interpolated
// position, normal (flipped on a back face) or one interpolated term (the back face's with
// two-sided lighting, as gouraud.frag picks the back colour); probe.glsl says which and why.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"
#include "probe.glsl"

// The flat variant (VKSHADE_FLAT_SHADING, gouraud_flat_probe): the terms as flat varyings, the
// provoking vertex's per triangle, as gouraud_flat lights.
#ifdef VKSHADE_FLAT_SHADING
#define VKSHADE_TERMS_INTERPOLATION flat
#else
#define VKSHADE_TERMS_INTERPOLATION
#endif

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) VKSHADE_TERMS_INTERPOLATION in vec3 in_terms[3];
layout(location = 5) VKSHADE_TERMS_INTERPOLATION in vec3 in_back_terms[3];

layout(location = 0) out vec4 out_color;

void main() {
    bool back = kTwoSided && !gl_FrontFacing;
    vec3 value = in_position;
    if (kProbeOutput == kProbeNormal) {
        value = back ? -in_normal : in_normal;
    } else if (kProbeOutput >= kProbeAmbient) {
        int term = kProbeOutput - kProbeAmbient;
        value = back ? in_back_terms[term] : in_terms[term];
    }
    out_color = vec4(value, kProbeObjectAlpha);
}
