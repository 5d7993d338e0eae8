// app/viewer/panel.cpp — the panel's sections, the frame-time plot and the view overlays.
#include "app/viewer/panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace viewer {

void FrameStats::push(double cpu_ms, double gpu_ms) {
    cpu_[size_t(head_)] = float(cpu_ms);
    gpu_[size_t(head_)] = float(gpu_ms);
    head_ = (head_ + 1) % kSamples;
    count_ = std::min(count_ + 1, kSamples);
    latest_cpu_ = cpu_ms;
    latest_gpu_ = gpu_ms;
}

WidgetRects::WidgetRects() {
    if (const char* path = std::getenv("VKSHADE_VIEWER_WIDGETS"); path != nullptr) {
        path_ = path;
    }
}

void WidgetRects::note(const std::string& name) {
    if (path_.empty()) {
        return;
    }
    const ImVec2 min = ImGui::GetItemRectMin();
    const ImVec2 max = ImGui::GetItemRectMax();
    rects_[name] = {int(min.x), int(min.y), int(max.x), int(max.y)};
}

void WidgetRects::note_window(const std::string& name) {
    if (path_.empty()) {
        return;
    }
    const ImVec2 pos = ImGui::GetWindowPos();
    const ImVec2 size = ImGui::GetWindowSize();
    rects_[name] = {int(pos.x), int(pos.y), int(pos.x + size.x), int(pos.y + size.y)};
}

void WidgetRects::flush() {
    if (path_.empty()) {
        return;
    }
    std::ostringstream json;
    json << "{";
    const char* sep = "";
    for (const auto& [name, r] : rects_) {
        json << sep << "\"" << name << "\": [" << r[0] << ", " << r[1] << ", " << r[2] << ", "
             << r[3] << "]";
        sep = ", ";
    }
    json << "}\n";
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

namespace {

constexpr float kPanelWidth = 246.0f;

bool slider(const char* label, double& value, double lo, double hi, const char* format,
            ImGuiSliderFlags flags = 0) {
    return ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &lo, &hi, format, flags);
}

bool color_edit(const char* label, glm::dvec3& color) {
    float c[3] = {float(color.r), float(color.g), float(color.b)};
    if (!ImGui::ColorEdit3(label, c, ImGuiColorEditFlags_Float)) {
        return false;
    }
    color = glm::dvec3(double(c[0]), double(c[1]), double(c[2]));
    return true;
}

void shading_section(PanelState& s, WidgetRects& rects) {
    bool gouraud = s.draft.shading == engine::Shading::kGouraud;
    if (ImGui::Checkbox("Gouraud (per vertex)", &gouraud)) {
        s.draft.shading = gouraud ? engine::Shading::kGouraud : engine::Shading::kPhong;
    }
    rects.note("gouraud");
    int view = static_cast<int>(s.view);
    ImGui::RadioButton("single", &view, 0);
    rects.note("view_single");
    ImGui::SameLine();
    ImGui::RadioButton("split", &view, 1);
    rects.note("view_split");
    ImGui::SameLine();
    ImGui::RadioButton("diff", &view, 2);
    rects.note("view_difference");
    s.view = static_cast<ViewMode>(view);
    if (s.view == ViewMode::kSplit) {
        ImGui::SliderFloat("split at", &s.split, 0.0f, 1.0f, "%.2f");
        rects.note("split");
    } else if (s.view == ViewMode::kDifference) {
        ImGui::SliderFloat("full scale", &s.diff_scale, 0.001f, 1.0f, "%.3f",
                           ImGuiSliderFlags_Logarithmic);
        rects.note("diff_scale");
    }
}

void material_section(PanelState& s, WidgetRects& rects) {
    engine::Material& m = s.draft.material;
    slider("ambient", m.ambient, 0.0, 1.0, "%.3f");
    rects.note("ambient");
    slider("diffuse", m.diffuse, 0.0, 1.0, "%.3f");
    rects.note("diffuse");
    slider("specular", m.specular, 0.0, 1.0, "%.3f");
    rects.note("specular");
    // Logarithmic: 1..1024 spans three decades evenly. Ctrl+click types any value; validation
    // refuses what the flag would refuse.
    slider("shininess", m.shininess, 1.0, 1024.0, "%.1f",
           ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_NoRoundToFormat);
    rects.note("shininess");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Ctrl+click to type a value");
    }
    color_edit("object", s.draft.object_color);
    rects.note("object_color");
}

