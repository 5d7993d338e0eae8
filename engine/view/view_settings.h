// engine/view/view_settings.h — which of the four views is shown, and how.
//
// The viewer's panel edits a ViewSettings; a headless caller (engine/view/render_view.h) passes the
// same value and gets the same pixels.
#pragma once

namespace engine::view {

/// single: one shading; split: Phong | Gouraud at a line; difference: |Phong − Gouraud| as a
/// heat map; pair: a whole Phong view beside a whole Gouraud view (engine/view/pair_layout.h).
enum class ViewMode { kSingle = 0, kSplit = 1, kDifference = 2, kPair = 3 };

/// "single", "split", "difference", "pair".
const char* to_string(ViewMode mode);

struct ViewSettings {
    ViewMode mode = ViewMode::kSingle;
    float split = 0.5f;       ///< split view: Phong left of this fraction of the width
    float diff_scale = 0.1f;  ///< difference view: the |Phong − Gouraud| drawn white
    /// The monitor's content scale in the viewer (1 at 96 dpi, and headless): the labels, the
    /// line and the colour scale are at least this many times 2 pixels a font pixel; they also
    /// grow with the view's height (annotation_scale in annotations.h).
    float ui_scale = 1.0f;
};

}  // namespace engine::view
