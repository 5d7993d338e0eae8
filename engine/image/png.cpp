// engine/image/png.cpp — PNG encoding through stb_image_write.
//
// This file owns stb_image_write's implementation. Its compression level is a global of the
// library: encode_png sets it before every call, so the last caller's level is the one used.
#include "engine/image/png.h"

#include "engine/core/atomic_file.h"

#include <algorithm>
#include <cassert>

#include "engine/image/stb_warnings_off.h"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>
#include "engine/image/stb_warnings_on.h"

namespace engine {

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const auto* begin = static_cast<const uint8_t*>(data);
    out->insert(out->end(), begin, begin + size);
}

}  // namespace

std::vector<uint8_t> encode_png(const ImageRgba8& image, int compression) {
    assert(image.bytes.size() == size_t{image.width} * image.height * 4 &&
           "encode_png: the image must hold 4 bytes per pixel");
    std::vector<uint8_t> out;
    stbi_write_png_compression_level = std::clamp(compression, 0, 9);
    const int width = static_cast<int>(image.width);
    const int height = static_cast<int>(image.height);
    const int ok =
        stbi_write_png_to_func(append_bytes, &out, width, height, 4, image.bytes.data(), width * 4);
    if (ok == 0) {
        out.clear();
    }
    return out;
}

Result<void> write_png(const std::filesystem::path& path, const ImageRgba8& image,
                       int compression) {
    const std::vector<uint8_t> bytes = encode_png(image, compression);
    if (bytes.empty()) {
        return fail(Error::Kind::kIo, path.string() + ": PNG encoding failed");
    }
    return write_file_atomic(path, bytes);
}

}  // namespace engine
