// app/viewer/widget_rects.h — where the panel's controls are, for the tests.
//
// With VKSHADE_VIEWER_WIDGETS=FILE the viewer writes the screen rectangle of each named control
// (window pixels), the view region and a few values the panel shows as JSON whenever they change,
// so the Xvfb tests can click and drag real controls; "clipped" lists the controls whose text did
// not fit their frame or which reach past the panel's edge. Without the variable nothing is
// measured or written.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace viewer {

class WidgetRects {
  public:
    WidgetRects();
    bool enabled() const { return !path_.empty(); }
    /// Records the last ImGui item under `name`; `text`, when given, is what a frame of
    /// `frame_width` pixels (the item's whole width when < 0) must show in full.
    void note(const std::string& name, const char* text = nullptr, float frame_width = -1.0f);
    /// Records the current ImGui window under `name`.
    void note_window(const std::string& name);
    /// Records a rectangle in window pixels (the view region).
    void note_rect(const std::string& name, std::array<int, 4> rect);
    /// Records a number the panel shows or a state (the stats, whether a popup is open).
    void note_value(const std::string& name, double value);
    /// Writes the file when the layout changed since the last write.
    void flush();

  private:
    std::string path_;
    std::map<std::string, std::array<int, 4>> rects_;
    std::map<std::string, double> values_;
    std::vector<std::string> clipped_;
    std::string written_;
};

}  // namespace viewer
