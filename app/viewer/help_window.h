// app/viewer/help_window.h — the help window (F1, the panel's "?"): every key and mouse action of
// app/viewer/key_table.h, the table the input handler uses.
#pragma once

#include "app/viewer/widget_rects.h"

namespace viewer {

/// Draws the help window at the centre of the region whose centre is (`centre_x`, `centre_y`)
/// (ImGui units) while `open`; its close button sets `open` to false. Each row is noted for the
/// tests as "help_key_NAME" (keys) and "help_mouse_N" (mouse actions), the window as "help".
void draw_help(bool& open, float centre_x, float centre_y, WidgetRects& rects);

}  // namespace viewer
