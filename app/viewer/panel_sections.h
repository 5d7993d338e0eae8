// app/viewer/panel_sections.h — the panel's sections, one function each (app/viewer/panel.cpp
// lays them out in the docked window).
#pragma once

#include "app/viewer/panel.h"

namespace viewer::sections {

void view(PanelState& s, WidgetRects& rects);
void material(PanelState& s, const PanelInfo& info, WidgetRects& rects);
void light(PanelState& s, const PanelInfo& info, WidgetRects& rects);
void camera(PanelState& s, const PanelInfo& info, WidgetRects& rects);
void mesh(PanelState& s, WidgetRects& rects);
void scene(PanelState& s, WidgetRects& rects);
void stats(const FramePlot& stats, const PanelInfo& info);
/// `error` in red, wrapped; nothing when empty.
void error_text(const std::string& error);

}  // namespace viewer::sections
