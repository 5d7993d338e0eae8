// app/viewer/probe_window.cpp — the probe window and its arrows (app/viewer/probe_window.h).
#include "app/viewer/probe_window.h"

#include <imgui.h>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdio>

#include "app/probe/probe_json.h"
#include "app/scene_io/obj_loader.h"
#include "engine/scene/mesh.h"

namespace viewer {
namespace {

using json = nlohmann::ordered_json;

glm::dvec3 vec(const json& v) {
    return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

/// A value of the probe's JSON as one short line: numbers with 4 decimals, lists in brackets.
std::string show(const json& v) {
    if (v.is_array()) {
        std::string out = "(";
        for (size_t i = 0; i < v.size(); ++i) {
            out += (i > 0 ? ", " : "") + show(v[i]);
        }
        return out + ")";
    }
    if (v.is_number_integer() || v.is_boolean() || v.is_string()) {
        return v.is_string() ? v.get<std::string>() : v.dump();
    }
    if (v.is_number()) {
        char text[32];
        std::snprintf(text, sizeof(text), "%.4f", v.get<double>());
        return text;
    }
    return v.dump();
}

/// The arrows: the GPU side's vector, its label and colour.
struct Arrow {
    const char* key;
    const char* label;
    ImU32 color;
};
constexpr std::array kArrows = {
    Arrow{"normal", "N", IM_COL32(80, 255, 80, 255)}, Arrow{"L", "L", IM_COL32(255, 230, 60, 255)},
    Arrow{"V", "V", IM_COL32(80, 200, 255, 255)}, Arrow{"R", "R", IM_COL32(255, 90, 255, 255)}};

}  // namespace

void ProbeTool::toggle() {
    active_ = !active_;
    if (!active_) {
        shown_.reset();
        error_.clear();
    }
}

void ProbeTool::probe(const engine::Context& context, const engine::SceneParams& params, double t,
                      uint32_t x, uint32_t y) {
    shown_.reset();
    error_.clear();
    probed_ = params;
    auto mesh = params.mesh.kind == engine::MeshKind::kObj ? app::load_obj_mesh(params.mesh)
                                                           : engine::make_mesh(params.mesh);
    if (!mesh) {
        error_ = mesh.error().message;
        return;
    }
    auto out = app::probe_pixel(context, params, *mesh, app::ProbeWhere{x, y, 0, t});
    if (!out) {
        error_ = out.error().message;
        return;
    }
    frame_ = engine::describe_frame(params, *mesh, t);
    shown_ = std::move(*out);
}

void ProbeTool::follow(const engine::SceneParams& drawn) {
    if (shown() && !(drawn == probed_)) {
        shown_.reset();
        error_.clear();
    }
}

void ProbeTool::draw(VkRect2D region, float ui_to_pixels, WidgetRects& rects) {
    arrows_drawn_ = 0;
    if (!shown()) {
        return;
    }
    draw_arrows(region, ui_to_pixels, rects);
    draw_window(region, ui_to_pixels, rects);
}

void ProbeTool::draw_arrows(VkRect2D region, float ui_to_pixels, WidgetRects& rects) {
    if (!shown_ || !(*shown_)["gpu"].value("on_object", false)) {
        return;
    }
    const json& gpu = (*shown_)["gpu"];
    const glm::dmat4 view_proj = frame_.view_proj();
    // Window coordinates (ImGui units) of a camera-relative point.
    const auto screen = [&](const glm::dvec3& p) {
        const glm::dvec4 clip = view_proj * glm::dvec4(p, 1.0);
        const double px = region.offset.x + (clip.x / clip.w * 0.5 + 0.5) * region.extent.width;
        const double py = region.offset.y + (clip.y / clip.w * 0.5 + 0.5) * region.extent.height;
        return ImVec2(float(px) / ui_to_pixels, float(py) / ui_to_pixels);
    };
    const glm::dvec3 p = vec(gpu["position"]);
    // A fifth of the distance from the eye: the same size on screen however far the point is.
    const double length = 0.2 * glm::length(p);
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const float thickness = 2.0f * ImGui::GetIO().FontGlobalScale;
    for (const Arrow& a : kArrows) {
        const ImVec2 from = screen(p);
        const ImVec2 to = screen(p + length * vec(gpu[a.key]));
        list->AddLine(from, to, a.color, thickness);
        list->AddCircleFilled(to, 2.5f * thickness, a.color);
        list->AddText(ImVec2(to.x + 4.0f, to.y - 8.0f), a.color, a.label);
        // The tip, in window pixels: where a test finds the arrow's colour.
        const int tx = int(to.x * ui_to_pixels), ty = int(to.y * ui_to_pixels);
        rects.note_rect(std::string("probe_arrow_") + a.label, {tx - 1, ty - 1, tx + 2, ty + 2});
        ++arrows_drawn_;
    }
}

void ProbeTool::draw_window(VkRect2D region, float ui_to_pixels, WidgetRects& rects) {
    const float em = ImGui::GetFontSize();
    // At the view's top-right corner, clear of its centre where the object usually is.
    const float right = float(region.offset.x + int32_t(region.extent.width)) / ui_to_pixels;
    ImGui::SetNextWindowPos(ImVec2(right - em, em), ImGuiCond_Appearing, ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(27.0f * em, 0.0f), ImGuiCond_Appearing);
    ImGui::SetNextWindowBgAlpha(0.92f);
    bool open = true;
    if (ImGui::Begin("Probe (I: probe mode, click a pixel)", &open,
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
        if (!error_.empty()) {
            ImGui::TextWrapped("%s", error_.c_str());
        } else {
            const json& j = *shown_;
            ImGui::Text("pixel %s, %s shading, %s model", show(j["pixel"]).c_str(),
                        j["shading"].get<std::string>().c_str(),
                        j["lighting"].get<std::string>().c_str());
            ImGui::TextWrapped("terms from %s", j["terms_from"].get<std::string>().c_str());
            const json& gpu = j["gpu"];
            const json& ref = j["reference"];
            if (ImGui::BeginTable("##probe", 3,
                                  ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
                ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthFixed);
                ImGui::TableSetupColumn("GPU");
                ImGui::TableSetupColumn("reference");
                ImGui::TableHeadersRow();
                for (const auto& [key, value] : gpu.items()) {
                    ImGui::TableNextRow();
                    ImGui::TableSetColumnIndex(0);
                    ImGui::TextUnformatted(key.c_str());
                    ImGui::TableSetColumnIndex(1);
                    ImGui::TextUnformatted(show(value).c_str());
                    ImGui::TableSetColumnIndex(2);
                    ImGui::TextUnformatted(ref.contains(key) ? show(ref[key]).c_str() : "");
                }
                ImGui::EndTable();
            }
        }
        rects.note_window("probe");
    }
    ImGui::End();
    if (!open) {
        shown_.reset();
        error_.clear();
    }
}

}  // namespace viewer
