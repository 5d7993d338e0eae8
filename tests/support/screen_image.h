// tests/support/screen_image.h — the viewer tests' images: an RGB image from the X screen or a
// PNG, the pixel tests on it (the coral object, a colour within a tolerance) and the differences
// between two of them. stb_image's implementation is in tests/viewer/test_viewer.cpp.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <stb_image.h>

namespace vkshade_viewer_test {
namespace fs = std::filesystem;

struct Rgb {
    int r = 0, g = 0, b = 0;
};

/// An RGB image (from the X screen or a PNG), row 0 at the top.
struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
    Rgb at(int x, int y) const {
        const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
    Image crop(int x0, int y0, int w, int h) const {
        Image out{w, h, {}};
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const Rgb p = at(x0 + x, y0 + y);
                out.rgb.insert(out.rgb.end(), {uint8_t(p.r), uint8_t(p.g), uint8_t(p.b)});
            }
        }
        return out;
    }
};

inline Image load_png(const fs::path& path) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
    Image img;
    if (data != nullptr) {
        img.width = w;
        img.height = h;
        img.rgb.assign(data, data + size_t(w) * size_t(h) * 3);
        stbi_image_free(data);
    }
    return img;
}

/// Largest per-channel difference between a and b over columns [x0, x1) (same sizes).
inline int max_diff(const Image& a, const Image& b, int x0, int x1) {
    int worst = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = x0; x < x1; ++x) {
            const Rgb p = a.at(x, y), q = b.at(x, y);
            worst =
                std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        }
    }
    return worst;
}

/// Fraction of pixels in columns [x0, x1) that differ by more than `threshold` in some channel.
inline double changed_fraction(const Image& a, const Image& b, int x0, int x1, int threshold) {
    size_t changed = 0, total = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = x0; x < x1; ++x, ++total) {
            const Rgb p = a.at(x, y), q = b.at(x, y);
            changed += std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)}) >
                       threshold;
        }
    }
    return total == 0 ? 0.0 : double(changed) / double(total);
}

/// The lit default cube's face (a bright coral).
inline bool coral(const Rgb& p) {
    return p.r > 150 && p.r > p.g + 30 && p.g > p.b;
}

/// The object under any white light: the lighting model scales the object colour (1, 0.5, 0.31),
/// so its channels keep that order however bright or dark the face is, down to ambient alone
/// (26, 13, 8); the background is grey (26, 26, 26).
inline bool coral_hue(const Rgb& p) {
    return p.r > p.g + 5 && p.g > p.b;
}

inline bool near(const Rgb& p, int r, int g, int b, int tolerance) {
    return std::abs(p.r - r) <= tolerance && std::abs(p.g - g) <= tolerance &&
           std::abs(p.b - b) <= tolerance;
}

}  // namespace vkshade_viewer_test
