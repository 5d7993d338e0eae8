// app/viewer/file_actions.cpp — scene files, dropped files and screenshots.
#include "app/viewer/file_actions.h"

#include <cstdio>

#include "app/scene_io/scene_file.h"
#include "app/viewer/screenshot.h"
#include "engine/view/render_view.h"

namespace viewer {

namespace {

void report_error(PanelState& panel, std::string& field, const std::string& message) {
    panel.message.clear();
    field = message;
    std::fprintf(stderr, "vkshade: error: %s\n", message.c_str());
}

void report_done(PanelState& panel, const std::string& message) {
    panel.scene_error.clear();
    panel.message = message;
    std::printf("vkshade: %s\n", message.c_str());
    std::fflush(stdout);
}

}  // namespace

FileActions::FileActions(const app::Options& options, const engine::Context& context,
                         engine::MeshLoader loader)
    : options_(options), context_(context), loader_(std::move(loader)) {}

std::filesystem::path FileActions::initial_scene_path() const {
    if (!options_.save_scene.empty()) {
        return options_.save_scene;
    }
    if (!options_.scene_file.empty()) {
        return options_.scene_file;
    }
    return options_.out_dir / "scene.json";
}

void FileActions::save_scene(PanelState& panel, const engine::SceneParams& drawn) const {
    const std::filesystem::path path = panel.scene_path.data();
    if (path.empty()) {
        report_error(panel, panel.scene_error, "save scene: no file named");
        return;
    }
    std::error_code ec;  // an uncreatable folder shows as write_scene_file's error
    if (path.has_parent_path()) {
        std::filesystem::create_directories(path.parent_path(), ec);
    }
    if (auto saved = app::write_scene_file(path, drawn); !saved) {
        report_error(panel, panel.scene_error, saved.error().message);
        return;
    }
    report_done(panel, "saved scene " + path.string());
}

void FileActions::load_scene(PanelState& panel, OrbitCamera& orbit,
                             const engine::SceneParams& drawn) {
    const std::filesystem::path path = panel.scene_path.data();
    if (path.empty()) {
        report_error(panel, panel.scene_error, "load scene: no file named");
        return;
    }
    // As --scene: over the defaults, so keys the file leaves out mean what they mean there.
    auto loaded = app::read_scene_file(path, engine::SceneParams{});
    if (!loaded) {
        report_error(panel, panel.scene_error, loaded.error().message);  // the scene keeps drawing
        return;
    }
    if (!before_load_) {
        before_load_ = drawn;
    }
    panel.draft = *loaded;
    orbit.restart(loaded->camera);
    set_path_field(panel.obj_path, loaded->mesh.obj_path);
    report_done(panel, "loaded scene " + path.string());
}

void FileActions::drop(const std::vector<std::string>& paths, PanelState& panel, OrbitCamera& orbit,
                       const engine::SceneParams& drawn) {
    for (const std::string& path : paths) {
        if (path.ends_with(".obj")) {
            set_path_field(panel.obj_path, path);
            panel.draft.mesh.kind = engine::MeshKind::kObj;
            panel.draft.mesh.obj_path = path;
        } else if (path.ends_with(".json")) {
            set_path_field(panel.scene_path, path);
            load_scene(panel, orbit, drawn);
        }
    }
}

bool FileActions::settle_load(PanelState& panel, OrbitCamera& orbit, const engine::Error* refusal) {
    if (!before_load_) {
        return false;
    }
    const engine::SceneParams before = *std::exchange(before_load_, std::nullopt);
    if (refusal == nullptr) {
        return false;
    }
    panel.draft = before;
    orbit.restart(before.camera);
    set_path_field(panel.obj_path, before.mesh.obj_path);
    report_error(panel, panel.scene_error, refusal->message);
    return true;
}

void FileActions::screenshot(PanelState& panel, const engine::SceneParams& drawn,
                             const engine::view::ViewSettings& view, double t) const {
    auto image = engine::view::render_view(context_, drawn, t, view, loader_);
    engine::Result<std::filesystem::path> path =
        image ? engine::Result<std::filesystem::path>{} : std::unexpected(image.error());
    if (image) {
        ScreenshotInput in;
        in.image = &*image;
        in.view = view;
        in.params = &drawn;
        in.device = &context_.device_info();
        path = save_screenshot(in, options_.out_dir);
    }
    if (!path) {
        report_error(panel, panel.message, "screenshot failed: " + path.error().message);
        return;
    }
    std::filesystem::path json = *path;
    json.replace_extension(".json");
    std::printf("vkshade: saved %s and %s\n", path->c_str(), json.c_str());
    std::fflush(stdout);
    panel.message = "saved " + path->string();
}

}  // namespace viewer
