// app/compare/compare_check.h — the image `vkshade compare` was given: read, its structure
// checked, then decoded. How it measures up is app/compare/compare_rule.h.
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
    std::vector<uint8_t> bytes;
    engine::PngInfo info;
};

/// Reads the PNG at `path` and checks its chunks. Errors are kInvalidInput naming the file.
engine::Result<Candidate> read_candidate(const std::filesystem::path& path);

/// Decodes the candidate (any colour type and depth, as engine::decode_png) and refuses an image
/// that is not opaque. Errors are kInvalidInput naming the file.
engine::Result<engine::ImageRgba8> decode_candidate(const Candidate& candidate);

}  // namespace app
