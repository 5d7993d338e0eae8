// app/compare/compare_check.h — what `vkshade compare` checks: the image it was given, and how it
// measures up against the scene's rendering.
//
// The metric is the tests' (engine::compare_images over the pixels outside the reference's
// 1-pixel patch-boundary band, engine/reference/reference_renderer.h), computed in 8-bit levels so
// that a difference of n levels counts as exactly n.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "app/compare/compare_options.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/image/image_compare.h"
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

struct Verdict {
    bool same_size = true;          ///< false: nothing else was compared
    engine::ImageErrorStats stats;  ///< in 8-bit levels, tolerance = Thresholds::tolerance
    double within_percent = 0.0;    ///< 100 · (compared − over_tolerance) / compared
    double masked_fraction = 0.0;   ///< masked / all pixels
    bool mean_ok = false;
    bool within_ok = false;
    bool max_ok = false;  ///< always true without --max-abs

    bool match() const { return same_size && mean_ok && within_ok && max_ok; }
};

/// Compares `candidate` with `expected` outside `mask` (one byte per pixel of `expected`).
/// A size difference is a mismatch with nothing compared.
Verdict judge(const engine::ImageRgba8& candidate, const engine::ImageRgba8& expected,
              const std::vector<uint8_t>& mask, const Thresholds& thresholds);

}  // namespace app
