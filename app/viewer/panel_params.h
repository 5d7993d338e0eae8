// app/viewer/panel_params.h — the panel's scalar controls, generated from the scene parameter
// table (app/params/scene_param_table.h): each entry's slider or checkbox, its formula symbol as
// the tooltip, its layout-test name and the refusal shown under it.
#pragma once

#include <initializer_list>
#include <string_view>
#include <vector>

#include "app/viewer/panel.h"
#include "engine/core/param.h"

namespace viewer {

/// After the control of `param`: the value the viewer refused for it (the control shows its last
/// good value again), as a red frame around the control and the reason in red right under it.
void refusal_at(PanelState& s, engine::Param param, WidgetRects& rects);

/// The table's controls of one panel section (a --help group: "Material"). A section places the
/// controls it lays out itself with draw(); draw_rest() adds every other control of its group,
/// in the table's order, so a parameter declared in the table appears in its section.
class ParamControls {
  public:
    ParamControls(PanelState& s, WidgetRects& rects, std::string_view group);

    /// The control of `param` (a table entry with a panel control); whether it was edited.
    bool draw(engine::Param param);
    /// Every control of the group that draw() did not place, but those `elsewhere` (another
    /// section lays them out).
    void draw_rest(std::initializer_list<engine::Param> elsewhere = {});

  private:
    PanelState& s_;
    WidgetRects& rects_;
    std::string_view group_;
    std::vector<engine::Param> drawn_;
};

}  // namespace viewer
