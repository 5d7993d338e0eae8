// tests/support/png_writer.h — PNG files of every colour type and depth, written independently of
// the engine's encoder (stb_image_write only writes 8-bit RGB(A)): for the tests of PNG decoding
// and of `vkshade compare`'s input handling.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/image/image.h"

namespace vkshade_test {

struct RawPng {
    uint32_t width = 0;
    uint32_t height = 0;
    int bit_depth = 8;
    int color_type = 2;            ///< 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
    std::vector<uint8_t> samples;  ///< rows of packed samples (PNG's layout), no filter bytes
    std::vector<uint8_t> palette;  ///< PLTE: RGB triples (color_type 3)
    std::vector<uint8_t> trns;     ///< tRNS chunk data, written when not empty
    /// Chunks written after the header (and PLTE, tRNS), before the image data: type and data.
    std::vector<std::pair<std::string, std::vector<uint8_t>>> extra_chunks;
    /// The compressed data split into this many IDAT chunks (0: no image data at all), after
    /// `empty_idats` empty ones.
    size_t idat_pieces = 1;
    size_t empty_idats = 0;
};

/// Appends `v` big-endian, as PNG stores its 32-bit fields.
void put_be32(std::vector<uint8_t>& out, uint32_t v);
/// Appends one PNG chunk: its length, `type` (4 characters), `data` and their CRC.
void put_png_chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data);

/// A RawPng with these fields and no extra chunks.
RawPng raw_png(uint32_t width, uint32_t height, int bit_depth, int color_type,
               std::vector<uint8_t> samples, std::vector<uint8_t> palette = {});

/// A whole PNG file: signature, IHDR, PLTE and tRNS when given, the extra chunks, the IDAT chunks
/// (zlib), IEND.
std::vector<uint8_t> encode_raw_png(const RawPng& png);

/// `image`'s RGB as 16-bit samples (v16 = v8 · 257, so they round back exactly); alpha too when
/// `with_alpha`.
RawPng png_16bit(const engine::ImageRgba8& image, bool with_alpha = false);
/// The R channel as 8-bit grey; with `with_alpha`, grey+alpha.
RawPng png_grey(const engine::ImageRgba8& image, bool with_alpha = false);
/// A palette image of `image`'s colours (at most 256 distinct RGB values, asserted by the caller
/// through the returned palette's size: empty when there are more).
RawPng png_palette(const engine::ImageRgba8& image);
/// 8-bit RGBA.
RawPng png_rgba(const engine::ImageRgba8& image);

void write_bytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes);
std::vector<uint8_t> read_bytes(const std::filesystem::path& path);

}  // namespace vkshade_test
