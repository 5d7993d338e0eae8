#version 450
// Shows the viewer's scene images in the swapchain: one image, Phong | Gouraud split at a line,
// or |Phong − Gouraud| as a heat map. The scene images hold linear float values; the output
// encoding (as-is or sRGB) happens here because the swapchain is UNORM, which keeps the ImGui
// overlay's colours unchanged. The heat map is the GPU twin of engine::difference_heat_map.
layout(set = 0, binding = 0) uniform sampler2D image_a;  // the shading mode drawn (Phong in compare)
layout(set = 0, binding = 1) uniform sampler2D image_b;  // Gouraud (compare views only)

layout(push_constant) uniform Composite {
    int mode;          // 0 one image, 1 split, 2 difference
    int srgb;          // 1: sRGB-encode the shaded values
    float split_x;     // split: pixels left of this column come from image_a
    float full_scale;  // difference: |a − b| that maps to white
} pc;

layout(location = 0) out vec4 out_color;

vec3 encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    if (pc.srgb != 0) {
        c = mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
    }
    return c;
}

void main() {
    const ivec2 p = ivec2(gl_FragCoord.xy);
    const vec3 a = texelFetch(image_a, p, 0).rgb;
    if (pc.mode == 0) {
        out_color = vec4(encode(a), 1.0);
        return;
    }
    const vec3 b = texelFetch(image_b, p, 0).rgb;
    if (pc.mode == 1) {
        out_color = vec4(encode(gl_FragCoord.x < pc.split_x ? a : b), 1.0);
        return;
    }
    const vec3 d = abs(a - b);
    // Three equal thirds of the scale: red rises first, then green (yellow), then blue (white).
    const float x = 3.0 * min(max(d.r, max(d.g, d.b)) / pc.full_scale, 1.0);
    out_color = vec4(clamp(vec3(x, x - 1.0, x - 2.0), 0.0, 1.0), 1.0);
}
