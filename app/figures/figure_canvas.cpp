// app/figures/figure_canvas.cpp — rectangles, copies, box-filtered shrinking and stb_easy_font
// text on RGBA8 images (app/figures/figure_canvas.h).
#include "app/figures/figure_canvas.h"

#include <algorithm>
#include <string>
#include <vector>

#include <stb_easy_font.h>

namespace app {
namespace {

constexpr int kFontLine = 12;  // stb_easy_font's line height in font units

uint8_t* pixel(engine::ImageRgba8& image, int x, int y) {
    return &image.bytes[(size_t(y) * image.width + size_t(x)) * 4];
}

// stb_easy_font reads its tables by the character and writes through a non-const pointer.
std::string printable(std::string_view text) {
    std::string out(text);
    for (char& c : out) {
        c = c >= 32 && c <= 126 ? c : '?';
    }
    return out;
}

}  // namespace

engine::ImageRgba8 blank_image(uint32_t width, uint32_t height, Rgb colour) {
    engine::ImageRgba8 image{width, height, {}};
    image.bytes.resize(size_t{width} * height * 4);
    for (size_t i = 0; i < image.bytes.size(); i += 4) {
        image.bytes[i] = colour.r;
        image.bytes[i + 1] = colour.g;
        image.bytes[i + 2] = colour.b;
        image.bytes[i + 3] = 255;
    }
    return image;
}

int text_height(int scale) {
    return kFontLine * scale;
}

int text_width(std::string_view text, int scale) {
    std::string copy = printable(text);
    return stb_easy_font_width(copy.data()) * scale;
}

void fill_rect(engine::ImageRgba8& image, int x0, int y0, int x1, int y1, Rgb colour) {
    const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
    for (int y = std::max(y0, 0); y < std::min(y1, h); ++y) {
        for (int x = std::max(x0, 0); x < std::min(x1, w); ++x) {
            uint8_t* p = pixel(image, x, y);
            p[0] = colour.r;
            p[1] = colour.g;
            p[2] = colour.b;
            p[3] = 255;
        }
    }
}

void draw_text(engine::ImageRgba8& image, int x, int y, std::string_view text, int scale,
               Rgb colour) {
    std::string copy = printable(text);
    // stb_easy_font needs about 270 bytes of quads a character.
    std::vector<float> quads(copy.size() * 300 + 16);
    const int count = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, quads.data(),
                                          static_cast<int>(quads.size() * sizeof(float)));
    for (int q = 0; q < count; ++q) {
        const float* v = &quads[size_t(q) * 16];  // 4 vertices of x, y, z, colour
        const int x0 = static_cast<int>(v[0]), y0 = static_cast<int>(v[1]);
        const int x1 = static_cast<int>(v[8]), y1 = static_cast<int>(v[9]);
        fill_rect(image, x + x0 * scale, y + y0 * scale, x + x1 * scale, y + y1 * scale, colour);
    }
}

void blit(engine::ImageRgba8& image, const engine::ImageRgba8& source, int x, int y) {
    const int w = static_cast<int>(image.width), h = static_cast<int>(image.height);
    const int sw = static_cast<int>(source.width), sh = static_cast<int>(source.height);
    const int x0 = std::max(x, 0), x1 = std::min(x + sw, w);
    if (x1 <= x0) {
        return;
    }
    for (int row = std::max(y, 0); row < std::min(y + sh, h); ++row) {
        const uint8_t* from = &source.bytes[(size_t(row - y) * source.width + size_t(x0 - x)) * 4];
        std::copy_n(from, size_t(x1 - x0) * 4, pixel(image, x0, row));
    }
}

engine::ImageRgba8 shrink(const engine::ImageRgba8& source, uint32_t width, uint32_t height) {
    engine::ImageRgba8 out{width, height, std::vector<uint8_t>(size_t{width} * height * 4)};
    for (uint32_t y = 0; y < height; ++y) {
        const uint32_t sy0 = y * source.height / height;
        const uint32_t sy1 = std::max(sy0 + 1, (y + 1) * source.height / height);
        for (uint32_t x = 0; x < width; ++x) {
            const uint32_t sx0 = x * source.width / width;
            const uint32_t sx1 = std::max(sx0 + 1, (x + 1) * source.width / width);
            uint32_t sum[4] = {0, 0, 0, 0};
            for (uint32_t sy = sy0; sy < sy1; ++sy) {
                for (uint32_t sx = sx0; sx < sx1; ++sx) {
                    const uint8_t* p = &source.bytes[(size_t{sy} * source.width + sx) * 4];
                    for (int c = 0; c < 4; ++c) {
                        sum[c] += p[c];
                    }
                }
            }
            const uint32_t n = (sy1 - sy0) * (sx1 - sx0);
            uint8_t* o = &out.bytes[(size_t{y} * width + x) * 4];
            for (int c = 0; c < 4; ++c) {
                o[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
            }
        }
    }
    return out;
}

}  // namespace app
