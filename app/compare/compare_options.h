// app/compare/compare_options.h — `vkshade compare`'s command line: the image, the scene flags
// (app/cli/scene_command.h) and compare's own flags.
#pragma once

#include <filesystem>
#include <limits>
#include <string>

#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

/// When an image matches, in 8-bit levels (1 level = 1/255) over the pixels outside the
/// silhouette band.
struct Thresholds {
    double max_mean = 1.0;     ///< --max-mean: mean |difference| over pixels and RGB at most this
    double tolerance = 3.0;    ///< --tolerance: a pixel is within when its largest |diff| <= this
    double min_within = 99.5;  ///< --min-within: at least this percentage of pixels within
    /// --max-abs: no pixel's largest |diff| above this; off (infinite) unless given, because the
    /// issue's rule is the two above. It catches what they let through: a displacement by a few
    /// pixels differs greatly in only a thin line of pixels.
    double max_abs = std::numeric_limits<double>::infinity();
};

struct CompareOptions {
    Options base;                   ///< the scene (and --gpu, --validation, --help)
    std::filesystem::path image;    ///< the PNG to check
    std::filesystem::path out_dir;  ///< --out: expected.png, difference.png, compare.json; empty:
                                    ///< write nothing
    Thresholds thresholds;
    double diff_scale = 12.0;  ///< --diff-scale: the difference drawn white, in levels
    int frame = 0;             ///< --frame K: with --move-light, t = K / fps
};

/// Parses argv (argv[0] is "compare"). Errors are kInvalidInput, one line naming the flag.
engine::Result<CompareOptions> parse_compare_options(int argc, const char* const* argv);

}  // namespace app
