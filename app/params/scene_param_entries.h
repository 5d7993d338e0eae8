// app/params/scene_param_entries.h — the scene parameter table's entries, one function per --help
// group (app/params/scene_param_table.cpp puts them together). Internal to app/params.
#pragma once

#include <string>
#include <vector>

#include "app/params/scene_param_table.h"

namespace app::entries {

// The short names the entry files write their entries with.
using P = engine::Param;
using W = PanelControl::Widget;
using engine::Camera;
using engine::Light;
using engine::Material;
using engine::MeshParams;
using engine::MtlUse;
using engine::Transform;
using S = engine::SceneParams;
namespace L = engine::limits;

/// A bound as the engine's messages write it ("1e6").
inline std::string num(double value) {
    return engine::format_number(value);
}

std::vector<SceneParam> output_params();    ///< the image (app/params/scene_entries_mesh.cpp)
std::vector<SceneParam> mesh_params();      ///< the object and its mesh
std::vector<SceneParam> material_params();  ///< the material (app/params/scene_entries_light.cpp)
std::vector<SceneParam> light_params();
std::vector<SceneParam> camera_params();   ///< the camera and the object's transform
std::vector<SceneParam> overlay_params();  ///< app/params/scene_entries_overlay.cpp

}  // namespace app::entries
