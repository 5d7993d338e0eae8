// app/viewer/probe_window.h — the viewer's probe mode (key I): a left click on the view explains
// that pixel in a window, with the values `vkshade probe` prints (app/probe/probe_json.h), GPU
// and reference side by side, and draws N, L, V and R as arrows from the clicked point.
//
// The probe pipelines are made by the click (engine/rendering/probe_readback.h) and freed with
// it: the viewer draws with none of them.
#pragma once

#include <vulkan/vulkan.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "app/viewer/widget_rects.h"
#include "engine/core/context.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/scene_params.h"

namespace viewer {

class ProbeTool {
  public:
    /// Whether a left click probes (instead of orbiting).
    bool active() const { return active_; }
    /// Probe mode on or off; off closes the window and the arrows.
    void toggle();
    /// Probes pixel (x, y) of the view's frame (`params`, its size the view region's) at t, and
    /// shows it; a failure is shown in the window instead.
    void probe(const engine::Context& context, const engine::SceneParams& params, double t,
               uint32_t x, uint32_t y);
    /// Closes the window and the arrows when the scene drawn is no longer the one probed (the
    /// camera moved, a slider changed).
    void follow(const engine::SceneParams& drawn);
    /// Draws the window and the arrows over the view `region` (framebuffer pixels), noting them
    /// for the tests as "probe" and "probe_arrow_N", "_L", "_V", "_R".
    void draw(VkRect2D region, float ui_to_pixels, WidgetRects& rects);
    /// Whether the window is shown (a probe's values or its error).
    bool shown() const { return shown_.has_value() || !error_.empty(); }
    /// The arrows drawn in the last draw().
    int arrows_drawn() const { return arrows_drawn_; }

  private:
    void draw_arrows(VkRect2D region, float ui_to_pixels, WidgetRects& rects);
    void draw_window(VkRect2D region, float ui_to_pixels, WidgetRects& rects);

    bool active_ = false;
    std::optional<nlohmann::ordered_json> shown_;
    std::string error_;
    engine::SceneParams probed_;  // the scene of the probe shown
    engine::FrameDesc frame_;     // its frame: the arrows' projection
    int arrows_drawn_ = 0;
};

}  // namespace viewer
