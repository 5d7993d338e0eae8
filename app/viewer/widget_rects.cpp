// app/viewer/widget_rects.cpp — the controls' rectangles as JSON, and the clipping check.
#include "app/viewer/widget_rects.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace viewer {

WidgetRects::WidgetRects() {
    if (const char* path = std::getenv("VKSHADE_VIEWER_WIDGETS"); path != nullptr) {
        path_ = path;
    }
}

void WidgetRects::note(const std::string& name, const char* text, float frame_width) {
    if (path_.empty()) {
        return;
    }
    const ImVec2 min = ImGui::GetItemRectMin();
    const ImVec2 max = ImGui::GetItemRectMax();
    rects_[name] = {int(min.x), int(min.y), int(max.x), int(max.y)};
    // Past the window's inner edge, ImGui clips the control; a text wider than the frame is cut.
    const float window_right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    bool clipped = max.x > window_right + 0.5f;
    if (text != nullptr) {
        const float padding = 2.0f * ImGui::GetStyle().FramePadding.x;
        const float frame = frame_width >= 0.0f ? frame_width : max.x - min.x;
        clipped = clipped || ImGui::CalcTextSize(text).x + padding > frame + 0.5f;
    }
    const auto at = std::find(clipped_.begin(), clipped_.end(), name);
    if (clipped && at == clipped_.end()) {
        clipped_.push_back(name);
    } else if (!clipped && at != clipped_.end()) {
        clipped_.erase(at);
    }
}

void WidgetRects::note_window(const std::string& name) {
    if (path_.empty()) {
        return;
    }
    const ImVec2 pos = ImGui::GetWindowPos();
    const ImVec2 size = ImGui::GetWindowSize();
    rects_[name] = {int(pos.x), int(pos.y), int(pos.x + size.x), int(pos.y + size.y)};
}

void WidgetRects::note_rect(const std::string& name, std::array<int, 4> rect) {
    if (!path_.empty()) {
        rects_[name] = rect;
    }
}

void WidgetRects::note_value(const std::string& name, double value) {
    if (!path_.empty()) {
        values_[name] = value;
    }
}

void WidgetRects::flush() {
    if (path_.empty()) {
        return;
    }
    std::ostringstream json;
    json << "{";
    for (const auto& [name, r] : rects_) {
        json << "\"" << name << "\": [" << r[0] << ", " << r[1] << ", " << r[2] << ", " << r[3]
             << "], ";
    }
    for (const auto& [name, value] : values_) {
        json << "\"" << name << "\": " << value << ", ";
    }
    json << "\"clipped\": [";
    const char* sep = "";
    for (const std::string& name : clipped_) {
        json << sep << "\"" << name << "\"";
        sep = ", ";
    }
    json << "]}\n";
    if (json.str() == written_) {
        return;
    }
    // Written to a temporary name and renamed, so the test never reads half a file.
    const std::string tmp = path_ + ".tmp";
    std::ofstream(tmp) << json.str();
    if (std::rename(tmp.c_str(), path_.c_str()) == 0) {
        written_ = json.str();
    }
}

}  // namespace viewer
