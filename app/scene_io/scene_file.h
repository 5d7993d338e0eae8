// app/scene_io/scene_file.h — scene files: SceneParams read from and written to JSON (`--scene`,
// `--save-scene`).
//
// A scene file is the object scene_to_json writes (app/scene_io/scene_json.h); a capture.json,
// which holds that object under "scene" next to the device and timings, is read as a scene file
// too, so every capture can be replayed. Keys left out keep their current value (defaults, in the
// CLI).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"
#include "engine/scene/scene_params.h"

namespace app {

/// Reads `path` over `base`. Errors are kInvalidInput and name the file, and the key where one is
/// at fault: "s.json: unknown key 'material.shinyness'", "s.json: 'width' must be an unsigned
/// integer, got 1.5", "s.json: duplicate key 'camera.eye'", "s.json: the top level is an array,
/// not an object ..."; the result must pass engine::validate ("s.json: material.shininess: must be
/// a finite number >= 0, got -1"). A relative "obj_path" is taken relative to the file's folder.
/// `params_set`, when given, receives the parameters the file set.
engine::Result<engine::SceneParams> read_scene_file(
    const std::filesystem::path& path, const engine::SceneParams& base = {},
    std::vector<engine::Param>* params_set = nullptr);

/// read_scene_file for JSON text: `name` stands for the file in messages, `folder` resolves
/// relative OBJ paths.
engine::Result<engine::SceneParams> parse_scene_json(
    std::string_view text, const std::string& name, const std::filesystem::path& folder,
    const engine::SceneParams& base = {}, std::vector<engine::Param>* params_set = nullptr);

/// An input error about a parameter that the scene file `name` set, worded with its key:
/// "s.json: material.shininess: must be a finite number >= 0, got -1".
std::string scene_file_message(const std::string& name, const engine::Error& error);

/// Writes scene_to_json(params), pretty-printed, through a temporary file and a rename.
/// An unwritable path is kInvalidInput naming `path`.
engine::Result<void> write_scene_file(const std::filesystem::path& path,
                                      const engine::SceneParams& params);

}  // namespace app
