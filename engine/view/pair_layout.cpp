// engine/view/pair_layout.cpp — the pair view's two image rectangles.
#include "engine/view/pair_layout.h"

#include <algorithm>
#include <cmath>

namespace engine::view {

PairLayout pair_layout(uint32_t width, uint32_t height) {
    width = std::max(width, 1u);
    height = std::max(height, 1u);
    PairLayout layout;
    layout.image_width = std::max(width / 2, 1u);
    const double scaled = std::round(double(layout.image_width) * double(height) / double(width));
    layout.image_height = static_cast<uint32_t>(std::clamp(scaled, 1.0, double(height)));
    const auto w = static_cast<int32_t>(layout.image_width);
    const auto h = static_cast<int32_t>(layout.image_height);
    const int32_t y0 = (static_cast<int32_t>(height) - h) / 2;
    layout.left = {0, y0, w, y0 + h};
    const int32_t right_x0 = static_cast<int32_t>(width) - w;
    layout.right = {right_x0, y0, right_x0 + w, y0 + h};
    return layout;
}

}  // namespace engine::view
