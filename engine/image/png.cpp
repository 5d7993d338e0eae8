// engine/image/png.cpp — PNG encoding through stb_image_write, and the size of a header's raw data.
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

uint64_t png_raw_bytes(const PngInfo& info) {
    const uint64_t channels = info.color_type == 0 || info.color_type == 3 ? 1
                              : info.color_type == 4                       ? 2
                              : info.color_type == 2                       ? 3
                                                                           : 4;
    const uint64_t bits = channels * static_cast<uint64_t>(info.bit_depth);
    const auto rows = [&](uint64_t w, uint64_t h) {
        return w == 0 || h == 0 ? 0 : h * (1 + (w * bits + 7) / 8);
    };
    if (!info.interlaced) {
        return rows(info.width, info.height);
    }
    // Adam7: each pass's first column and row, and its steps.
    constexpr uint64_t x0[] = {0, 4, 0, 2, 0, 1, 0}, dx[] = {8, 8, 4, 4, 2, 2, 1};
    constexpr uint64_t y0[] = {0, 0, 4, 0, 2, 0, 1}, dy[] = {8, 8, 8, 4, 4, 2, 2};
    uint64_t total = 0;
    for (size_t p = 0; p < 7; ++p) {
        const uint64_t w = info.width > x0[p] ? (info.width - x0[p] + dx[p] - 1) / dx[p] : 0;
        const uint64_t h = info.height > y0[p] ? (info.height - y0[p] + dy[p] - 1) / dy[p] : 0;
        total += rows(w, h);
    }
    return total;
}

}  // namespace engine
