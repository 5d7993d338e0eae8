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

#include "engine/core/error.h"
#include "engine/scene/scene_params.h"

namespace app {

/// Reads `path` over `base`. Errors are kInvalidInput and name the file, and the key where one is
/// at fault: "s.json: unknown key 'material.shinyness'", "s.json: 'width' must be an unsigned
/// integer, got 1.5"; the result must pass engine::validate. A relative "obj_path" is taken
/// relative to the file's folder.
engine::Result<engine::SceneParams> read_scene_file(const std::filesystem::path& path,
                                                    const engine::SceneParams& base = {});

/// read_scene_file for JSON text: `name` stands for the file in messages, `folder` resolves
/// relative OBJ paths.
engine::Result<engine::SceneParams> parse_scene_json(std::string_view text, const std::string& name,
                                                     const std::filesystem::path& folder,
                                                     const engine::SceneParams& base = {});

/// Writes scene_to_json(params), pretty-printed, through a temporary file and a rename.
/// An unwritable path is kInvalidInput naming `path`.
engine::Result<void> write_scene_file(const std::filesystem::path& path,
                                      const engine::SceneParams& params);

}  // namespace app
