#version 450
// A triangle that covers the viewport; the fragment shader reads the scene images with texelFetch
// at gl_FragCoord, so no texture coordinates are needed.
void main() {
    const vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
