// app/compare/compare_rule.h — when `vkshade compare` calls an image a match: the three rules
// (--rule strict|raster|perceptual), their thresholds, and the verdict with every check's result.
//
// Everything is in 8-bit levels (1 = 1/255) over the pixels outside the reference's 1-pixel band
// at silhouettes and edges. A threshold that is infinite (or -infinite for SSIM) is a check the
// rule does not make.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "engine/image/difference_analysis.h"
#include "engine/image/image.h"
#include "engine/image/ssim.h"

namespace app {

/// strict: every pixel within 1 level. raster (the default): what two correct rasterisers
/// disagree on and nothing else. perceptual: a local SSIM threshold only.
enum class Rule { kStrict, kRaster, kPerceptual };

const char* to_string(Rule rule);
std::optional<Rule> parse_rule(const std::string& text);

/// The side of the window over which the raster rule looks for a systematic shift.
inline constexpr int kShiftWindow = 16;

struct Thresholds {
    Rule rule = Rule::kRaster;
    double max_mean = 1.0;     ///< --max-mean: mean |difference| over pixels and RGB at most this
    double tolerance = 2.0;    ///< --tolerance: a pixel is over when its largest |diff| > this
    double min_within = 99.5;  ///< --min-within: at least this percentage of pixels not over
    double max_abs = 12.0;     ///< --max-abs: no pixel's largest |diff| above this
    double max_region = 3.0;   ///< --max-region: no connected region over the tolerance larger
    double max_shift = 1.5;    ///< --max-shift: no 16x16 window's mean signed diff beyond this
    /// --min-ssim: no pixel's local SSIM below this (off: -infinity)
    double min_ssim = -std::numeric_limits<double>::infinity();
};

/// The thresholds flags gave; the others come from the rule.
struct ThresholdFlags {
    std::optional<double> max_mean, tolerance, min_within, max_abs, max_region, max_shift, min_ssim;
};

/// The rule's thresholds, each replaced by the flag's value where one was given.
Thresholds thresholds_for(Rule rule, const ThresholdFlags& flags);

struct Verdict {
    bool same_size = true;  ///< false: nothing else was compared
    engine::DifferenceAnalysis diff;
    engine::SsimStats ssim;
    double within_percent = 0.0;   ///< 100 · (compared − over_tolerance) / compared
    double masked_fraction = 0.0;  ///< masked / all pixels
    bool mean_ok = false, within_ok = false, max_ok = false, region_ok = false, shift_ok = false,
         ssim_ok = false;

    bool match() const {
        return same_size && mean_ok && within_ok && max_ok && region_ok && shift_ok && ssim_ok;
    }
    /// The names of the checks that failed, in the line's order: "mean", "max", "within",
    /// "region", "shift", "ssim" (empty on a match; "size" when the sizes differ).
    std::vector<std::string> failed() const;
};

/// Compares `candidate` with `expected` outside `mask` (one byte per pixel of `expected`).
/// A size difference is a mismatch with nothing compared.
Verdict judge(const engine::ImageRgba8& candidate, const engine::ImageRgba8& expected,
              const std::vector<uint8_t>& mask, const Thresholds& thresholds);

}  // namespace app
