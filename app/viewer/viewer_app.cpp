// app/viewer/viewer_app.cpp — the viewer's loop: input, validation, recording, timing.
#include "app/viewer/viewer_app.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <utility>

#include "app/common/stats.h"
#include "app/scene_io/obj_loader.h"
#include "app/scene_io/scene_file.h"
#include "app/viewer/screenshot.h"
#include "engine/core/gpu_image.h"
#include "engine/rendering/pipelines.h"

namespace viewer {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Shows `path` in one of the panel's text fields (cut to the field's size).
void set_path_field(std::array<char, 1024>& field, const std::string& path) {
    field.fill('\0');
    std::strncpy(field.data(), path.c_str(), field.size() - 1);
}

engine::SceneParams with_shading(engine::SceneParams p, engine::Shading shading) {
    p.shading = shading;
    return p;
}

}  // namespace

Viewer::Viewer(const app::Options& options, const engine::Context& context, Window& window)
    : options_(options),
      context_(context),
      window_(window),
      orbit_(options.scene.camera),
      applied_(options.scene) {
    panel_.draft = options.scene;
    set_path_field(panel_.obj_path, options.scene.mesh.obj_path);
    // The scene field starts at the file the command line named, else beside the screenshots.
    const std::filesystem::path scene = !options.save_scene.empty() ? options.save_scene
                                        : !options.scene_file.empty()
                                            ? options.scene_file
                                            : options.out_dir / "scene.json";
    set_path_field(panel_.scene_path, scene.string());
    info_.device = context.device_info().name;
    info_.driver = context.device_info().driver_name + " " + context.device_info().driver_info;
    second_start_ = Clock::now();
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
    auto surface = window.create_surface(context.instance());
    if (!surface) {
        return std::unexpected(surface.error());
    }
    VkBool32 can_present = VK_FALSE;
    if (VkResult r = vkGetPhysicalDeviceSurfaceSupportKHR(
            context.physical_device(), context.queue_family(), *surface, &can_present);
        r != VK_SUCCESS) {
        vkDestroySurfaceKHR(context.instance(), *surface, nullptr);
        return engine::vk_fail("vkGetPhysicalDeviceSurfaceSupportKHR", r);
    }
    if (can_present != VK_TRUE) {
        vkDestroySurfaceKHR(context.instance(), *surface, nullptr);
        return engine::fail(engine::Error::Kind::kNoDevice,
                            "device '" + context.device_info().name +
                                "' cannot present to this window; try another --gpu");
    }
    auto loop = FrameLoop::create(context, Surface(context.instance(), *surface),
                                  window.framebuffer_extent(), options.vsync);
    if (!loop) {
        return std::unexpected(loop.error());
    }
    v->loop_.emplace(std::move(*loop));
    auto depth = engine::choose_depth_format(context);
    if (!depth) {
        return std::unexpected(depth.error());
    }
    v->depth_format_ = *depth;
    auto pass = create_scene_pass(context, *depth);
    if (!pass) {
        return std::unexpected(pass.error());
    }
    v->scene_pass_ = std::move(*pass);
    auto renderer = engine::SceneRenderer::create(context, v->scene_pass_.get(), kFramesInFlight,
                                                  app::load_obj_mesh);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    v->renderer_ = std::move(*renderer);
    // The command line's scene must draw before the window shows anything (a bad OBJ file is
    // refused here with exit code 2, as in capture mode).
    const VkExtent2D extent = v->loop_->swapchain().extent();
    v->applied_.width = extent.width;
    v->applied_.height = extent.height;
    if (auto ready = v->renderer_.prepare(v->applied_, 0.0); !ready) {
        return std::unexpected(ready.error());
    }
    auto composite = Composite::create(context, v->loop_->render_pass(), kFramesInFlight);
    if (!composite) {
        return std::unexpected(composite.error());
    }
    v->composite_ = std::move(*composite);
    const engine::Swapchain& sc = v->loop_->swapchain();
    auto overlay = Overlay::create(context, window.get(), v->loop_->render_pass(),
                                   sc.min_image_count(), sc.image_count());
    if (!overlay) {
        return std::unexpected(overlay.error());
    }
    v->overlay_.emplace(std::move(*overlay));
    return v;
}

