// app/compare/compare_options.h — `vkshade compare`'s command line: the image, the scene flags
// (app/cli/scene_command.h) and compare's own flags.
#pragma once

#include <filesystem>
#include <string>

#include "app/cli/options.h"
#include "app/compare/compare_rule.h"
#include "engine/core/error.h"

namespace app {

struct CompareOptions {
    Options base;                   ///< the scene (and --gpu, --validation, --help)
    std::filesystem::path image;    ///< the PNG to check
    std::filesystem::path out_dir;  ///< --out: expected.png, difference.png, compare.json; empty:
                                    ///< write nothing
    ThresholdFlags given;           ///< the thresholds the flags set
    Thresholds thresholds;          ///< --rule's, with `given` applied
    double diff_scale = 12.0;       ///< --diff-scale: the difference drawn white, in levels
    int frame = 0;                  ///< --frame K: with --move-light, t = K / fps
    bool diagnose = false;          ///< --diagnose: on a mismatch, which parameter slip fits best
};

/// Parses argv (argv[0] is "compare"). Errors are kInvalidInput, one line naming the flag.
engine::Result<CompareOptions> parse_compare_options(int argc, const char* const* argv);

}  // namespace app
