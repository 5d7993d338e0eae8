// app/viewer/viewer_app.h — the interactive viewer: one window, its frame loop, panel and input.
//
// Viewer ties the pieces together and owns the loop: wait for input (or animate), apply the
// panel's edits after validation, draw the scene into float images, show them through the
// composite pass with ImGui on top, present. It does no work it need not do: with no animation
// and no input it sleeps in glfwWaitEvents.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "app/cli/options.h"
#include "app/viewer/composite.h"
#include "app/viewer/frame_loop.h"
#include "app/viewer/orbit_camera.h"
#include "app/viewer/overlay.h"
#include "app/viewer/panel.h"
#include "app/viewer/window.h"
#include "engine/core/context.h"
#include "engine/rendering/renderer.h"

namespace viewer {

class Viewer {
  public:
    /// Builds the swapchain, pipelines and overlay for `window` on `context`; both must outlive
    /// the viewer.
    static engine::Result<std::unique_ptr<Viewer>> create(const app::Options& options,
                                                          const engine::Context& context,
                                                          Window& window);
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;
    ~Viewer();

    /// Runs until the window closes or Esc; the error of a failed frame otherwise.
    engine::Result<void> run();

  private:
    Viewer(const app::Options& options, const engine::Context& context, Window& window);
    engine::Result<void> frame(double t);
    void handle_input(const InputEvents& events);
    void handle_key(int key);
    /// Validates the draft (with the orbit camera and window size) and prepares the renderer;
    /// keeps the last valid parameters and reports why on failure.
    engine::Result<void> apply_draft(VkExtent2D extent, double t);
    /// Writes the drawn parameters (applied_) to `path`; errors go to the panel.
    void save_scene(const std::filesystem::path& path);
    /// Reads `path` over the drawn parameters into the draft; apply_draft then draws it or, if it
    /// cannot, restores the scene from before the load. Errors go to the panel.
    void load_scene(const std::filesystem::path& path);
    /// Back to `scene` after a loaded scene failed to draw.
    void restore_scene(const engine::SceneParams& scene, const std::string& error);
    engine::Result<void> ensure_targets(FrameData& data, uint32_t slot, VkExtent2D extent);
    void record_scene(const Frame& frame, double t);
    engine::Result<void> take_screenshot(uint32_t slot);
    void report_timing(double cpu_ms);
    std::string title() const;

    const app::Options& options_;
    const engine::Context& context_;
    Window& window_;
    VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
    std::optional<FrameLoop> loop_;
    engine::RenderPassHandle scene_pass_;
    engine::SceneRenderer renderer_;
    Composite composite_;
    std::optional<Overlay> overlay_;  // destroyed first: it draws into the window pass

    OrbitCamera orbit_;
    PanelState panel_;
    FrameStats stats_;
    PanelInfo info_;
    WidgetRects rects_;
    engine::SceneParams applied_;  // the last valid parameters: what is drawn
    std::string load_error_;       // sticky until the mesh changes again
    // The scene before a load, until apply_draft has drawn the loaded one (or restored this).
    std::optional<engine::SceneParams> before_load_;
    bool dragging_split_ = false;
    // --verbose: timings of the current second, printed once a second.
    std::vector<double> second_cpu_, second_gpu_;
    std::chrono::steady_clock::time_point second_start_;
};

}  // namespace viewer
