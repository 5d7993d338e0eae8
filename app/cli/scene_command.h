// app/cli/scene_command.h — the command line of a subcommand that renders a scene (`vkshade
// compare`): the flag table's scene flags, plus the subcommand's own.
//
// The scene flags are the table's Mesh, Material, Light, Camera and transform and Scene file groups
// (without --save-scene), with --size, --clear-color, --fps, --srgb, --gpu and --validation:
// parsed by the same code as the main command line (defaults → scene file → flags, the same
// one-line errors), so a scene is described the same way everywhere.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "app/cli/flag_table.h"
#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

struct SceneCommand {
    std::string name;         ///< "vkshade compare", for --help's usage line
    std::string description;  ///< --help's first line
    std::string footer;       ///< --help's last lines (exit codes)
    /// The subcommand's own value flags, shown in their groups after the scene flags. Their
    /// setters may write outside Options, into the subcommand's own settings.
    std::vector<FlagGroup> own_flags;
    /// Adds the subcommand's positionals and switches to the parser (may be empty).
    std::function<void(CLI::App&)> add_own;
};

/// --frame K, for a subcommand that looks at one frame: K an integer >= 0 (with --move-light,
/// t = K / fps), written into `frame`, whose value is the default --help shows; `what` says what
/// the subcommand does with it ("compare with" frame K).
ValueFlag frame_flag(int& frame, const std::string& what);

/// Whether the table's flag `name` (in --help group `group`) is a scene flag (above).
bool is_scene_flag(const std::string& name, const std::string& group);

/// parse_options for `command`: argv[0] is the subcommand's name. Options::mode is kHelp (with
/// help_text) for --help and means nothing otherwise; the table's other flags (--frames, --out,
/// ...) are unknown options here.
engine::Result<Options> parse_scene_command(int argc, const char* const* argv,
                                            const SceneCommand& command);

}  // namespace app
