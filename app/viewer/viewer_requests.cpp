// app/viewer/viewer_requests.cpp — the viewer's answers to what the panel asks beyond the scene:
// the camera's first view of a mesh and "frame the model", the loading message of a big model, and
// the OBJ loader's warnings shown in the panel.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/scene_io/obj_loader.h"
#include "app/viewer/view_framing.h"
#include "app/viewer/viewer_app.h"

namespace viewer {

namespace {

// An OBJ file this large takes long enough to load that the window says so first.
constexpr uintmax_t kLoadingMessageBytes = uintmax_t{1} << 20;

/// The size of the OBJ file at `path` when it is large enough for the loading message, else 0.
uintmax_t big_model_bytes(const std::string& path) {
    std::error_code ec;
    const uintmax_t bytes = std::filesystem::file_size(path, ec);
    return !ec && bytes >= kLoadingMessageBytes ? bytes : 0;
}

}  // namespace

engine::MeshLoader Viewer::loader_with_warnings(
    std::shared_ptr<std::vector<std::string>> warnings) {
    return [warnings](const engine::MeshParams& params) {
        app::ObjMaterialsUsed used;
        auto mesh = app::load_obj_model(params, nullptr, nullptr, &used);
        if (mesh) {
            for (const std::string& line : app::material_messages(used)) {
                std::fprintf(stderr, "%s\n", line.c_str());
                warnings->push_back(line.starts_with("vkshade: ") ? line.substr(9) : line);
            }
        }
        return mesh;
    };
}

void Viewer::show_load_warnings() {
    if (load_warnings_->empty()) {
        return;
    }
    panel_.message.clear();  // the model just loaded: what its file got wrong
    for (const std::string& line : *load_warnings_) {
        panel_.message += (panel_.message.empty() ? "" : "\n") + line;
    }
    load_warnings_->clear();
}

void Viewer::move_camera_on_request(VkExtent2D region) {
    if (auto kind = std::exchange(panel_.first_view_requested, std::nullopt)) {
        orbit_.restart(first_view(*kind, panel_.draft.camera));
    }
    if (std::exchange(panel_.frame_model_requested, false)) {
        const double aspect =
            region.height > 0 ? double(region.width) / double(region.height) : 1.0;
        const engine::Camera framed =
            frame_bounds(orbit_.apply(panel_.draft.camera), scene_.mesh_bounds(),
                         scene_.applied().transform, aspect);
        panel_.draft.camera.near_plane = framed.near_plane;
        panel_.draft.camera.far_plane = framed.far_plane;
        orbit_.move_to(framed);
    }
}

bool Viewer::announce_loading(const engine::SceneParams& candidate) {
    const bool new_model = candidate.mesh.kind == engine::MeshKind::kObj &&
                           !(candidate.mesh == scene_.applied().mesh) &&
                           engine::validate(candidate).has_value();
    if (!new_model || loading_stage_ == LoadingStage::kShown) {
        return false;
    }
    if (loading_stage_ == LoadingStage::kNone) {
        const uintmax_t bytes = big_model_bytes(candidate.mesh.obj_path);
        if (bytes == 0) {
            return false;
        }
        panel_.loading =
            "loading " + candidate.mesh.obj_path + " (" + engine::mebibytes(bytes) + ")";
        std::printf("vkshade: %s\n", panel_.loading.c_str());
        std::fflush(stdout);
        loading_stage_ = LoadingStage::kAsked;
        settle_ = kSettleFrames;  // the frames that show the message, then the one that loads
    }
    return true;  // the window shows the message before the load blocks
}

}  // namespace viewer
