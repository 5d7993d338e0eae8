// engine/image/image_compare.h — comparing float images, and the error metrics the tests and report
// use.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/image/image.h"

namespace engine {

/// Error statistics over the RGB channels of the pixels where mask == 0 (alpha is ignored).
struct ImageErrorStats {
    double rmse = 0.0;            ///< sqrt(mean over compared pixels and channels of diff²)
    double max_abs = 0.0;         ///< largest |diff| of any channel
    double p999 = 0.0;            ///< 99.9th percentile of the per-pixel max-channel |diff|
    double psnr_db = 0.0;         ///< 20·log10(1/rmse); +inf when rmse == 0
    double frac_over_1lsb = 0.0;  ///< fraction of compared pixels whose max-channel |diff| > 1/255
    uint64_t compared = 0;        ///< pixels compared
    uint64_t masked = 0;          ///< pixels skipped by the mask
    int worst_x = -1, worst_y = -1;  ///< where max_abs occurs
};

/// Compares `actual` against `expected` where `mask` (one byte per pixel, may be empty) is 0.
/// Both images must have the same size (asserted).
ImageErrorStats compare_images(const ImageRgba32f& actual, const ImageRgba32f& expected,
                               const std::vector<uint8_t>& mask);

/// Number of pixels with a NaN or infinite channel.
uint64_t count_non_finite(const ImageRgba32f& image);

/// Clamps to [0, 1] and quantises to 8 bits (round to nearest), optionally sRGB-encoding first.
ImageRgba8 to_rgba8(const ImageRgba32f& image, bool srgb = false);

/// |a − b| per pixel (max over RGB) as a heat map (black → red → yellow → white) scaled so that
/// `full_scale` maps to white; masked pixels are drawn blue.
ImageRgba8 difference_heat_map(const ImageRgba32f& a, const ImageRgba32f& b,
                               const std::vector<uint8_t>& mask, double full_scale);

}  // namespace engine
