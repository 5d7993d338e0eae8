// engine/view/view_settings.h — which of the four views is shown, and how.
//
// The viewer's panel edits a ViewSettings; a headless caller (engine/view/render_view.h) passes the
// same value and gets the same pixels.
#pragma once

namespace engine::view {

/// single: one shading; split: Phong | Gouraud at a line; difference: |Phong − Gouraud| as a
/// heat map; pair: a whole Phong view beside a whole Gouraud view (engine/view/pair_layout.h);
/// terms: ambient | diffuse | specular | sum in a 2×2 grid (engine/view/terms_layout.h).
/// With a mistake drawn, the mistake takes Phong's place and the correct image Gouraud's.
enum class ViewMode { kSingle = 0, kSplit = 1, kDifference = 2, kPair = 3, kTerms = 4 };

/// Each view's two names, in the order they are offered: `name` as capture.json, the messages
/// and to_string() spell it, `flag` as --view's list and the panel's combo show it (--view takes
/// either). A new view is one line here.
struct ViewModeName {
    ViewMode mode;
    const char* name;
    const char* flag;
};
inline constexpr ViewModeName kViewModeNames[] = {{ViewMode::kSingle, "single", "single"},
                                                  {ViewMode::kSplit, "split", "split"},
                                                  {ViewMode::kDifference, "difference", "diff"},
                                                  {ViewMode::kPair, "pair", "pair"},
                                                  {ViewMode::kTerms, "terms", "terms"}};
/// The table is indexed by the value (the panel's combo).
constexpr bool view_names_in_order() {
    int i = 0;
    for (const ViewModeName& v : kViewModeNames) {
        if (static_cast<int>(v.mode) != i++) {
            return false;
        }
    }
    return true;
}
static_assert(view_names_in_order());

/// The view's name ("single", "split", "difference", "pair", "terms").
const char* to_string(ViewMode mode);

/// What the two images of split, difference and pair are: Phong | Gouraud, or, when the scene
/// draws a classic mistake (--mistake), the mistake | the correct image, both in the scene's
/// shading.
enum class Contrast { kShadings = 0, kMistake = 1 };

/// kMistake when `mistake_drawn`, else kShadings: the one rule, for CompareView and the labels.
constexpr Contrast contrast_for(bool mistake_drawn) {
    return mistake_drawn ? Contrast::kMistake : Contrast::kShadings;
}

struct ViewSettings {
    ViewMode mode = ViewMode::kSingle;
    float split = 0.5f;       ///< split view: Phong left of this fraction of the width
    float diff_scale = 0.1f;  ///< difference view: the |Phong − Gouraud| drawn white
    /// The monitor's content scale in the viewer (1 at 96 dpi, and headless): the labels, the
    /// line and the colour scale are at least this many times 2 pixels a font pixel; they also
    /// grow with the view's height (annotation_scale in annotations.h).
    float ui_scale = 1.0f;
    /// Which pair the images and labels show. CompareView::record_composite sets it from the
    /// scene it drew (contrast_for), so callers leave it as it is.
    Contrast contrast = Contrast::kShadings;
};

}  // namespace engine::view
