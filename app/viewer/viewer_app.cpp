// app/viewer/viewer_app.cpp — the viewer's loop: input, layout, validation, recording, timing.
#include "app/viewer/viewer_app.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/scene_io/obj_loader.h"
#include "app/viewer/help_window.h"
#include "app/viewer/presenter_factory.h"
#include "app/viewer/shm_present.h"
#include "engine/view/annotations.h"

namespace viewer {

namespace {

using Clock = std::chrono::steady_clock;

// The panel's live numbers (frame times, the moving light's position) change at most this often:
// readable, and the panel's pixels can be reused in between (panel_cache.h).
constexpr std::chrono::milliseconds kLiveRefresh{250};

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

Viewer::Viewer(const app::Options& options, const engine::Context& context, Window& window)
    : options_(options),
      context_(context),
      window_(window),
      files_(options, context, app::load_obj_mesh),
      orbit_(options.scene.camera),
      log_(options.quit_after > 0) {
    panel_.draft = options.scene;
    last_good_draft_ = options.scene;
    set_path_field(panel_.obj_path, options.scene.mesh.obj_path);
    set_path_field(panel_.scene_path, files_.initial_scene_path().string());
    info_.device = context.device_info().name;
    info_.driver = context.device_info().driver_name + " " + context.device_info().driver_info;
    ui_scale_ = window.content_scale();
    panel_.view = options.view;  // --view, --split, --diff-scale
    panel_.view.ui_scale = ui_scale_;
}

Viewer::~Viewer() {
    // Every frame in flight must finish before the objects it uses are destroyed.
    if (loop_) {
        (void)loop_->wait_idle();  // teardown: a lost device has nothing left to wait for
    }
}

engine::Result<std::unique_ptr<Viewer>> Viewer::create(const app::Options& options,
                                                       const engine::Context& context,
                                                       Window& window) {
    std::unique_ptr<Viewer> v(new Viewer(options, context, window));
    auto surface = create_surface(context, window);
    if (!surface) {
        return std::unexpected(surface.error());
    }
    GLFWwindow* shm = shm_window(options, context, window);
    if (options.present == app::PresentChoice::kShm && shm == nullptr) {
        return engine::fail(engine::Error::Kind::kNoDevice,
                            "--present shm: " + shm_present_problem(context, window.get(), false));
    }
    if (auto made = v->create_frame_loop(std::move(*surface), shm); !made) {
        return std::unexpected(made.error());
    }
    // The command line's scene must draw before the window shows anything (a bad OBJ file is
    // refused here with exit code 2, as in capture mode).
    engine::SceneParams first = options.scene;
    const VkExtent2D extent = v->loop_->extent();
    first.width = extent.width;
    first.height = extent.height;
    auto scene =
        SceneView::create(context, v->loop_->render_pass(), loader_with_warnings(v->load_warnings_),
                          first, engine::Shortcuts::from(options.shortcuts));
    if (!scene) {
        return std::unexpected(scene.error());
    }
    v->scene_ = std::move(*scene);
    auto applied = v->scene_.apply(first, v->panel_.view, 0.0, *v->loop_);
    if (!applied) {
        return std::unexpected(applied.error());
    }
    if (*applied) {
        return std::unexpected(**applied);
    }
    auto overlay =
        Overlay::create(context, window.get(), v->loop_->render_pass(), v->loop_->min_image_count(),
                        v->loop_->image_count(), v->ui_scale_);
    if (!overlay) {
        return std::unexpected(overlay.error());
    }
    v->overlay_.emplace(std::move(*overlay));
    // The kept panel is one of the throughput shortcuts: `--shortcuts off` draws it every frame.
    auto keeper = make_panel_keeper(context, *v->loop_, options.shortcuts);
    if (!keeper) {
        return std::unexpected(keeper.error());
    }
    v->panel_keeper_ = std::move(*keeper);
    return v;
}

engine::Result<void> Viewer::run() {
    settle_ = kSettleFrames;
    Clock::time_point last = Clock::now();
    while (!window_.should_close() && !window_.gone()) {
        if (options_.quit_after > 0 && log_.frames() >= size_t(options_.quit_after)) {
            break;
        }
        const VkExtent2D extent = window_.framebuffer_extent();
        const bool hidden = window_.iconified() || extent.width == 0 || extent.height == 0;
        const engine::Light& light = scene_.applied().light;
        const bool animating = light.moving && light.speed != 0.0;
        // --quit-after measures frames back to back; otherwise an unchanged scene sleeps.
        const bool busy = animating || settle_ > 0 || options_.quit_after > 0;
        const bool block = hidden || !busy;
        if (block) {
            // The presenter may hold the last frame until the next begins: show it first.
            if (auto shown = loop_->show_presented(); !shown) {
                return shown;
            }
        }
        window_.process_events(block);
        continuous_ = !block;
        const InputEvents events = window_.take_events();
        if (events.any) {
            settle_ = kSettleFrames;
        }
        const Clock::time_point now = Clock::now();
        // Time runs only while the light moves, and never jumps by the time spent asleep.
        const double dt = std::min(std::chrono::duration<double>(now - last).count(), 0.1);
        last = now;
        if (window_.gone()) {
            break;
        }
        if (window_.iconified() || window_.framebuffer_extent().width == 0 ||
            window_.framebuffer_extent().height == 0) {
            continue;  // nothing to draw into: the next iteration sleeps until restored
        }
        handle_input(events);
        if (animating) {
            t_ += dt;
        }
        const bool last_before_sleep = !animating && settle_ == 1 && options_.quit_after == 0;
        if (auto done = frame(t_, last_before_sleep); !done) {
            if (window_.gone_after_sync()) {
                break;  // destroyed from outside mid-frame: its surface is lost, as it should be
            }
            loop_->note_error(done.error());  // the waits on the way out depend on it
            return done;
        }
        settle_ = std::max(settle_ - 1, 0);
    }
    if (auto idle = loop_->wait_idle(); !idle) {
        return idle;
    }
    print_summary();
    return {};
}

engine::Result<void> Viewer::create_frame_loop(Surface surface, GLFWwindow* shm) {
    auto presenter =
        make_presenter(context_, std::move(surface), options_.vsync.value_or(true), shm);
    auto loop =
        presenter ? FrameLoop::create(context_, std::move(*presenter), window_.framebuffer_extent())
                  : engine::Result<FrameLoop>(std::unexpected(presenter.error()));
    if (!loop && shm != nullptr && options_.present == app::PresentChoice::kAuto &&
        loop.error().vk_result == VK_SUCCESS) {
        // The system or the server refused the segments (shmget, or XShmAttach from another
        // machine): the swapchain works there. A Vulkan failure is the viewer's error as anywhere.
        if (options_.verbose) {
            std::printf("vkshade: presenting through the swapchain: %s\n",
                        loop.error().message.c_str());
        }
        auto again = create_surface(context_, window_);
        if (!again) {
            return std::unexpected(again.error());
        }
        return create_frame_loop(std::move(*again), nullptr);
    }
    if (!loop) {
        return std::unexpected(loop.error());
    }
    loop_.emplace(std::move(*loop));
    return {};
}

void Viewer::print_summary() {
    for (double ms : loop_->gpu_times()) {
        log_.gpu_time(ms);
    }
    loop_->clear_gpu_times();
    if (options_.quit_after > 0) {
        const VkExtent2D e = loop_->extent();
        char what[160];
        std::snprintf(what, sizeof(what), "%s, %s view %ux%u in a %ux%u window, %s present",
                      engine::to_string(scene_.applied().shading),
                      engine::view::to_string(scene_.view().mode), region_.extent.width,
                      region_.extent.height, e.width, e.height, loop_->present_name());
        std::printf("%s\n", log_.summary(what).c_str());
    }
    if (options_.verbose) {
        // What was made, by the viewer's own counters (the tests read this line).
        const SceneViewCounters c = scene_.counters();
        std::printf(
            "vkshade: viewer made %llu compare views (freed %llu) with %llu float "
            "targets; panel drawn %llu times in %zu frames\n",
            static_cast<unsigned long long>(c.compare_views_created),
            static_cast<unsigned long long>(c.compare_views_destroyed),
            static_cast<unsigned long long>(c.float_targets_created),
            static_cast<unsigned long long>(panel_keeper_->refreshes()), log_.frames());
        std::printf("vkshade: viewer drew with %s\n", scene_.describe().c_str());
    }
    std::fflush(stdout);
}

VkRect2D Viewer::view_region(float panel_width) const {
    const VkExtent2D fb = window_.framebuffer_extent();
    const float scale = ImGui::GetIO().DisplayFramebufferScale.x;
    const uint32_t x = std::min(uint32_t(std::lround(panel_width * scale)), fb.width - 1);
    return {{int32_t(x), 0}, {fb.width - x, fb.height}};
}

engine::Result<void> Viewer::apply_draft(VkExtent2D region, double t) {
    if (std::exchange(panel_.reset_requested, false)) {
        panel_.draft = engine::SceneParams{};
        orbit_.restart(panel_.draft.camera);
        panel_.view = engine::view::ViewSettings{};
        panel_.view.ui_scale = ui_scale_;
        panel_.scene_error.clear();
        set_path_field(panel_.obj_path, "");
    }
    if (auto camera = std::exchange(panel_.camera_request, std::nullopt)) {
        orbit_.move_to(*camera);
    }
    if (std::exchange(panel_.reset_camera_requested, false)) {
        orbit_.reset();
    }
    move_camera_on_request(region);
    engine::SceneParams candidate = panel_.draft;
    candidate.camera = orbit_.apply(panel_.draft.camera);
    candidate.width = region.width;
    candidate.height = region.height;
    if (announce_loading(candidate)) {
        return {};  // the scene before it keeps drawing, with the message over it
    }
    const bool mesh_changed = !(candidate.mesh == scene_.applied().mesh);
    auto outcome = scene_.apply(candidate, panel_.view, t, *loop_);
    if (loading_stage_ != LoadingStage::kNone) {
        settle_ = kSettleFrames;  // loaded (or refused): the frames after it drop the message
    }
    loading_stage_ = LoadingStage::kNone;
    panel_.loading.clear();
    if (!outcome) {
        return std::unexpected(outcome.error());
    }
    show_load_warnings();
    const engine::Error* refusal = *outcome ? &**outcome : nullptr;
    if (files_.settle_load(panel_, orbit_, refusal)) {
        return {};  // a loaded scene that cannot be drawn: the one from before is back
    }
    if (refusal == nullptr) {
        if (mesh_changed) {
            mesh_error_.clear();
        }
        panel_.error = mesh_error_;
        if (!(panel_.draft == last_good_draft_)) {  // an edit that draws: the refusal is old news
            panel_.refused = {};
            last_good_draft_ = panel_.draft;
        }
        return {};
    }
    if (engine::validate(candidate)) {
        // Valid but not drawable: its mesh did not load. Do not retry the file every frame.
        mesh_error_ = refusal->message;
        panel_.draft.mesh = scene_.applied().mesh;
        panel_.error = refusal->message;
        return {};
    }
    // A value validation refused: its control gets the last good value back and shows why
    // (panel_sections.cpp), where the user typed it.
    panel_.refused = {refusal->param, refusal->message};
    panel_.draft = last_good_draft_;
    panel_.error = mesh_error_;
    return {};
}

void Viewer::update_info(double t, bool live) {
    const engine::SceneParams& drawn = scene_.applied();
    info_.view = region_.extent;
    info_.present_mode = loop_->present_name();
    info_.triangles = scene_.triangle_count();
    info_.mesh_parts = &scene_.mesh_parts();
    info_.camera = drawn.camera;
    const Clock::time_point now = Clock::now();
    if (live || now - live_shown_ >= kLiveRefresh) {
        live_shown_ = now;
        info_.light_now = engine::light_position_at(drawn.light, t);
        plot_shown_ = plot_;
    }
    if (scene_.describe() != info_.pipeline) {  // a copy only when it changed
        info_.pipeline = scene_.describe();
    }
}

void Viewer::build_ui(double t, bool live) {
    overlay_->new_frame();
    update_info(t, live);
    const bool was_moving = panel_.draft.light.moving;
    const float panel_width = draw_panel(panel_, plot_shown_, info_, rects_);
    if (was_moving && !panel_.draft.light.moving) {
        panel_.draft.light.moving = true;  // the checkbox, as Space: stop where it is
        toggle_motion(t);
    }
    region_ = view_region(panel_width);
    const float ui_to_pixels = ImGui::GetIO().DisplayFramebufferScale.x;
    draw_help(panel_.help_open,
              (float(region_.offset.x) + 0.5f * float(region_.extent.width)) / ui_to_pixels,
              0.5f * float(region_.extent.height) / ui_to_pixels, rects_);
    probe_.follow(scene_.applied());
    probe_.draw(region_, ui_to_pixels, rects_);
    if (!panel_.loading.empty()) {
        const float scale = ImGui::GetIO().DisplayFramebufferScale.x;
        draw_loading(panel_.loading,
                     (float(region_.offset.x) + 0.5f * float(region_.extent.width)) / scale,
                     0.5f * float(region_.extent.height) / scale, rects_);
        if (loading_stage_ == LoadingStage::kAsked) {
            loading_stage_ = LoadingStage::kDrawn;
        }
    }
    if (rects_.enabled()) {
        note_for_tests();
    }
    rects_.flush();
    ImGui::Render();
}

void Viewer::note_for_tests() {
    const VkOffset2D o = region_.offset;
    rects_.note_rect("view",
                     {o.x, o.y, o.x + int(region_.extent.width), o.y + int(region_.extent.height)});
    rects_.note_value("popup_open", overlay_->popup_open() ? 1.0 : 0.0);
    rects_.note_value("help_open", panel_.help_open ? 1.0 : 0.0);
    rects_.note_value("probe_mode", probe_.active() ? 1.0 : 0.0);
    rects_.note_value("probe_open", probe_.shown() ? 1.0 : 0.0);
    rects_.note_value("probe_arrows", double(probe_.arrows_drawn()));
    rects_.note_value("panel_collapsed", panel_.collapsed ? 1.0 : 0.0);
    rects_.note_value("loading_shown", panel_.loading.empty() ? 0.0 : 1.0);
    rects_.note_value("refused_shown", panel_.refused_shown ? 1.0 : 0.0);
    rects_.note_value("shown_cpu_ms", plot_shown_.latest_cpu());
    rects_.note_value("shown_gpu_ms", plot_shown_.latest_gpu().value_or(-1.0));
    rects_.note_value("ui_scale", double(ui_scale_));
    const auto bar =
        engine::view::annotate(scene_.view(), region_.extent.width, region_.extent.height).bar;
    rects_.note_rect("scale_bar", {o.x + bar[0], o.y + bar[1], o.x + bar[2], o.y + bar[3]});
}

engine::Result<void> Viewer::record(const Frame& f, double t) {
    if (auto recorded = scene_.record_before_pass(f, t); !recorded) {
        return recorded;
    }
    // The panel's column: left of the view region, the window's height.
    const VkExtent2D column{uint32_t(region_.offset.x), f.extent.height};
    const glm::dvec3 c = scene_.applied().clear_color;
    const float clear[3] = {float(c.r), float(c.g), float(c.b)};
    // This frame's draws, on the stack: the scene over the view region, then ImGui's frame.
    class Draws final : public FrameDraws {
      public:
        Draws(SceneView& scene, Overlay& overlay, const Frame& frame, VkRect2D region, double t)
            : scene_(scene), overlay_(overlay), frame_(frame), region_(region), t_(t) {}
        VkRect2D view() const override { return region_; }
        void scene() const override { scene_.record_in_pass(frame_, region_, t_); }
        void imgui(VkCommandBuffer cmd) const override { overlay_.record(cmd); }

      private:
        SceneView& scene_;
        Overlay& overlay_;
        const Frame& frame_;
        VkRect2D region_;
        double t_;
    };
    return panel_keeper_->record(*loop_, f, column, clear, Draws(scene_, *overlay_, f, region_, t));
}

engine::Result<void> Viewer::frame(double t, bool last_before_sleep) {
    const Clock::time_point start = Clock::now();
    if (last_before_sleep) {
        // The panel of this frame stays on screen: show the GPU time of the frame before it
        // rather than one two frames old (or none, right after start).
        if (auto idle = loop_->wait_idle(); !idle) {
            return idle;
        }
    }
    plot_.push_gpu(loop_->last_gpu_ms());
    // Frames drawn back to back (a moving light, --quit-after) refresh the panel's live numbers
    // 4 times a second; frames drawn for an input show them as they are.
    const engine::Light& light = scene_.applied().light;
    const bool back_to_back = (light.moving && light.speed != 0.0) || options_.quit_after > 0;
    build_ui(t, /*live=*/!back_to_back);
    if (std::exchange(panel_.load_scene_requested, false)) {
        files_.load_scene(panel_, orbit_, scene_.applied());
    }
    if (auto applied = apply_draft(region_.extent, t); !applied) {
        return applied;
    }
    if (std::exchange(panel_.save_scene_requested, false)) {
        files_.save_scene(panel_, scene_.applied());  // after apply_draft: what this frame draws
    }
    const Clock::time_point wait_start = Clock::now();
    auto begun = loop_->begin(window_.framebuffer_extent());
    const double waited_ms = ms_since(wait_start);
    if (!begun) {
        return std::unexpected(begun.error());
    }
    if (!*begun) {
        panel_keeper_->invalidate();  // minimised or swapchain rebuilt: the next iteration draws
        return {};
    }
    if (auto recorded = record(**begun, t); !recorded) {
        return recorded;
    }
    if (auto ended = loop_->end(**begun); !ended) {
        return ended;
    }
    if (loading_stage_ == LoadingStage::kDrawn) {
        loading_stage_ = LoadingStage::kShown;  // on screen: the next frame loads the model
    }
    window_.set_title(title());
    if (std::exchange(panel_.screenshot_requested, false)) {
        files_.screenshot(panel_, scene_.applied(), scene_.view(), t);
    }
    report_frame(ms_since(start) - waited_ms);
    return {};
}

void Viewer::report_frame(double cpu_ms) {
    const Clock::time_point now = Clock::now();
    plot_.push_cpu(cpu_ms);
    plot_.set_interval(log_.presented(now, continuous_));
    for (double ms : loop_->gpu_times()) {
        log_.gpu_time(ms);
    }
    loop_->clear_gpu_times();
    if (!options_.verbose) {
        return;
    }
    char what[96];
    std::snprintf(what, sizeof(what), "%ux%u %s %s", region_.extent.width, region_.extent.height,
                  engine::to_string(scene_.applied().shading),
                  engine::view::to_string(scene_.view().mode));
    if (const std::string line = log_.second_line(now, what); !line.empty()) {
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
    }
}

const char* Viewer::title() const {
    // With a mistake drawn the compare views contrast it with the correct image (CompareView).
    const bool mistake = scene_.applied().mistake != engine::Mistake::kNone;
    switch (scene_.view().mode) {
        case ViewMode::kSplit:
            return mistake ? "vkshade - mistake | correct" : "vkshade - Phong | Gouraud";
        case ViewMode::kDifference:
            return mistake ? "vkshade - |mistake - correct|" : "vkshade - |Phong - Gouraud|";
        case ViewMode::kPair:
            return mistake ? "vkshade - mistake and correct side by side"
                           : "vkshade - Phong and Gouraud side by side";
        case ViewMode::kTerms:
            return "vkshade - ambient | diffuse | specular | sum";
        case ViewMode::kSingle:
            break;
    }
    const engine::Shading shading = scene_.applied().shading;
    return shading == engine::Shading::kPhong     ? "vkshade - Phong"
           : shading == engine::Shading::kGouraud ? "vkshade - Gouraud"
                                                  : "vkshade - Flat";
}

}  // namespace viewer
