#version 450
// The lamp: an unlit cube at the light position.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;

void main() {
    gl_Position = frame.view_proj * (draw.model * vec4(in_position, 1.0));
}
