// engine/image/image_compare.h — comparing float images, and the error metrics the tests, the
// report and `vkshade compare` use.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/image/image.h"

namespace engine {

/// Error statistics over the RGB channels of the pixels where mask == 0 (alpha is ignored). The
/// differences are in the images' own units; psnr_db and frac_over_1lsb assume values in [0, 1].
struct ImageErrorStats {
    double rmse = 0.0;            ///< sqrt(mean over compared pixels and channels of diff²)
    double mean_abs = 0.0;        ///< mean over compared pixels and channels of |diff|
    double max_abs = 0.0;         ///< largest |diff| of any channel
    double p999 = 0.0;            ///< 99.9th percentile of the per-pixel max-channel |diff|
    double psnr_db = 0.0;         ///< 20·log10(1/rmse); +inf when rmse == 0
    double frac_over_1lsb = 0.0;  ///< fraction of compared pixels whose max-channel |diff| > 1/255
    double tolerance = 0.0;       ///< the `tolerance` compare_images was given
    uint64_t over_tolerance = 0;  ///< compared pixels whose max-channel |diff| > tolerance
    double frac_over_tolerance = 0.0;  ///< over_tolerance / compared (0 when nothing is compared)
    uint64_t compared = 0;             ///< pixels compared
    uint64_t masked = 0;               ///< pixels skipped by the mask
    int worst_x = -1, worst_y = -1;    ///< where max_abs occurs
};

/// Compares `actual` against `expected` where `mask` (one byte per pixel, may be empty) is 0;
/// a pixel is over `tolerance` when its largest channel difference exceeds it. A NaN or infinity
/// in either image is an infinite difference. Both images must have the same size (asserted).
ImageErrorStats compare_images(const ImageRgba32f& actual, const ImageRgba32f& expected,
                               const std::vector<uint8_t>& mask, double tolerance = 1.0 / 255.0);

/// An 8-bit image as floats in 8-bit levels (0..255, alpha too), exactly: compare_images of two
/// such images reports its differences in levels, and a difference of n levels is exactly n.
ImageRgba32f to_levels(const ImageRgba8& image);

/// Number of pixels with a NaN or infinite channel.
uint64_t count_non_finite(const ImageRgba32f& image);

/// Clamps to [0, 1] and quantises to 8 bits (round to nearest), optionally sRGB-encoding first.
ImageRgba8 to_rgba8(const ImageRgba32f& image, bool srgb = false);

/// The heat map's colour of a difference `d` (RGB, 0..255): three equal thirds of `full_scale`,
/// black → red → yellow → white, white from full_scale up (and for NaN). The one definition
/// difference_heat_map and its legend (engine/image/heat_legend.h) draw with.
struct HeatColor {
    uint8_t r, g, b;
};
HeatColor heat_color(double d, double full_scale);

/// The colour difference_heat_map draws masked pixels in.
inline constexpr HeatColor kMaskedColor{0, 0, 255};

/// |a − b| per pixel (max over RGB) as a heat map (heat_color) scaled so that `full_scale` maps
/// to white; masked pixels are drawn kMaskedColor (blue).
ImageRgba8 difference_heat_map(const ImageRgba32f& a, const ImageRgba32f& b,
                               const std::vector<uint8_t>& mask, double full_scale);

}  // namespace engine
