// engine/image/heat_legend.h — a heat map's colour scale drawn into the image, so a difference
// image read on its own says what its colours mean.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/image/image.h"

namespace engine {

struct HeatLegend {
    double full_scale = 1.0;               ///< the difference drawn white (as difference_heat_map)
    std::vector<std::string> lines;        ///< text above the bar (ASCII; one line each)
    std::vector<std::string> tick_labels;  ///< under the bar at 0, 1/3, 2/3 and 3/3 of full_scale
    /// A value marked on the bar with a label (e.g. the tolerance); drawn when inside the scale.
    std::optional<std::pair<double, std::string>> marker;
};

/// `map` with a strip appended below it: the legend's lines, the colour bar (heat_color from 0 to
/// full_scale, with a blue swatch labelled "masked") and its tick labels, white on dark grey. The
/// map keeps its pixels at the same (x, y); when it is narrower than the legend needs, the image
/// is widened on the right with the strip's colour. Text is drawn with stb_easy_font, twice as
/// large from 800 pixels of width up.
ImageRgba8 with_heat_legend(const ImageRgba8& map, const HeatLegend& legend);

}  // namespace engine
