#version 450
// The overlays (wireframe, normals): line lists drawn over the shaded object with its transform
// (engine/rendering/overlay_renderer.h). A normal line's two vertices are the same surface point
// and normal; the second (odd gl_VertexIndex) is moved line_length along the transformed,
// re-normalised normal. The wireframe's line_length is 0.
//
// Every vertex is pulled towards the eye by kPullToEye of its distance, which leaves it on the
// same pixel (positions are camera-relative: the eye is the origin) and in front of the surface
// it lies on, so the depth test hides only what the object hides.

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) flat out vec3 out_color;

// engine::OverlayConstants: the object's transform, the line colour and the normals' length.
layout(push_constant, std430) uniform OverlayConstants {
    mat4 model;          // model space -> camera-relative world space
    mat3 normal_matrix;  // cofactor(model3x3)·sign(det)
    vec3 color;
    float line_length;  // world units; 0 for the wireframe
} overlay;

// The head of lighting.glsl's frame block: only the view-projection is read.
layout(set = 0, binding = 0, std140) uniform FrameUniforms {
    mat4 view_proj;  // camera-relative world -> clip
} frame;

const float kPullToEye = 2e-3;

void main() {
    vec3 p = (overlay.model * vec4(in_position, 1.0)).xyz;
    if (overlay.line_length > 0.0 && (gl_VertexIndex & 1) == 1) {
        vec3 n = overlay.normal_matrix * in_normal;
        float len = length(n);
        p += len > 1e-30 ? (overlay.line_length / len) * n : vec3(0.0);
    }
    out_color = overlay.color;
    gl_Position = frame.view_proj * vec4((1.0 - kPullToEye) * p, 1.0);
}