engine::Result<void> Viewer::run() {
    // Frames drawn after the last input, so ImGui's hover and active states settle.
    constexpr int kSettleFrames = 3;
    int settle = kSettleFrames;
    double t = 0.0;
    Clock::time_point last = Clock::now();
    while (!window_.should_close()) {
        const VkExtent2D extent = window_.framebuffer_extent();
        const bool hidden = window_.iconified() || extent.width == 0 || extent.height == 0;
        const bool busy = applied_.light.moving || settle > 0;
        window_.process_events(/*block=*/hidden || !busy);
        const InputEvents events = window_.take_events();
        if (events.any) {
            settle = kSettleFrames;
        }
        const Clock::time_point now = Clock::now();
        // Time runs only while the light moves, and never jumps by the time spent asleep.
        const double dt = std::min(std::chrono::duration<double>(now - last).count(), 0.1);
        last = now;
        if (window_.iconified() || window_.framebuffer_extent().width == 0 ||
            window_.framebuffer_extent().height == 0) {
            continue;  // nothing to draw into: the next iteration sleeps until restored
        }
        handle_input(events);
        if (applied_.light.moving) {
            t += dt;
        }
        if (auto done = frame(t); !done) {
            return done;
        }
        settle = std::max(settle - 1, 0);
    }
    return loop_->wait_idle();
}

void Viewer::handle_key(int key) {
    switch (key) {
        case GLFW_KEY_ESCAPE:
            window_.request_close();
            break;
        case GLFW_KEY_G:
            panel_.draft.shading = engine::Shading::kGouraud;
            break;
        case GLFW_KEY_P:
            panel_.draft.shading = engine::Shading::kPhong;
            break;
        case GLFW_KEY_SPACE:
            panel_.draft.light.moving = !panel_.draft.light.moving;
            break;
        case GLFW_KEY_R:
            orbit_.reset();
            break;
        case GLFW_KEY_C:
            panel_.view = static_cast<ViewMode>((static_cast<int>(panel_.view) + 1) % 3);
            break;
        case GLFW_KEY_F12:
            panel_.screenshot_requested = true;
            break;
        default:
            break;
    }
}

void Viewer::handle_input(const InputEvents& ev) {
    if (!overlay_->wants_keyboard()) {
        for (int key : ev.keys_pressed) {
            handle_key(key);
        }
    }
    const bool mouse_free = !overlay_->wants_mouse();
    const VkExtent2D extent = window_.framebuffer_extent();
    const double split_px = double(panel_.split) * double(extent.width);
    if (ev.pressed[GLFW_MOUSE_BUTTON_LEFT] && mouse_free && panel_.view == ViewMode::kSplit &&
        std::abs(ev.press_x - split_px) < 8.0) {
        dragging_split_ = true;
    }
    if (!window_.button_down(GLFW_MOUSE_BUTTON_LEFT)) {
        dragging_split_ = false;
    }
    if (dragging_split_) {
        double x = 0.0, y = 0.0;
        window_.cursor(x, y);
        panel_.split = std::clamp(float(x / std::max(double(extent.width), 1.0)), 0.0f, 1.0f);
    } else if (mouse_free) {
        orbit_.orbit(ev.drag_dx[GLFW_MOUSE_BUTTON_LEFT], ev.drag_dy[GLFW_MOUSE_BUTTON_LEFT]);
        orbit_.pan(ev.drag_dx[GLFW_MOUSE_BUTTON_RIGHT], ev.drag_dy[GLFW_MOUSE_BUTTON_RIGHT],
                   double(extent.height), applied_.camera.fov_deg);
        orbit_.zoom(ev.scroll);
    }
    for (const std::string& path : ev.dropped_paths) {
        if (path.ends_with(".obj")) {
            set_path_field(panel_.obj_path, path);
            panel_.draft.mesh.kind = engine::MeshKind::kObj;
            panel_.draft.mesh.obj_path = path;
        } else if (path.ends_with(".json")) {
            set_path_field(panel_.scene_path, path);
            load_scene(path);
        }
    }
}

