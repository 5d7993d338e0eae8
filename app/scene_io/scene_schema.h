// app/scene_io/scene_schema.h — the scene-file keys: each key's path, the parameter it sets, and
// how it is read from and written to JSON, generated from the scene parameter table
// (app/params/scene_param_table.h).
//
// Reading (app/scene_io/scene_file.cpp) and writing (app/scene_io/scene_json.cpp) both walk this
// table, so a key cannot be written and not read, or read with another type than it is written
// with. Enumerations are spelled by engine/scene/enum_names.h, as the command line spells them.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/param.h"
#include "engine/scene/scene_params.h"

namespace app {

struct SceneKey {
    std::string_view path;  ///< "material.shininess": groups and the key, dot-separated
    engine::Param param;    ///< what the key sets (kNone for "description")
    /// Reads `value` into `params`; returns what the value must be ("a number") when it is not.
    /// `folder` is the scene file's, for relative paths.
    std::function<std::optional<std::string>(const nlohmann::json& value,
                                             engine::SceneParams& params,
                                             const std::filesystem::path& folder)>
        read;
    /// The key's value in `params`; empty for a key that is only read ("description").
    std::function<nlohmann::json(const engine::SceneParams& params)> write;
};

/// Every key, in the order a scene file lists them.
const std::vector<SceneKey>& scene_keys();

/// The key at `path` ("camera.eye"), or nullptr.
const SceneKey* find_scene_key(std::string_view path);

/// Whether `path` names a group of keys ("mesh", "camera"), whose value is an object.
bool is_scene_group(std::string_view path);

/// The key that sets `param` ("material.shininess"); "width and height" for Param::kImageSize;
/// "" when no key does.
std::string scene_key_of(engine::Param param);

}  // namespace app
