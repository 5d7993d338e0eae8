// engine/image/image.h — CPU images: what a read-back produces and what the reference renders.
#pragma once

#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace engine {

/// Linear float RGBA, row-major, row 0 at the top of the image.
struct ImageRgba32f {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<glm::vec4> pixels;

    glm::vec4& at(uint32_t x, uint32_t y) { return pixels[size_t{y} * width + x]; }
    const glm::vec4& at(uint32_t x, uint32_t y) const { return pixels[size_t{y} * width + x]; }
};

/// 8-bit RGBA, row-major, row 0 at the top, 4 bytes per pixel.
struct ImageRgba8 {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> bytes;
};

}  // namespace engine
