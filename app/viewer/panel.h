// app/viewer/panel.h — the ImGui control panel, docked at the left of the window.
//
// The panel edits a draft SceneParams and the view settings; the viewer validates the draft
// (engine::validate, the same check as the flags) before anything reaches the renderer, and shows
// the error in the panel while the last valid parameters keep drawing. Every control mirrors a
// flag of DESIGN.md and starts from the value the command line gave. The panel takes a column of
// the window (resizable by its right edge, collapsible to a strip with Tab or its « button); the
// 3D view is the rest, so the panel never covers the model.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "app/viewer/frame_stats.h"
#include "app/viewer/widget_rects.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"
#include "engine/view/view_settings.h"

namespace viewer {

using engine::view::ViewMode;

/// The panel column's background, drawn by a clear rather than by ImGui (cheaper on lavapipe).
inline constexpr float kPanelBackground[3] = {0.08f, 0.08f, 0.09f};

/// Facts the stats section shows, set when they change.
struct PanelInfo {
    std::string device;
    std::string driver;
    VkExtent2D view{0, 0};  ///< the 3D view's size in pixels
    size_t triangles = 0;
    const std::vector<engine::MeshPart>* mesh_parts = nullptr;  ///< an OBJ's materials, or null
    std::string pipeline;  ///< e.g. "phong[ambient+diffuse+specular, ccw]"
    const char* present_mode = "";
    glm::dvec3 light_now{0.0};  ///< where the (moving) light is this frame
    engine::Camera camera;      ///< the camera drawn (the orbit applied)
};

/// A value typed into a control that validation refused: the control shows its last good value
/// again, framed red, with `message` under it.
struct FieldRefusal {
    engine::Param param = engine::Param::kNone;
    std::string message;
};

/// What the panel edits and what it asks the viewer to do.
struct PanelState {
    engine::SceneParams draft;
    engine::view::ViewSettings view;
    float width = 0.0f;  ///< the panel's width in ImGui units (0: the default for the UI scale)
    bool collapsed = false;
    std::array<char, 1024> obj_path{};
    std::array<char, 1024> scene_path{};  ///< the scene file "save scene" and "load scene" use
    std::string error;                    ///< why the draft is not drawn, or ""
    std::string scene_error;              ///< why the last scene save or load failed, or ""
    std::string message;                  ///< last screenshot path and such
    FieldRefusal refused;                 ///< shown at its control until the next good edit
    bool refused_shown = false;           ///< a section drew `refused` this frame
    std::string loading;                  ///< "loading m.obj (31.2 MB)" while a big model loads
    /// A mesh chosen from the list: the camera moves to its first view (view_framing.h).
    std::optional<engine::MeshKind> first_view_requested;
    bool frame_model_requested = false;  ///< "frame the model": the camera fits its bounds
    bool help_open = false;              ///< the help window (F1, "?"; help_window.h) is shown
    std::optional<engine::Camera> camera_request;  ///< typed into the camera fields
    bool reset_requested = false;
    bool reset_camera_requested = false;
    bool screenshot_requested = false;
    bool save_scene_requested = false;
    bool load_scene_requested = false;
};

/// The panel's width when the viewer opens, in pixels at `ui_scale` (the window is this much wider
/// than --size, so the 3D view starts at the size the scene asks for).
int default_panel_width(float ui_scale);

/// Draws the panel for this ImGui frame and returns the width it takes from the left of the
/// window, in ImGui units (the 3D view is the rest).
float draw_panel(PanelState& state, const FramePlot& stats, const PanelInfo& info,
                 WidgetRects& rects);

/// Shows `path` in one of the panel's text fields (cut to the field's size).
void set_path_field(std::array<char, 1024>& field, const std::string& path);

/// Draws `text` in a box at the centre of the view region (`centre`, ImGui units): what the
/// window shows while a big model loads.
void draw_loading(const std::string& text, float centre_x, float centre_y, WidgetRects& rects);

}  // namespace viewer