void Viewer::save_scene(const std::filesystem::path& path) {
    if (path.empty()) {
        panel_.scene_error = "save scene: no file named";
        return;
    }
    std::error_code ec;  // an uncreatable folder shows as write_scene_file's error
    if (path.has_parent_path()) {
        std::filesystem::create_directories(path.parent_path(), ec);
    }
    if (auto saved = app::write_scene_file(path, applied_); !saved) {
        panel_.scene_error = saved.error().message;
        std::fprintf(stderr, "vkshade: error: %s\n", saved.error().message.c_str());
        return;
    }
    panel_.scene_error.clear();
    panel_.message = "saved scene " + path.string();
    std::printf("vkshade: saved scene %s\n", path.c_str());
    std::fflush(stdout);
}

void Viewer::load_scene(const std::filesystem::path& path) {
    if (path.empty()) {
        panel_.scene_error = "load scene: no file named";
        return;
    }
    // Over the drawn parameters, so keys the file leaves out keep what is on screen.
    auto loaded = app::read_scene_file(path, applied_);
    if (!loaded) {
        panel_.scene_error = loaded.error().message;  // the current scene keeps drawing
        std::fprintf(stderr, "vkshade: error: %s\n", loaded.error().message.c_str());
        return;
    }
    if (!before_load_) {
        before_load_ = applied_;
    }
    panel_.draft = *loaded;
    orbit_.restart(loaded->camera);
    set_path_field(panel_.obj_path, loaded->mesh.obj_path);
    panel_.scene_error.clear();
    panel_.message = "loaded scene " + path.string();
}

void Viewer::restore_scene(const engine::SceneParams& scene, const std::string& error) {
    panel_.draft = scene;
    orbit_.restart(scene.camera);
    set_path_field(panel_.obj_path, scene.mesh.obj_path);
    panel_.scene_error = error;
    panel_.message.clear();
}

engine::Result<void> Viewer::apply_draft(VkExtent2D extent, double t) {
    if (panel_.reset_requested) {
        panel_.reset_requested = false;
        panel_.draft = engine::SceneParams{};
        orbit_.restart(panel_.draft.camera);
        panel_.view = ViewMode::kSingle;
        panel_.scene_error.clear();
    }
    engine::SceneParams candidate = panel_.draft;
    candidate.camera = orbit_.apply(panel_.draft.camera);
    candidate.width = extent.width;
    candidate.height = extent.height;
    if (auto valid = engine::validate(candidate); !valid) {
        if (before_load_) {  // a loaded scene that does not fit this window: keep the old one
            restore_scene(*std::exchange(before_load_, std::nullopt), valid.error().message);
            return {};
        }
        panel_.error = valid.error().message;  // the last valid parameters keep drawing
        return {};
    }
    const bool mesh_changed = !(candidate.mesh == applied_.mesh);
    if (mesh_changed) {
        // The old mesh's buffers may still be read by a frame in flight.
        if (auto idle = loop_->wait_idle(); !idle) {
            return idle;
        }
    }
    auto ready = renderer_.prepare(candidate, t);
    if (ready && panel_.view != ViewMode::kSingle) {
        // The compare views draw both modes; Gouraud's pipeline is built on first use.
        const engine::Shading other = candidate.shading == engine::Shading::kPhong
                                          ? engine::Shading::kGouraud
                                          : engine::Shading::kPhong;
        ready = renderer_.prepare(with_shading(candidate, other), t);
    }
    if (!ready && before_load_) {
        // A loaded scene whose mesh does not load: the whole scene from before comes back.
        restore_scene(*std::exchange(before_load_, std::nullopt), ready.error().message);
        (void)renderer_.prepare(applied_, t);
        return {};
    }
    before_load_.reset();
    if (!ready) {
        load_error_ = ready.error().message;
        panel_.draft.mesh = applied_.mesh;  // do not retry a failing file every frame
        (void)renderer_.prepare(applied_, t);
        panel_.error = load_error_;
        return {};
    }
    if (mesh_changed) {
        load_error_.clear();
    }
    panel_.error = load_error_;
    applied_ = candidate;
    return {};
}

