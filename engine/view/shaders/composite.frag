#version 450
// The compare views in a view region: one image (with the output encoding), Phong | Gouraud split
// at a line, |Phong − Gouraud| as a heat map, or the two whole views side by side (engine/view/
// pair_layout.h), plus their annotations (engine/view/annotations.h): the line, the
// "Phong"/"Gouraud" labels, the colour scale and its numbers, drawn
// with a built-in 5x8 font so that a headless render shows exactly what the viewer shows. The
// scene images hold linear float values; the encoding (as-is or sRGB) happens here because the
// output is UNORM. The heat map is the GPU twin of engine::difference_heat_map.
layout(set = 0, binding = 0) uniform sampler2D image_a;  // the shading mode drawn (Phong in compare)
layout(set = 0, binding = 1) uniform sampler2D image_b;  // Gouraud (compare views only)
// The terms view (engine/view/terms_layout.h): image_a ambient, image_b diffuse, these two the
// specular term and the sum.
layout(set = 0, binding = 3) uniform sampler2D image_c;
layout(set = 0, binding = 4) uniform sampler2D image_d;

layout(set = 0, binding = 2, std140) uniform Annotations {
    ivec4 labels[8];  // x, y, first byte of its text, byte count
    uvec4 text[8];    // glyph indices, one byte each, low byte first
    ivec4 bar;        // colour scale x0, y0, x1, y1 (empty when x1 <= x0)
    ivec4 box;        // its dark backing
    ivec4 misc;       // label count, glyph scale, line x0, line x1
    // The 5x7 glyphs and a row for descenders (annotations.cpp's kFontRows): row r of glyph g is
    // byte g * 8 + r, low byte first, bit 4 = leftmost column. In the uniform block rather than a
    // constant array: lavapipe copies a dynamically indexed constant array into every fragment
    // invocation, which made the labelled views 5-9x slower to draw.
    uvec4 font[22];
} ann;

layout(push_constant) uniform Composite {
    int mode;          // 0 one image, 1 split, 2 difference, 3 pair, 4 terms
    int srgb;          // 1: sRGB-encode the shaded values
    float split_x;     // split: pixels left of this column (region pixels) come from image_a
    float full_scale;  // difference: |a − b| that maps to white
    ivec2 origin;      // the view region's corner in the framebuffer
    ivec2 pair_size;   // pair and terms: each image's size (all images are this size)
    ivec2 pair_left;   // pair: image_a's corner in the region
    ivec2 pair_right;  // pair: image_b's corner in the region; terms: the bottom-right cell's
} pc;

layout(location = 0) out vec4 out_color;

vec3 encode(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    if (pc.srgb != 0) {
        c = mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
    }
    return c;
}

// Black -> red -> yellow -> white in three equal thirds of x in [0, 3].
vec3 heat(float x) {
    return clamp(vec3(x, x - 1.0, x - 2.0), 0.0, 1.0);
}

bool inside(ivec2 p, ivec4 r) {
    return p.x >= r.x && p.y >= r.y && p.x < r.z && p.y < r.w;
}

uint glyph_at(int byte_index) {
    const uint word = ann.text[byte_index / 16][(byte_index / 4) % 4];
    return (word >> (8 * (byte_index % 4))) & 0xffu;
}

uint font_row(uint glyph, int row) {
    const int byte_index = int(glyph) * 8 + row;
    const uint word = ann.font[byte_index / 16][(byte_index / 4) % 4];
    return (word >> (8 * (byte_index % 4))) & 0xffu;
}

// Whether a label's glyph covers p.
bool text_at(ivec2 p) {
    const int scale = ann.misc.y;
    for (int i = 0; i < ann.misc.x; ++i) {
        const ivec4 l = ann.labels[i];
        const ivec2 d = p - l.xy;
        // The bounds first, without a division: most pixels are outside every label.
        if (d.x < 0 || d.y < 0 || d.y >= 8 * scale || d.x >= 6 * scale * l.w) {
            continue;
        }
        const ivec2 q = d / scale;
        const int column = q.x % 6;
        if (column == 5) {
            return false;  // the gap between characters
        }
        const uint row = font_row(glyph_at(l.z + q.x / 6), q.y);
        return ((row >> uint(4 - column)) & 1u) != 0u;
    }
    return false;
}

vec3 annotate(ivec2 p, vec3 c) {
    if (p.x >= ann.misc.z && p.x < ann.misc.w) {
        c = vec3(0.9);  // the split line
    }
    if (inside(p, ann.box)) {
        c = vec3(20.0 / 255.0);
    }
    if (inside(p, ann.bar)) {
        c = heat(3.0 * (float(p.x - ann.bar.x) + 0.5) / float(ann.bar.z - ann.bar.x));
    }
    return text_at(p) ? vec3(1.0) : c;
}

// The pair view: image_a's whole view at pair_left, image_b's at pair_right, black around them.
// Only texels inside an image are fetched (out-of-range texelFetch is undefined in Vulkan).
vec3 pair(ivec2 p) {
    const ivec2 l = p - pc.pair_left;
    if (all(greaterThanEqual(l, ivec2(0))) && all(lessThan(l, pc.pair_size))) {
        return encode(texelFetch(image_a, l, 0).rgb);
    }
    const ivec2 r = p - pc.pair_right;
    if (all(greaterThanEqual(r, ivec2(0))) && all(lessThan(r, pc.pair_size))) {
        return encode(texelFetch(image_b, r, 0).rgb);
    }
    return vec3(0.0);
}

// The terms view: image_a at (0, 0), image_b right of it, image_c below it, image_d in the
// bottom-right cell at pair_right; black between cells of an odd-sized region.
vec3 terms(ivec2 p) {
    const ivec2 corner = pc.pair_right;
    const bvec2 far = greaterThanEqual(p, corner);
    const ivec2 q = p - ivec2(far.x ? corner.x : 0, far.y ? corner.y : 0);
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, pc.pair_size))) {
        return vec3(0.0);
    }
    if (far.y) {
        return encode(far.x ? texelFetch(image_d, q, 0).rgb : texelFetch(image_c, q, 0).rgb);
    }
    return encode(far.x ? texelFetch(image_b, q, 0).rgb : texelFetch(image_a, q, 0).rgb);
}

void main() {
    const ivec2 p = ivec2(gl_FragCoord.xy) - pc.origin;
    if (pc.mode == 3) {
        out_color = vec4(annotate(p, pair(p)), 1.0);
        return;
    }
    if (pc.mode == 4) {
        out_color = vec4(annotate(p, terms(p)), 1.0);
        return;
    }
    const vec3 a = texelFetch(image_a, p, 0).rgb;
    if (pc.mode == 0) {
        out_color = vec4(encode(a), 1.0);
        return;
    }
    const vec3 b = texelFetch(image_b, p, 0).rgb;
    vec3 c;
    if (pc.mode == 1) {
        c = encode(float(p.x) + 0.5 < pc.split_x ? a : b);
    } else {
        // Three equal thirds of the scale: red rises first, then green (yellow), then blue (white).
        const vec3 d = abs(a - b);
        c = heat(3.0 * min(max(d.r, max(d.g, d.b)) / pc.full_scale, 1.0));
    }
    out_color = vec4(annotate(p, c), 1.0);
}
