// engine/view/terms_layout.h — where the terms view puts its four images in a view region.
//
// The terms view (`--view terms`) keeps the output's size, as the pair view does, and shows the
// ambient, diffuse and specular terms alone and their sum in a 2×2 grid with one camera:
// ambient | diffuse on top, specular | sum below. Each cell is half the region in each direction,
// so it has the scene's aspect and shows the whole scene as the single view frames it; each is
// one scene render of image_width × image_height, the `--size image_width x image_height
// --terms NAME` capture of the same scene.
#pragma once

#include <array>
#include <cstdint>

#include "engine/view/annotations.h"

namespace engine::view {

struct TermsLayout {
    uint32_t image_width = 1;  ///< each cell's render size
    uint32_t image_height = 1;
    /// ambient, diffuse, specular, sum, in region pixels: the left cells start at x = 0, the
    /// right ones end at the region's right edge; the top cells at y = 0, the bottom ones end
    /// at its bottom edge (an odd size leaves a black line between them).
    std::array<PixelRect, 4> cells;
};

/// The terms view's layout in a region of `width` × `height` pixels (each at least 1): cells of
/// floor(width / 2) × floor(height / 2), each at least 1.
TermsLayout terms_layout(uint32_t width, uint32_t height);

}  // namespace engine::view