engine::Result<void> Viewer::ensure_targets(FrameData& data, uint32_t slot, VkExtent2D extent) {
    const VkExtent2D have = data.scene_a.extent();
    if (have.width == extent.width && have.height == extent.height) {
        return {};
    }
    // This slot's fence has signalled: nothing in flight uses its images.
    for (SceneTarget* target : {&data.scene_a, &data.scene_b}) {
        auto fresh = SceneTarget::create(context_, scene_pass_.get(), depth_format_, extent);
        if (!fresh) {
            return std::unexpected(fresh.error());
        }
        *target = std::move(*fresh);
    }
    composite_.bind_images(slot, data.scene_a.view(), data.scene_b.view());
    return {};
}

void Viewer::record_scene(const Frame& frame, double t) {
    FrameData& data = loop_->data(frame.slot);
    if (panel_.view == ViewMode::kSingle) {
        (void)renderer_.prepare(applied_, t);
        renderer_.record(frame.cmd, frame.slot, data.scene_a.framebuffer(), frame.extent, applied_,
                         t);
        return;
    }
    // Compare views: Phong on the left (image a), Gouraud on the right (image b). Both draws
    // write the same uniforms into the slot's buffer (only the pipeline differs).
    const engine::SceneParams phong = with_shading(applied_, engine::Shading::kPhong);
    const engine::SceneParams gouraud = with_shading(applied_, engine::Shading::kGouraud);
    (void)renderer_.prepare(phong, t);
    renderer_.record(frame.cmd, frame.slot, data.scene_a.framebuffer(), frame.extent, phong, t);
    (void)renderer_.prepare(gouraud, t);
    renderer_.record(frame.cmd, frame.slot, data.scene_b.framebuffer(), frame.extent, gouraud, t);
}

