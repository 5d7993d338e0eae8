// engine/image/ssim.h — structural similarity (Wang et al. 2004) of two 8-bit images' luma: the
// perceptual metric `vkshade compare --rule perceptual` reads, and a figure every rule reports.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/image/image.h"

namespace engine {

/// SSIM of the luma (Rec. 601: 0.299 R + 0.587 G + 0.114 B, in levels) with the usual constants
/// (K1 0.01, K2 0.03, L 255) over an 11x11 Gaussian window of sigma 1.5. 1 is identical.
struct SsimStats {
    double mean = 1.0;  ///< over the compared pixels
    double min = 1.0;   ///< the lowest local SSIM of a compared pixel
    int min_x = -1, min_y = -1;
};

/// SSIM of `actual` against `expected` (same size, asserted). Masked pixels (mask != 0) take
/// `expected`'s value in both images, so the band contributes no difference, and are not
/// averaged.
SsimStats ssim(const ImageRgba8& actual, const ImageRgba8& expected,
               const std::vector<uint8_t>& mask);

}  // namespace engine
