// engine/view/view_settings.h — which of the three views is shown, and how.
//
// The viewer's panel edits a ViewSettings; a headless caller (engine/view/render_view.h) passes the
// same value and gets the same pixels.
#pragma once

namespace engine::view {

enum class ViewMode { kSingle = 0, kSplit = 1, kDifference = 2 };

/// "single", "split", "difference".
const char* to_string(ViewMode mode);

struct ViewSettings {
    ViewMode mode = ViewMode::kSingle;
    float split = 0.5f;       ///< split view: Phong left of this fraction of the width
    float diff_scale = 0.1f;  ///< difference view: the |Phong − Gouraud| drawn white
    /// Size of the labels, the line and the colour scale: 1 at 96 dpi, the monitor's content scale
    /// in the viewer.
    float ui_scale = 1.0f;
};

}  // namespace engine::view
