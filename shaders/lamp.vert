#version 450
// The lamp: an unlit cube at the light position. Its position comes from the frame uniforms (which
// change every frame when the light moves), its size from draw.model (a pure scale), so a recorded
// command buffer can be submitted again while the light moves.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(location = 0) in vec3 in_position;

void main() {
    gl_Position =
        frame.view_proj * vec4(frame.lights[0].position + mat3(draw.model) * in_position, 1.0);
}