void light_section(PanelState& s, WidgetRects& rects) {
    engine::Light& l = s.draft.light;
    color_edit("light", l.color);
    rects.note("light_color");
    ImGui::DragScalarN("position", ImGuiDataType_Double, &l.position.x, 3, 0.01f, nullptr, nullptr,
                       "%.2f");
    rects.note("light_pos");
    ImGui::Checkbox("moving light (Space)", &l.moving);
    rects.note("moving");
    slider("speed", l.speed, 0.0, 5.0, "%.2f");
    rects.note("speed");
}

void mesh_section(PanelState& s, WidgetRects& rects) {
    engine::MeshParams& m = s.draft.mesh;
    static constexpr engine::MeshKind kKinds[] = {
        engine::MeshKind::kCube, engine::MeshKind::kSphere, engine::MeshKind::kTorus,
        engine::MeshKind::kPlane};
    if (ImGui::BeginCombo("mesh", engine::to_string(m.kind))) {
        for (engine::MeshKind kind : kKinds) {
            if (ImGui::Selectable(engine::to_string(kind), kind == m.kind)) {
                m.kind = kind;
            }
        }
        ImGui::EndCombo();
    }
    rects.note("mesh");
    if (m.kind == engine::MeshKind::kSphere) {
        ImGui::SliderInt("rings", &m.sphere_rings, 2, 128);
        ImGui::SliderInt("segments", &m.sphere_segments, 3, 256);
    } else if (m.kind == engine::MeshKind::kTorus) {
        ImGui::SliderInt("rings", &m.torus_rings, 3, 256);
        ImGui::SliderInt("segments", &m.torus_segments, 3, 128);
    }
    ImGui::InputTextWithHint("##obj", "OBJ file (or drop one)", s.obj_path.data(),
                             s.obj_path.size());
    rects.note("obj_path");
    ImGui::SameLine();
    if (ImGui::Button("load OBJ")) {
        m.kind = engine::MeshKind::kObj;
        m.obj_path = s.obj_path.data();
    }
    rects.note("obj_load");
}

void error_text(const std::string& error) {
    if (error.empty()) {
        return;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
    ImGui::TextWrapped("%s", error.c_str());
    ImGui::PopStyleColor();
}

void scene_section(PanelState& s, WidgetRects& rects) {
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::InputTextWithHint("##scene", "scene file (or drop a .json)", s.scene_path.data(),
                             s.scene_path.size());
    rects.note("scene_path");
    if (ImGui::Button("save scene")) {
        s.save_scene_requested = true;
    }
    rects.note("scene_save");
    ImGui::SameLine();
    if (ImGui::Button("load scene")) {
        s.load_scene_requested = true;
    }
    rects.note("scene_load");
    error_text(s.scene_error);
}

void stats_section(const FrameStats& stats, const PanelInfo& info) {
    ImGui::Text("CPU %.2f ms   GPU %.2f ms", stats.latest_cpu(), stats.latest_gpu());
    ImGui::PlotLines("cpu ms", stats.cpu(), stats.count(), stats.offset(), nullptr, 0.0f, FLT_MAX,
                     ImVec2(0, 32));
    ImGui::PlotLines("gpu ms", stats.gpu(), stats.count(), stats.offset(), nullptr, 0.0f, FLT_MAX,
                     ImVec2(0, 32));
    ImGui::TextWrapped("%s", info.device.c_str());
    ImGui::TextWrapped("driver %s", info.driver.c_str());
    ImGui::Text("%ux%u, %s, %zu triangles", info.extent.width, info.extent.height,
                info.present_mode, info.triangles);
    ImGui::TextWrapped("drawing %s", info.pipeline.c_str());
}

}  // namespace

