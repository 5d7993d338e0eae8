// app/viewer/panel_params.cpp — the table's scalar controls (app/viewer/panel_params.h).
#include "app/viewer/panel_params.h"

#include <imgui.h>

#include <algorithm>
#include <cassert>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "app/params/scene_param_table.h"

namespace viewer {
namespace {

using Widget = app::PanelControl::Widget;

const ImVec4 kErrorColor(1.0f, 0.35f, 0.3f, 1.0f);

/// A double slider, or an int slider for an integer field.
bool slider(const app::SceneParam& entry, engine::SceneParams& draft) {
    const app::PanelControl& c = entry.panel;
    if (std::holds_alternative<app::FieldOf<int>>(entry.field)) {
        return ImGui::SliderInt(c.label, &app::field_in<int>(entry, draft), static_cast<int>(c.lo),
                                static_cast<int>(c.hi));
    }
    ImGuiSliderFlags flags = 0;
    if (c.widget == Widget::kLogSlider) {
        flags |= ImGuiSliderFlags_Logarithmic;
    }
    if (c.exact) {
        flags |= ImGuiSliderFlags_NoRoundToFormat;
    }
    return ImGui::SliderScalar(c.label, ImGuiDataType_Double, &app::field_in<double>(entry, draft),
                               &c.lo, &c.hi, c.format, flags);
}

/// A combo of a choice's names; its tooltip, where the table gives one, is the help text.
bool combo(const app::SceneParam& entry, engine::SceneParams& draft) {
    const app::ChoiceField& choice = std::get<app::ChoiceField>(entry.field);
    const char* current = choice.get(draft);
    bool edited = false;
    if (ImGui::BeginCombo(entry.panel.label, current)) {
        for (const char* name : choice.names) {
            if (ImGui::Selectable(name, std::string_view(name) == current)) {
                edited = choice.set(draft, name);
            }
        }
        ImGui::EndCombo();
    }
    return edited;
}

/// A row of toggles, one per term, the control's label in their tooltip (the row has no room for
/// it in a small window); the last one drawn cannot be turned off (a frame draws at least one
/// term). Whether one was edited.
bool toggles(const app::SceneParam& entry, engine::SceneParams& draft, WidgetRects& rects) {
    engine::Terms& terms = app::field_in<engine::Terms>(entry, draft);
    size_t drawn = 0;
    for (size_t i = 0; i < engine::kTermNames.size(); ++i) {
        drawn += engine::has_term(terms, i) ? size_t{1} : size_t{0};
    }
    bool edited = false;
    for (size_t i = 0; i < engine::kTermNames.size(); ++i) {
        bool on = engine::has_term(terms, i);
        if (i > 0) {
            ImGui::SameLine();
        }
        const bool last = on && drawn == 1;
        ImGui::BeginDisabled(last);
        // "##term": an ID of its own, apart from the strength slider of the same name.
        const std::string label = std::string(engine::kTermNames[i]) + "##term";
        if (ImGui::Checkbox(label.c_str(), &on)) {
            engine::set_term(terms, i, on);
            edited = true;
        }
        ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
            ImGui::SetTooltip(last ? "%s: the last term drawn (one is always drawn)"
                                   : "%s: draw this term (--terms)",
                              entry.panel.label);
        }
        if (*entry.panel.id != '\0') {
            rects.note(std::string(entry.panel.id) + "_" + engine::kTermNames[i]);
        }
    }
    return edited;
}

}  // namespace

void refusal_at(PanelState& s, engine::Param param, WidgetRects& rects) {
    if (s.refused.param != param || s.refused.message.empty()) {
        return;
    }
    // The item's frame, without its label (the label column is right of CalcItemWidth).
    const ImVec2 min = ImGui::GetItemRectMin();
    ImVec2 max = ImGui::GetItemRectMax();
    max.x = std::min(max.x, min.x + ImGui::CalcItemWidth());
    ImGui::GetWindowDrawList()->AddRect(min, max, ImGui::GetColorU32(kErrorColor), 0.0f, 0, 2.0f);
    rects.note("refused_field");
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("%s", s.refused.message.c_str());
    ImGui::PopStyleColor();
    rects.note("refused_message");
    s.refused_shown = true;
}

ParamControls::ParamControls(PanelState& s, WidgetRects& rects, std::string_view group)
    : s_(s), rects_(rects), group_(group) {}

bool ParamControls::draw(engine::Param param) {
    const app::SceneParam& entry = app::scene_param(param);
    const app::PanelControl& c = entry.panel;
    assert(c.widget != Widget::kNone && "ParamControls::draw: the parameter has no control");
    drawn_.push_back(param);
    if (c.widget == Widget::kToggles) {
        const bool edited = toggles(entry, s_.draft, rects_);
        refusal_at(s_, param, rects_);
        return edited;
    }
    const bool edited = c.widget == Widget::kCheckbox
                            ? ImGui::Checkbox(c.label, &app::field_in<bool>(entry, s_.draft))
                        : c.widget == Widget::kCombo ? combo(entry, s_.draft)
                                                     : slider(entry, s_.draft);
    if (*c.id != '\0') {
        rects_.note(c.id, *c.sample != '\0' ? c.sample : nullptr);
    }
    // The symbol of the lighting formula; a slider takes any value by Ctrl+click, and validation
    // refuses what the flag would refuse.
    if (*entry.symbol != '\0' && ImGui::IsItemHovered()) {
        ImGui::SetTooltip(c.exact ? "%s (Ctrl+click to type a value)" : "%s", entry.symbol);
    }
    refusal_at(s_, param, rects_);
    return edited;
}

void ParamControls::draw_rest(std::initializer_list<engine::Param> elsewhere) {
    for (const app::SceneParam& entry : app::scene_params()) {
        const bool placed = std::ranges::find(drawn_, entry.param) != drawn_.end() ||
                            std::ranges::find(elsewhere, entry.param) != elsewhere.end();
        if (entry.group == group_ && entry.panel.widget != Widget::kNone && !placed) {
            draw(entry.param);
        }
    }
}

}  // namespace viewer