engine::Result<void> Viewer::frame(double t) {
    const Clock::time_point start = Clock::now();
    const VkExtent2D extent = window_.framebuffer_extent();
    overlay_->new_frame();
    info_.extent = loop_->swapchain().extent();
    info_.present_mode = engine::to_string(loop_->swapchain().present_mode());
    info_.triangles = renderer_.triangle_count();
    info_.pipeline = engine::describe(engine::key_for(applied_));
    if (panel_.view != ViewMode::kSingle) {
        info_.pipeline = "phong | gouraud (both)";
    }
    draw_panel(panel_, stats_, info_, rects_);
    draw_view_overlay(panel_, extent);
    ImGui::Render();
    if (std::exchange(panel_.load_scene_requested, false)) {
        load_scene(panel_.scene_path.data());
    }
    if (auto applied = apply_draft(extent, t); !applied) {
        return applied;
    }
    if (std::exchange(panel_.save_scene_requested, false)) {
        save_scene(panel_.scene_path.data());  // after apply_draft: what this frame draws
    }

    auto begun = loop_->begin(extent);
    if (!begun) {
        return std::unexpected(begun.error());
    }
    if (!*begun) {
        return {};  // minimised or swapchain rebuilt: the next iteration draws
    }
    const Frame& f = **begun;
    if (auto ready = ensure_targets(loop_->data(f.slot), f.slot, f.extent); !ready) {
        return ready;
    }
    record_scene(f, t);

    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = loop_->render_pass();
    begin.framebuffer = f.framebuffer;
    begin.renderArea = {{0, 0}, f.extent};
    vkCmdBeginRenderPass(f.cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    CompositeConstants constants;
    constants.mode = static_cast<int32_t>(panel_.view);
    constants.srgb = applied_.srgb ? 1 : 0;
    constants.split_x = panel_.split * float(f.extent.width);
    constants.full_scale = panel_.diff_scale;
    composite_.record(f.cmd, f.slot, f.extent, constants);
    overlay_->record(f.cmd);
    vkCmdEndRenderPass(f.cmd);
    if (auto ended = loop_->end(f); !ended) {
        return ended;
    }
    window_.set_title(title());
    if (panel_.screenshot_requested) {
        panel_.screenshot_requested = false;
        if (auto shot = take_screenshot(f.slot); !shot) {
            panel_.message = "screenshot failed: " + shot.error().message;
            std::fprintf(stderr, "vkshade: error: %s\n", shot.error().message.c_str());
        }
    }
    report_timing(ms_since(start));
    return {};
}

engine::Result<void> Viewer::take_screenshot(uint32_t slot) {
    if (auto idle = loop_->wait_idle(); !idle) {
        return idle;
    }
    FrameData& data = loop_->data(slot);
    auto a = data.scene_a.read_back(context_);
    if (!a) {
        return std::unexpected(a.error());
    }
    std::optional<engine::ImageRgba32f> b;
    if (panel_.view != ViewMode::kSingle) {
        auto read = data.scene_b.read_back(context_);
        if (!read) {
            return std::unexpected(read.error());
        }
        b = std::move(*read);
    }
    ScreenshotInput in;
    in.a = &*a;
    in.b = b ? &*b : nullptr;
    in.view = panel_.view;
    in.split_x = panel_.split * float(a->width);
    in.diff_scale = panel_.diff_scale;
    in.params = &applied_;
    in.device = &context_.device_info();
    auto path = save_screenshot(in, options_.out_dir);
    if (!path) {
        return std::unexpected(path.error());
    }
    std::filesystem::path json = *path;
    json.replace_extension(".json");
    std::printf("vkshade: saved %s and %s\n", path->c_str(), json.c_str());
    std::fflush(stdout);
    panel_.message = "saved " + path->string();
    return {};
}

void Viewer::report_timing(double cpu_ms) {
    const double gpu_ms = loop_->last_gpu_ms().value_or(0.0);
    stats_.push(cpu_ms, gpu_ms);
    if (!options_.verbose) {
        return;
    }
    second_cpu_.push_back(cpu_ms);
    second_gpu_.push_back(gpu_ms);
    const double elapsed = ms_since(second_start_);
    if (elapsed < 1000.0) {
        return;
    }
    const VkExtent2D e = loop_->swapchain().extent();
    std::printf(
        "vkshade: viewer %ux%u %s %s: %zu frames in %.2f s (%.1f fps), median cpu %.2f ms, "
        "gpu %.2f ms\n",
        e.width, e.height, engine::to_string(applied_.shading), to_string(panel_.view),
        second_cpu_.size(), elapsed / 1000.0, double(second_cpu_.size()) * 1000.0 / elapsed,
        app::median(second_cpu_), app::median(second_gpu_));
    std::fflush(stdout);
    second_cpu_.clear();
    second_gpu_.clear();
    second_start_ = Clock::now();
}

std::string Viewer::title() const {
    switch (panel_.view) {
        case ViewMode::kSplit:
            return "vkshade - Phong | Gouraud";
        case ViewMode::kDifference:
            return "vkshade - |Phong - Gouraud|";
        case ViewMode::kSingle:
            break;
    }
    return applied_.shading == engine::Shading::kPhong ? "vkshade - Phong" : "vkshade - Gouraud";
}

}  // namespace viewer