void draw_panel(PanelState& s, const FrameStats& stats, const PanelInfo& info, WidgetRects& rects) {
    // A fixed column at the left, as tall as the window (it scrolls): at the default 800x600 the
    // cube starts right of it, so the panel never hides the object.
    ImGui::SetNextWindowPos(ImVec2(6, 6), ImGuiCond_Always);
    ImGui::SetNextWindowSize(
        ImVec2(kPanelWidth, std::max(float(info.extent.height) - 12.0f, 100.0f)), ImGuiCond_Always);
    ImGui::Begin("vkshade", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
    ImGui::PushItemWidth(128);
    shading_section(s, rects);
    if (ImGui::CollapsingHeader("material", ImGuiTreeNodeFlags_DefaultOpen)) {
        material_section(s, rects);
    }
    if (ImGui::CollapsingHeader("light", ImGuiTreeNodeFlags_DefaultOpen)) {
        light_section(s, rects);
    }
    if (ImGui::CollapsingHeader("mesh", ImGuiTreeNodeFlags_DefaultOpen)) {
        mesh_section(s, rects);
    }
    ImGui::Checkbox("sRGB output", &s.draft.srgb);
    rects.note("srgb");
    ImGui::Checkbox("two-sided lighting", &s.draft.two_sided);
    rects.note("two_sided");
    if (ImGui::Button("reset to defaults")) {
        s.reset_requested = true;
    }
    rects.note("reset");
    if (ImGui::Button("save PNG + JSON (F12)")) {
        s.screenshot_requested = true;
    }
    scene_section(s, rects);
    error_text(s.error);
    if (!s.message.empty()) {
        ImGui::TextWrapped("%s", s.message.c_str());
    }
    if (ImGui::CollapsingHeader("stats", ImGuiTreeNodeFlags_DefaultOpen)) {
        stats_section(stats, info);
    }
    ImGui::PopItemWidth();
    rects.note_window("panel");
    ImGui::End();
    rects.flush();
}

void draw_view_overlay(const PanelState& s, VkExtent2D extent) {
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const float w = float(extent.width);
    const float h = float(extent.height);
    if (s.view == ViewMode::kSplit) {
        const float x = s.split * w;
        draw->AddLine(ImVec2(x, 0), ImVec2(x, h), IM_COL32(255, 255, 255, 200), 2.0f);
        draw->AddText(ImVec2(x - 52, h - 24), IM_COL32(255, 255, 255, 255), "Phong");
        draw->AddText(ImVec2(x + 8, h - 24), IM_COL32(255, 255, 255, 255), "Gouraud");
        return;
    }
    if (s.view != ViewMode::kDifference) {
        return;
    }
    // The heat map's scale: three equal thirds, black → red → yellow → white (composite.frag).
    const float x0 = w - 236, x1 = w - 16, y0 = h - 44, y1 = h - 28;
    const float third = (x1 - x0) / 3.0f;
    const ImU32 stops[4] = {IM_COL32(0, 0, 0, 255), IM_COL32(255, 0, 0, 255),
                            IM_COL32(255, 255, 0, 255), IM_COL32(255, 255, 255, 255)};
    draw->AddRectFilled(ImVec2(x0 - 8, y0 - 22), ImVec2(x1 + 8, y1 + 18),
                        IM_COL32(20, 20, 20, 220));
    for (int i = 0; i < 3; ++i) {
        const float a = x0 + third * float(i);
        draw->AddRectFilledMultiColor(ImVec2(a, y0), ImVec2(a + third, y1), stops[i], stops[i + 1],
                                      stops[i + 1], stops[i]);
    }
    char label[64];
    std::snprintf(label, sizeof(label), "|Phong - Gouraud|, white = %.3f", double(s.diff_scale));
    draw->AddText(ImVec2(x0, y0 - 18), IM_COL32(255, 255, 255, 255), label);
    for (int i = 0; i <= 3; ++i) {
        std::snprintf(label, sizeof(label), "%.3g", double(s.diff_scale) * i / 3.0);
        draw->AddText(ImVec2(x0 + third * float(i) - 8, y1 + 2), IM_COL32(255, 255, 255, 255),
                      label);
    }
}

}  // namespace viewer
