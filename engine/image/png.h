// engine/image/png.h — PNG encoding (stb_image_write); write_png writes through
// engine/atomic_file.h.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/core/error.h"
#include "engine/image/image.h"

namespace engine {

/// Encodes an RGBA8 image as PNG bytes. `compression` is zlib's level 0..9 (stb's default is 8).
std::vector<uint8_t> encode_png(const ImageRgba8& image, int compression = 8);

/// encode_png + write_file_atomic.
Result<void> write_png(const std::filesystem::path& path, const ImageRgba8& image,
                       int compression = 8);

}  // namespace engine
