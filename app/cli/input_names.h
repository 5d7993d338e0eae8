// app/cli/input_names.h — engine errors about an input, worded for the command line.
//
// The engine names a parameter as an engine::Param (engine/core/param.h); here it becomes the flag
// that sets it ("--shininess: must be a finite number >= 0, got -1") or, when the --scene file set
// it and no flag overrode it, the file and its key ("s.json: material.shininess: must be ...").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/core/param.h"

namespace app {

/// The flag that sets `param` ("--shininess"); "" when none does.
std::string flag_of(engine::Param param);

/// Where the parameters of a run came from, for the wording below.
struct InputSources {
    std::filesystem::path scene_file;            ///< --scene, or empty
    std::vector<engine::Param> from_scene_file;  ///< what the file set and no flag overrode
};

/// `error` with its message worded for the command line when it is about one input; other errors
/// are returned unchanged. A flag that sets several parameters names which one: "--size: width
/// must be an integer in 1..16384, got 0".
engine::Error for_command_line(engine::Error error, const InputSources& sources = {});

}  // namespace app
