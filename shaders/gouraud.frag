#version 450
// Gouraud shading, fragment stage: the interpolated vertex colour as it is (the back-face colour
// on a back face with two-sided lighting).
layout(constant_id = 3) const bool kTwoSided = false;

layout(location = 0) in vec3 in_color;
layout(location = 1) in vec3 in_back_color;
layout(location = 0) out vec4 out_color;

void main() {
    out_color = vec4((kTwoSided && !gl_FrontFacing) ? in_back_color : in_color, 1.0);
}
