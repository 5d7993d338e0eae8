// app/viewer/viewer_app.h — the interactive viewer: one window and the loop that ties its parts.
//
// Each part has one job: FrameLoop (frame_loop.h) owns the swapchain and the frames in flight;
// SceneView (scene_view.h) what the 3D view draws; the panel (panel.h) the controls; FileActions
// (file_actions.h) scene files and screenshots; Overlay (overlay.h) ImGui. Viewer runs the loop:
// wait for input (or animate), lay out the panel and the view region beside it, apply the panel's
// edits after validation, record the view and ImGui into the swapchain image, present. With no
// animation and no input it sleeps in glfwWaitEvents.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "app/viewer/file_actions.h"
#include "app/viewer/frame_loop.h"
#include "app/viewer/frame_stats.h"
#include "app/viewer/orbit_camera.h"
#include "app/viewer/overlay.h"
#include "app/viewer/panel.h"
#include "app/viewer/panel_cache.h"
#include "app/viewer/probe_window.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/surface.h"
#include "app/viewer/widget_rects.h"
#include "app/viewer/window.h"
#include "engine/core/context.h"

namespace viewer {

class Viewer {
  public:
    using Clock = std::chrono::steady_clock;
    /// Builds the swapchain, renderer and overlay for `window` on `context`; both must outlive
    /// the viewer. The command line's scene must draw: a bad OBJ file is refused here (exit 2).
    static engine::Result<std::unique_ptr<Viewer>> create(const app::Options& options,
                                                          const engine::Context& context,
                                                          Window& window);
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;
    ~Viewer();

    /// Runs until the window closes, Esc, or --quit-after frames; the error of a failed frame
    /// otherwise.
    engine::Result<void> run();

  private:
    Viewer(const app::Options& options, const engine::Context& context, Window& window);
    /// One frame at light time t; `last_before_sleep`: no frame follows until the next input.
    engine::Result<void> frame(double t, bool last_before_sleep);
    /// Lays out and draws the ImGui frame (the panel beside the view region).
    void build_ui(double t, bool live);
    /// Writes what the Xvfb tests read (widget_rects.h): the view region, the scale's bar, states.
    void note_for_tests();
    /// Records the view and the panel into `frame`, through the panel keeper.
    engine::Result<void> record(const Frame& frame, double t);
    /// The 3D view: the window right of the panel, in framebuffer pixels.
    VkRect2D view_region(float panel_width) const;
    void handle_input(const InputEvents& events);
    void handle_key(int key);
    void handle_mouse(const InputEvents& events);
    /// Toggles the light's motion; stopping leaves it where it is.
    void toggle_motion(double t);
    /// Tries the panel's draft (with the orbit camera and the region's size) and shows why it was
    /// refused, if it was.
    engine::Result<void> apply_draft(VkExtent2D region, double t);
    /// The panel's camera requests: a mesh's first view, "frame the model".
    void move_camera_on_request(VkExtent2D region);
    /// Whether `candidate` waits for the "loading" message to be on screen (a big OBJ file).
    bool announce_loading(const engine::SceneParams& candidate);
    /// The OBJ loader's warnings since the last call, as the panel's message.
    void show_load_warnings();
    /// load_obj_mesh whose material warnings ("usemtl without any mtllib", an unreadable
    /// library) go to `warnings` for the panel as well as to stderr.
    static engine::MeshLoader loader_with_warnings(
        std::shared_ptr<std::vector<std::string>> warnings);

    // Frames drawn after the last input, so ImGui's hover and active states settle.
    static constexpr int kSettleFrames = 3;
    /// `live`: refresh the numbers that change every frame (else 4 times a second).
    void update_info(double t, bool live);
    void report_frame(double cpu_ms);
    const char* title() const;
    /// --quit-after's one-line summary and, with --verbose, what the viewer made.
    void print_summary();
    /// loop_ presenting into the window through MIT-SHM (`shm`) or a swapchain of `surface`;
    /// with --present auto a failed MIT-SHM set-up falls back to the swapchain.
    engine::Result<void> create_frame_loop(Surface surface, GLFWwindow* shm);

    const app::Options& options_;
    const engine::Context& context_;
    Window& window_;
    std::optional<FrameLoop> loop_;
    SceneView scene_;
    std::unique_ptr<PanelKeeper> panel_keeper_;  // where the panel's pixels come from
    std::optional<Overlay> overlay_;             // destroyed first: it draws into the window pass
    FileActions files_;
    ProbeTool probe_;  // probe mode (key I): the clicked pixel explained

    OrbitCamera orbit_;
    PanelState panel_;
    PanelInfo info_;
    FramePlot plot_;
    FramePlot plot_shown_;            // what the panel shows: plot_ as of its last refresh
    Clock::time_point live_shown_{};  // when the panel's live numbers were last refreshed
    FrameLog log_;
    WidgetRects rects_;
    VkRect2D region_{};  // where the last frame drew the view
    float ui_scale_ = 1.0f;
    double t_ = 0.0;          // the light's animation time
    std::string mesh_error_;  // a mesh that failed to load: sticky until the mesh changes
    engine::SceneParams last_good_draft_;  // the panel's last draft that validated
    // The OBJ loader's material warnings, for the panel's message.
    std::shared_ptr<std::vector<std::string>> load_warnings_ =
        std::make_shared<std::vector<std::string>>();
    // A big model's load: asked for, its message drawn into a frame, that frame presented.
    enum class LoadingStage { kNone, kAsked, kDrawn, kShown };
    LoadingStage loading_stage_ = LoadingStage::kNone;
    bool dragging_split_ = false;
    bool continuous_ = false;  // the last frame followed the one before it without a sleep
    int settle_ = 0;           // frames still to draw after the last input
};

}  // namespace viewer
