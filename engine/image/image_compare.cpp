// engine/image/image_compare.cpp — error metrics between float images, 8-bit quantisation and heat
// maps.
#include "engine/image/image_compare.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace engine {

namespace {

constexpr double kOneLsb = 1.0 / 255.0;

// The largest |a − b| over RGB. A non-finite difference counts as infinite, so a NaN in either
// image can never hide behind a comparison that is false for NaN.
double max_channel_diff(const glm::vec4& a, const glm::vec4& b, double& sum_sq, double& sum_abs) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
        double d = std::abs(static_cast<double>(a[c]) - static_cast<double>(b[c]));
        if (!std::isfinite(d)) {
            d = std::numeric_limits<double>::infinity();
        }
        sum_sq += d * d;
        sum_abs += d;
        worst = std::max(worst, d);
    }
    return worst;
}

// Nearest-rank percentile: the smallest value that at least `q` of the samples do not exceed.
double percentile(std::vector<double> values, double q) {
    if (values.empty()) {
        return 0.0;
    }
    const auto rank = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
    const size_t index = std::clamp<size_t>(rank, 1, values.size()) - 1;
    const auto nth = values.begin() + static_cast<std::ptrdiff_t>(index);
    std::nth_element(values.begin(), nth, values.end());
    return *nth;
}

// Clamps to [0, 1] (NaN to 0) and rounds to the nearest of 256 levels.
uint8_t quantise(double value) {
    const double clamped = value > 0.0 ? std::min(value, 1.0) : 0.0;
    return static_cast<uint8_t>(std::lround(clamped * 255.0));
}

// The sRGB transfer function (IEC 61966-2-1) of a linear value in [0, 1].
double srgb_encode(double linear) {
    if (!(linear > 0.0031308)) {
        return 12.92 * std::max(linear, 0.0);
    }
    return 1.055 * std::pow(std::min(linear, 1.0), 1.0 / 2.4) - 0.055;
}

}  // namespace

ImageErrorStats compare_images(const ImageRgba32f& actual, const ImageRgba32f& expected,
                               const std::vector<uint8_t>& mask, double tolerance) {
    assert(actual.width == expected.width && actual.height == expected.height &&
           "compare_images: the images must have the same size");
    assert((mask.empty() || mask.size() == expected.pixels.size()) &&
           "compare_images: the mask must have one byte per pixel");
    ImageErrorStats stats;
    stats.tolerance = tolerance;
    std::vector<double> pixel_max;
    pixel_max.reserve(expected.pixels.size());
    double sum_sq = 0.0;
    double sum_abs = 0.0;
    uint64_t over_1lsb = 0;
    for (size_t i = 0; i < expected.pixels.size(); ++i) {
        if (!mask.empty() && mask[i] != 0) {
            ++stats.masked;
            continue;
        }
        const double d = max_channel_diff(actual.pixels[i], expected.pixels[i], sum_sq, sum_abs);
        pixel_max.push_back(d);
        over_1lsb += d > kOneLsb ? 1 : 0;
        stats.over_tolerance += d > tolerance ? 1 : 0;
        if (d > stats.max_abs || stats.worst_x < 0) {
            stats.max_abs = d;
            stats.worst_x = static_cast<int>(i % expected.width);
            stats.worst_y = static_cast<int>(i / expected.width);
        }
    }
    stats.compared = pixel_max.size();
    if (stats.compared > 0) {
        const auto n = static_cast<double>(stats.compared);
        stats.rmse = std::sqrt(sum_sq / (3.0 * n));
        stats.mean_abs = sum_abs / (3.0 * n);
        stats.frac_over_1lsb = static_cast<double>(over_1lsb) / n;
        stats.frac_over_tolerance = static_cast<double>(stats.over_tolerance) / n;
    }
    stats.p999 = percentile(std::move(pixel_max), 0.999);
    stats.psnr_db = stats.rmse == 0.0 ? std::numeric_limits<double>::infinity()
                                      : 20.0 * std::log10(1.0 / stats.rmse);
    return stats;
}

ImageRgba32f to_levels(const ImageRgba8& image) {
    assert(image.bytes.size() == size_t{image.width} * image.height * 4 &&
           "to_levels: the image must hold 4 bytes per pixel");
    ImageRgba32f out{image.width, image.height, std::vector<glm::vec4>(image.bytes.size() / 4)};
    for (size_t i = 0; i < out.pixels.size(); ++i) {
        const uint8_t* p = &image.bytes[i * 4];
        out.pixels[i] = glm::vec4(float(p[0]), float(p[1]), float(p[2]), float(p[3]));
    }
    return out;
}

uint64_t count_non_finite(const ImageRgba32f& image) {
    return static_cast<uint64_t>(
        std::count_if(image.pixels.begin(), image.pixels.end(), [](auto& p) {
            return !std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b) ||
                   !std::isfinite(p.a);
        }));
}

ImageRgba8 to_rgba8(const ImageRgba32f& image, bool srgb) {
    ImageRgba8 out{image.width, image.height, {}};
    out.bytes.resize(image.pixels.size() * 4);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        const glm::vec4& p = image.pixels[i];
        for (int c = 0; c < 3; ++c) {
            const auto v = static_cast<double>(p[c]);
            out.bytes[i * 4 + static_cast<size_t>(c)] = quantise(srgb ? srgb_encode(v) : v);
        }
        // Alpha is coverage, not a colour: it is never sRGB-encoded.
        out.bytes[i * 4 + 3] = quantise(static_cast<double>(p.a));
    }
    return out;
}

HeatColor heat_color(double d, double full_scale) {
    if (!(d < full_scale)) {
        return {255, 255, 255};  // at or past full scale, infinite or NaN
    }
    // Three equal thirds of the scale: red rises first, then green (yellow), then blue (white).
    const double x = 3.0 * d / full_scale;
    return {quantise(x), quantise(x - 1.0), quantise(x - 2.0)};
}

ImageRgba8 difference_heat_map(const ImageRgba32f& a, const ImageRgba32f& b,
                               const std::vector<uint8_t>& mask, double full_scale) {
    assert(a.width == b.width && a.height == b.height &&
           "difference_heat_map: the images must have the same size");
    assert((mask.empty() || mask.size() == a.pixels.size()) &&
           "difference_heat_map: the mask must have one byte per pixel");
    assert(full_scale > 0.0 && "difference_heat_map: full_scale must be positive");
    ImageRgba8 out{a.width, a.height, {}};
    out.bytes.resize(a.pixels.size() * 4);
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        double unused_sq = 0.0, unused_abs = 0.0;
        const HeatColor c =
            !mask.empty() && mask[i] != 0
                ? kMaskedColor
                : heat_color(max_channel_diff(a.pixels[i], b.pixels[i], unused_sq, unused_abs),
                             full_scale);
        uint8_t* rgba = &out.bytes[i * 4];
        rgba[0] = c.r;
        rgba[1] = c.g;
        rgba[2] = c.b;
        rgba[3] = 255;
    }
    return out;
}

}  // namespace engine
