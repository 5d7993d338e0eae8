// engine/view/terms_layout.cpp — the terms view's four image rectangles.
#include "engine/view/terms_layout.h"

#include <algorithm>

namespace engine::view {

TermsLayout terms_layout(uint32_t width, uint32_t height) {
    width = std::max(width, 1u);
    height = std::max(height, 1u);
    TermsLayout layout;
    layout.image_width = std::max(width / 2, 1u);
    layout.image_height = std::max(height / 2, 1u);
    const auto w = static_cast<int32_t>(layout.image_width);
    const auto h = static_cast<int32_t>(layout.image_height);
    const int32_t right = static_cast<int32_t>(width) - w;
    const int32_t bottom = static_cast<int32_t>(height) - h;
    layout.cells = {PixelRect{0, 0, w, h}, PixelRect{right, 0, right + w, h},
                    PixelRect{0, bottom, w, bottom + h},
                    PixelRect{right, bottom, right + w, bottom + h}};
    return layout;
}

}  // namespace engine::view
