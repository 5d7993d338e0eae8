// engine/image/difference_analysis.h — where two 8-bit images differ, not only by how much: the
// percentiles of the per-pixel difference, the largest connected region of pixels past a
// tolerance, and the largest systematic shift over a window. `vkshade compare`'s rules read these.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/image/image.h"

namespace engine {

/// A connected region (8-connectivity) of compared pixels whose largest channel |difference|
/// exceeds the tolerance.
struct DifferenceRegion {
    uint64_t pixels = 0;         ///< 0: there is no such region
    int min_x = -1, min_y = -1;  ///< bounding box, inclusive
    int max_x = -1, max_y = -1;
    int peak = 0;  ///< its largest channel |difference|, in levels
};

/// The mean signed difference (actual − expected) of one channel over a square window of
/// compared pixels.
struct WindowShift {
    double mean = 0.0;   ///< in levels, signed; 0 when no window had enough compared pixels
    int channel = -1;    ///< 0 R, 1 G, 2 B
    int x = -1, y = -1;  ///< the window's top-left pixel
    int side = 0;        ///< the window's side in pixels
};

/// Everything analyse_difference finds, in 8-bit levels, over the pixels where mask == 0.
struct DifferenceAnalysis {
    uint64_t compared = 0;
    uint64_t masked = 0;
    uint64_t over_tolerance = 0;  ///< compared pixels whose largest channel |diff| > tolerance
    double mean_abs = 0.0;        ///< over compared pixels and R, G, B
    int max_abs = 0;              ///< largest channel |difference|
    int worst_x = -1, worst_y = -1;
    int p95 = 0, p99 = 0, p999 = 0;   ///< percentiles of the per-pixel largest channel |diff|
    DifferenceRegion largest_region;  ///< the region past the tolerance with the most pixels
    uint64_t regions = 0;             ///< how many such regions there are (any size)
    WindowShift largest_shift;        ///< the window whose mean signed difference is largest
};

/// Compares two images of the same size (asserted) where `mask` (one byte per pixel of
/// `expected`, may be empty) is 0. A window counts only when at least half of its pixels are
/// compared; `window` is its side, clamped to the image.
DifferenceAnalysis analyse_difference(const ImageRgba8& actual, const ImageRgba8& expected,
                                      const std::vector<uint8_t>& mask, double tolerance,
                                      int window = 16);

}  // namespace engine
