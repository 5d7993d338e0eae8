// engine/view/pair_layout.h — where the pair view puts its two whole views in a view region.
//
// The pair view keeps the output's size (--size, the viewer's view region) and the scene's
// aspect: each half of the width shows the whole scene as the single view frames it, as large as
// fits half the width, centred vertically with black bars above and below (the labels sit in the
// bar below). Both images are one scene render of image_width × image_height, so the left one is
// what `--size image_width x image_height --shading phong` draws, the right one Gouraud's.
#pragma once

#include <cstdint>

#include "engine/view/annotations.h"

namespace engine::view {

struct PairLayout {
    uint32_t image_width = 1;  ///< each view's render size
    uint32_t image_height = 1;
    PixelRect left;   ///< the Phong view in region pixels
    PixelRect right;  ///< the Gouraud view
};

/// The pair view's layout in a region of `width` × `height` pixels (each at least 1): the images
/// are floor(width / 2) wide (at least 1) and round(image_width · height / width) high (1 to
/// height), the left one at x = 0, the right one ending at the region's right edge.
PairLayout pair_layout(uint32_t width, uint32_t height);

}  // namespace engine::view
