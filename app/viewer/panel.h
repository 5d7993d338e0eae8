// app/viewer/panel.h — the ImGui control panel and the view overlays (split line, colour scale).
//
// The panel edits a draft SceneParams; the viewer validates the draft (engine::validate, the same
// check as the flags) before anything reaches the renderer, and shows the error in the panel
// while the last valid parameters keep drawing. Every control mirrors a flag of DESIGN.md and
// starts from the value the command line gave.
#pragma once

#include <array>
#include <map>
#include <string>

#include <vulkan/vulkan.h>

#include "app/viewer/composite.h"
#include "engine/scene/scene_params.h"

namespace viewer {

/// CPU and GPU frame times over the last few seconds, for the plot.
class FrameStats {
  public:
    static constexpr int kSamples = 240;
    void push(double cpu_ms, double gpu_ms);
    const float* cpu() const { return cpu_.data(); }
    const float* gpu() const { return gpu_.data(); }
    int count() const { return count_; }
    int offset() const { return head_; }  ///< oldest sample, for ImGui::PlotLines
    double latest_cpu() const { return latest_cpu_; }
    double latest_gpu() const { return latest_gpu_; }

  private:
    std::array<float, kSamples> cpu_{};
    std::array<float, kSamples> gpu_{};
    int head_ = 0;
    int count_ = 0;
    double latest_cpu_ = 0.0;
    double latest_gpu_ = 0.0;
};

/// Facts the stats section shows.
struct PanelInfo {
    std::string device;
    std::string driver;
    VkExtent2D extent{0, 0};
    size_t triangles = 0;
    std::string pipeline;  ///< e.g. "phong[ambient+diffuse+specular, ccw]"
    const char* present_mode = "";
};

/// What the panel edits and what it asks the viewer to do.
struct PanelState {
    engine::SceneParams draft;
    ViewMode view = ViewMode::kSingle;
    float split = 0.5f;       ///< split line, as a fraction of the width
    float diff_scale = 0.1f;  ///< |Phong − Gouraud| that maps to white
    std::array<char, 1024> obj_path{};
    std::array<char, 1024> scene_path{};  ///< the scene file "save scene" and "load scene" use
    std::string error;                    ///< why the draft is not drawn, or ""
    std::string scene_error;              ///< why the last scene save or load failed, or ""
    std::string message;                  ///< last screenshot path and such
    bool reset_requested = false;
    bool screenshot_requested = false;
    bool save_scene_requested = false;
    bool load_scene_requested = false;
};

/// Screen rectangles of the panel's controls by name, written as JSON to the file named by
/// VKSHADE_VIEWER_WIDGETS when set, so the Xvfb test can click and drag real controls.
class WidgetRects {
  public:
    WidgetRects();
    /// Records the last ImGui item under `name`.
    void note(const std::string& name);
    /// Records the current ImGui window under `name`.
    void note_window(const std::string& name);
    /// Writes the file when the layout changed since the last write.
    void flush();

  private:
    std::string path_;
    std::map<std::string, std::array<int, 4>> rects_;
    std::string written_;
};

/// Draws the panel window for this ImGui frame.
void draw_panel(PanelState& state, const FrameStats& stats, const PanelInfo& info,
                WidgetRects& rects);

/// Draws the split line and the "Phong" / "Gouraud" labels, or the heat map's colour scale.
void draw_view_overlay(const PanelState& state, VkExtent2D extent);

}  // namespace viewer
