// app/probe/probe_options.h — `vkshade probe X,Y [scene flags]`'s command line: the pixel, the
// scene flags (app/cli/scene_command.h) and --frame.
#pragma once

#include <cstdint>
#include <string>

#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

struct ProbeOptions {
    Options base;       ///< the scene (and --size, --gpu, --validation, --help)
    std::string pixel;  ///< X,Y as typed
    uint32_t x = 0;     ///< the pixel's column, 0 at the left
    uint32_t y = 0;     ///< its row, 0 at the top
    int frame = 0;      ///< --frame K: with --move-light, t = K / fps
};

/// Parses argv (argv[0] is "probe"). Errors are kInvalidInput, one line naming the input: a pixel
/// that is not two integers, or that lies outside the frame's --size, is refused.
engine::Result<ProbeOptions> parse_probe_options(int argc, const char* const* argv);

}  // namespace app
