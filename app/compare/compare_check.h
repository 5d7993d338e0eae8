// app/compare/compare_check.h — the image `vkshade compare` was given: read, its structure and
// decoding cost checked, then decoded. How it measures up is app/compare/compare_rule.h.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/image/png.h"

namespace app {

/// The image to check, read whole and its structure checked (engine::inspect_png), not yet decoded.
struct Candidate {
    std::filesystem::path path;
    std::string bytes;
    engine::PngInfo info;
};

/// The largest image compare takes, in pixels (4096 x 4096). Decoding, rendering on the GPU, the
/// CPU reference (16 bytes a pixel) and the analyses peak at about 65 bytes a pixel: about
/// 1.1 GB at this size (README, "Images").
inline constexpr uint64_t kMaxComparePixels = uint64_t{4096} * 4096;

/// The largest file compare reads: what the largest image (kMaxComparePixels of 16-bit RGBA)
/// needs stored uncompressed, an eighth more for the framing, and 16 MiB of other chunks.
inline constexpr uint64_t kMaxCompareFileBytes =
    kMaxComparePixels * 8 + kMaxComparePixels + (uint64_t{16} << 20);

/// Reads the PNG at `path` (at most kMaxCompareFileBytes), checks its chunks and refuses, from
/// its header, an image of more than kMaxComparePixels or a file larger than its size can need.
/// Errors are kInvalidInput naming the file.
engine::Result<Candidate> read_candidate(const std::filesystem::path& path);

/// Decodes the candidate (any colour type and depth, as engine::decode_png) and refuses an image
/// that is not opaque. Errors are kInvalidInput naming the file.
engine::Result<engine::ImageRgba8> decode_candidate(const Candidate& candidate);

}  // namespace app
