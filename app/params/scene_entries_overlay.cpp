// app/params/scene_entries_overlay.cpp — the scene parameter table's entries of the overlays drawn
// over the shaded object (app/params/scene_param_entries.h; docs/overlays.md).
#include <string>

#include "app/params/scene_param_entries.h"
#include "engine/scene/overlay_lines.h"

namespace app::entries {

std::vector<SceneParam> overlay_params() {
    constexpr auto o = &S::overlays;
    return {
        {.param = P::kWireframe,
         .field = field<o, &engine::Overlays::wireframe>(),
         .group = "Output",
         .flag = "--wireframe",
         .help = "draw every triangle edge over the shaded object, in cyan",
         .key = "overlays.wireframe",
         .panel = {W::kCheckbox, "wireframe", "wireframe"}},
        // The panel's normals control is a row of radio buttons (app/viewer/panel_sections.cpp).
        {.param = P::kShowNormals,
         .field = choice<o, &engine::Overlays::normals>("normals overlay"),
         .group = "Output",
         .flag = "--show-normals",
         .help = "draw normals as magenta lines " + num(engine::kNormalLineFraction) +
                 " x the object's size long: one per vertex, or one per triangle from its centroid",
         .key = "overlays.normals"},
    };
}

}  // namespace app::entries
