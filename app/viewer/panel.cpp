// app/viewer/panel.cpp — the docked panel window: its column, resizing, collapsing, sections.
#include "app/viewer/panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "app/viewer/panel_sections.h"

namespace viewer {

namespace {

// In font heights (ImGui::GetFontSize), so the panel follows the UI scale.
constexpr float kDefaultWidth = 23.0f;
constexpr float kMinWidth = 17.0f;
constexpr float kLabelColumn = 7.0f;  // right of each control, for its label
constexpr float kFontPixels = 13.0f;  // ImGui's built-in font at UI scale 1 (overlay.cpp)

void begin_column(const char* id, float width, float min_width, float max_width, float height,
                  ImGuiWindowFlags extra) {
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(width, height), ImGuiCond_Always);
    ImGui::SetNextWindowSizeConstraints(ImVec2(min_width, height), ImVec2(max_width, height));
    // Square, and without a background of its own: it is a column of the window, which the frame
    // clears to kPanelBackground (a clear costs lavapipe far less than a blended quad).
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);  // would reach into the view
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.0f, 0.0f, 0.0f, 0.0f));
    ImGui::Begin(id, nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus | extra);
}

void end_column() {
    ImGui::End();
    ImGui::PopStyleColor();
    ImGui::PopStyleVar(2);
}

float draw_collapsed(PanelState& s, float height, WidgetRects& rects) {
    const float width = ImGui::GetFrameHeight() + 2.0f * ImGui::GetStyle().WindowPadding.x;
    begin_column("##panel_strip", width, width, width, height,
                 ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoScrollbar);
    if (ImGui::Button(">>")) {
        s.collapsed = false;
    }
    rects.note("panel_expand");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("show the panel (Tab)");
    }
    rects.note_window("panel");
    end_column();
    return width;
}

void draw_sections(PanelState& s, const FramePlot& stats, const PanelInfo& info,
                   WidgetRects& rects) {
    s.refused_shown = false;
    sections::view(s, rects);
    if (ImGui::CollapsingHeader("material", ImGuiTreeNodeFlags_DefaultOpen)) {
        sections::material(s, info, rects);
    }
    if (ImGui::CollapsingHeader("light", ImGuiTreeNodeFlags_DefaultOpen)) {
        sections::light(s, info, rects);
    }
    const bool camera_open = ImGui::CollapsingHeader("camera");
    if (rects.enabled()) {  // a header spans the window's padding by design: no clipping check
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        rects.note_rect("section_camera", {int(min.x), int(min.y), int(max.x), int(max.y)});
    }
    if (camera_open) {
        sections::camera(s, info, rects);
    }
    if (ImGui::CollapsingHeader("mesh", ImGuiTreeNodeFlags_DefaultOpen)) {
        sections::mesh(s, rects);
    }
    if (ImGui::CollapsingHeader("scene", ImGuiTreeNodeFlags_DefaultOpen)) {
        sections::scene(s, rects);
    }
    if (!s.refused_shown) {  // a value no control shows (a camera refused as a whole)
        sections::error_text(s.refused.message);
    }
    sections::error_text(s.error);
    if (!s.message.empty()) {
        ImGui::TextWrapped("%s", s.message.c_str());
        rects.note("panel_message");
    }
    if (ImGui::CollapsingHeader("stats", ImGuiTreeNodeFlags_DefaultOpen)) {
        sections::stats(stats, info);
    }
}

}  // namespace

int default_panel_width(float ui_scale) {
    // Whole pixels, as ImGui sizes its windows.
    return int(std::floor(kDefaultWidth * kFontPixels * ui_scale));
}

void set_path_field(std::array<char, 1024>& field, const std::string& path) {
    field.fill('\0');
    std::strncpy(field.data(), path.c_str(), field.size() - 1);
}

void draw_loading(const std::string& text, float centre_x, float centre_y, WidgetRects& rects) {
    // Sized here, not auto-fitted: ImGui hides an auto-fitted window in the first frame it
    // appears, and the next frame waits for the load.
    const ImVec2 padding = ImGui::GetStyle().WindowPadding;
    const ImVec2 text_size = ImGui::CalcTextSize(text.c_str());
    ImGui::SetNextWindowSize(ImVec2(text_size.x + 2.0f * padding.x, text_size.y + 2.0f * padding.y),
                             ImGuiCond_Always);
    ImGui::SetNextWindowPos(ImVec2(centre_x, centre_y), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(1.0f);
    ImGui::Begin("##loading", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                     ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::TextUnformatted(text.c_str());
    rects.note("loading");
    ImGui::End();
}

float draw_panel(PanelState& s, const FramePlot& stats, const PanelInfo& info, WidgetRects& rects) {
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float em = ImGui::GetFontSize();
    float width = 0.0f;
    if (s.collapsed) {
        width = draw_collapsed(s, display.y, rects);
    } else {
        if (s.width <= 0.0f) {
            s.width = std::floor(kDefaultWidth * em);
        }
        // The view keeps at least 40% of the window; the panel its smallest readable width.
        const float min_width = std::min(kMinWidth * em, display.x);
        const float max_width = std::max(min_width, 0.6f * display.x);
        const float shown = std::clamp(s.width, min_width, max_width);
        begin_column("##panel", shown, min_width, max_width, display.y, 0);
        // s.width is the width asked for (the default or a drag of the right edge), not the one
        // a small window allowed: when the window grows again, the panel grows back to it.
        if (std::abs(ImGui::GetWindowWidth() - shown) > 0.5f) {
            s.width = ImGui::GetWindowWidth();
        }
        if (ImGui::Button("<<")) {
            s.collapsed = true;
        }
        rects.note("panel_collapse");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("hide the panel (Tab)");
        }
        ImGui::SameLine();
        ImGui::TextUnformatted("vkshade");
        ImGui::SameLine();
        if (ImGui::Button("?")) {
            s.help_open = !s.help_open;
        }
        rects.note("help_button");
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("every key and mouse action (F1)");
        }
        ImGui::PushItemWidth(-kLabelColumn * em);
        draw_sections(s, stats, info, rects);
        ImGui::PopItemWidth();
        rects.note_window("panel");
        width = ImGui::GetWindowWidth();
        end_column();
    }
    return width;
}

}  // namespace viewer
