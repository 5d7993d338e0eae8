// app/viewer/file_actions.h — what the viewer reads and writes at the user's request: scene files
// (save, load, a dropped .json), a dropped OBJ file, and F12's screenshot.
//
// Loading a scene means what `--scene` means: keys the file leaves out take their defaults, not
// what is on screen; the window keeps its size. A loaded scene that cannot be drawn (its OBJ file
// is missing) is undone: the scene from before the load comes back, with the reason in the panel.
// Errors go to the panel and to stderr, never end the viewer.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "app/viewer/orbit_camera.h"
#include "app/viewer/panel.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/rendering/renderer.h"
#include "engine/scene/scene_params.h"
#include "engine/view/view_settings.h"

namespace viewer {

class FileActions {
  public:
    FileActions(const app::Options& options, const engine::Context& context,
                engine::MeshLoader loader);

    /// The scene path the panel starts with: the file the command line named, else
    /// <--out>/scene.json.
    std::filesystem::path initial_scene_path() const;

    /// Writes the drawn parameters to the panel's scene path.
    void save_scene(PanelState& panel, const engine::SceneParams& drawn) const;
    /// Reads the panel's scene path into the draft; `drawn` comes back if it cannot be drawn.
    void load_scene(PanelState& panel, OrbitCamera& orbit, const engine::SceneParams& drawn);
    /// OBJ files become the mesh, .json files are loaded as scenes.
    void drop(const std::vector<std::string>& paths, PanelState& panel, OrbitCamera& orbit,
              const engine::SceneParams& drawn);

    /// After the viewer tried the draft: a load in progress is done (drawn) or undone (`refusal`
    /// holds why). Returns whether the draft was restored.
    bool settle_load(PanelState& panel, OrbitCamera& orbit, const engine::Error* refusal);

    /// Renders `drawn` as `view` shows it (headless, engine::view::render_view) and writes the PNG
    /// and JSON into --out.
    void screenshot(PanelState& panel, const engine::SceneParams& drawn,
                    const engine::view::ViewSettings& view, double t) const;

  private:
    const app::Options& options_;
    const engine::Context& context_;
    engine::MeshLoader loader_;
    // The scene before a load, until the loaded one has been drawn (or this restored).
    std::optional<engine::SceneParams> before_load_;
};

}  // namespace viewer
