// app/scene_io/scene_json.h — SceneParams as JSON: the "scene" object of capture.json and of scene
// files.
//
// Keys are snake_case and grouped as in SceneParams; every parameter is written, so a capture.json
// describes its run completely.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/scene/scene_params.h"

namespace app {

/// Every field of `params` as a JSON object.
nlohmann::json scene_to_json(const engine::SceneParams& params);

}  // namespace app
