#version 450
// The lamp is drawn in the light colour, unlit.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4(frame.lights[0].color, 1.0);
}
