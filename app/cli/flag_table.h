// app/cli/flag_table.h — the command line's flags as a table: each value flag's name, help,
// default and setter, in the groups --help shows, and the on/off switches. The scene's flags come
// from the scene parameter table (app/params/scene_param_table.h).
//
// A setter converts a flag's text with app/common/text.h into Options, or returns the one-line
// kInvalidInput error that names the flag. app/cli/options.cpp runs the table through CLI11.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "engine/core/error.h"
#include "engine/scene/scene_params.h"

namespace app {

/// Converts one flag's text into Options; `flag` is the name for the error message.
using Setter = std::function<engine::Result<void>(const std::string& flag, const std::string& text,
                                                  Options& options)>;

struct ValueFlag {
    const char* name;
    std::string value_name;
    std::string help;
    std::string default_text;  ///< shown in --help; empty for flags with no default value
    Setter apply;
    /// The parameters the flag sets: an engine error about one of them is worded with the flag.
    std::vector<engine::Param> params = {};
};

struct FlagGroup {
    const char* title;
    std::vector<ValueFlag> flags;
};

/// Every value flag, in the groups and order --help lists them.
std::vector<FlagGroup> value_flag_groups();

/// The switch that sets `param` (--move-light, --no-lamp, --srgb, --no-fit, --two-sided: the
/// scene parameter table's switches; --validation), or nullptr: switches carry no value, so they
/// are not in value_flag_groups().
const char* switch_of(engine::Param param);

/// Adds the on/off switches (and the path options CLI11 stores directly) to `cli`, writing into
/// `o`; --list-gpus sets `list_gpus`.
void add_switches(CLI::App& cli, Options& o, bool& list_gpus);

/// Checks --shard against the rest of the command line: it needs --frames, and no more shards than
/// frames.
engine::Result<void> check_shard_option(const Options& options);

/// Checks --present against --vsync: an explicit --vsync on needs the swapchain.
engine::Result<void> check_present_option(const Options& options);

/// Checks --video against the rest of the command line: it needs --frames, and neither --shard
/// nor --resume.
engine::Result<void> check_video_option(const Options& options);

/// The scene file replaces the whole scene, so the switches that write into it are applied again
/// over it: flags win over the file whatever their order on the command line.
void reapply_scene_switches(const CLI::App& cli, engine::SceneParams& scene);

}  // namespace app
