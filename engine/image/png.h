// engine/image/png.h — PNG encoding (stb_image_write; write_png writes through
// engine/core/atomic_file.h) and decoding (stb_image, after a check of the file's chunks).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/image/image.h"

namespace engine {

/// Encodes an RGBA8 image as PNG bytes. `compression` is zlib's level 0..9 (stb's default is 8).
std::vector<uint8_t> encode_png(const ImageRgba8& image, int compression = 8);

/// encode_png + write_file_atomic.
Result<void> write_png(const std::filesystem::path& path, const ImageRgba8& image,
                       int compression = 8);

/// What a PNG's header (IHDR) says it holds.
struct PngInfo {
    uint32_t width = 0;
    uint32_t height = 0;
    int bit_depth = 0;   ///< 1, 2, 4, 8 or 16 bits per sample
    int color_type = 0;  ///< 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
    bool interlaced = false;
    bool has_transparency = false;  ///< an alpha channel, or a tRNS chunk (palette/colour key)

    /// "8-bit RGB", "16-bit grey+alpha", "4-bit palette", with ", interlaced" when it is.
    std::string describe() const;
};

/// Checks that `bytes` are a whole, undamaged PNG and returns its header: the signature, IHDR
/// first with valid fields, every chunk inside the file with a matching CRC, and IEND last. Errors
/// are kInvalidInput and start with `name`: "shot.png: not a PNG file (no PNG signature)",
/// "shot.png: truncated: the IDAT chunk at byte 41 needs 8192 bytes, the file has 100 left".
Result<PngInfo> inspect_png(std::span<const uint8_t> bytes, const std::string& name);

/// The bytes `info`'s image data inflates to: per row a filter byte and the packed samples, per
/// Adam7 pass when interlaced. What decoding must hold at least, known from the header alone.
uint64_t png_raw_bytes(const PngInfo& info);

/// A decoded PNG: every colour type and depth expanded to 8-bit RGBA.
struct DecodedPng {
    PngInfo info;
    ImageRgba8 image;  ///< grey becomes R = G = B; palettes are looked up; 16 bits round to 8
    /// The first pixel (row-major) that is not fully opaque in the file's own depth
    /// (alpha < 2^depth − 1, or a tRNS match), and its alpha in 0..1; x = -1 when all are opaque.
    int transparent_x = -1, transparent_y = -1;
    double transparent_alpha = 1.0;
};

/// inspect_png, then decodes. The image data is first inflated in a small buffer and refused when
/// it holds more than png_raw_bytes (a decompression bomb), so decoding holds the header's size
/// and no more. 16-bit samples are rounded to the nearest 8-bit level
/// (v8 = round(v16 · 255 / 65535)). Colour-space chunks (gAMA, cHRM, sRGB, iCCP) are ignored:
/// values are taken as stored. Errors are kInvalidInput naming `name`.
Result<DecodedPng> decode_png(std::span<const uint8_t> bytes, const std::string& name);

}  // namespace engine
