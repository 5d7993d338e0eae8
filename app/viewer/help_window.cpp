// app/viewer/help_window.cpp — the help window's two tables, keys and mouse
// (app/viewer/help_window.h).
#include "app/viewer/help_window.h"

#include <imgui.h>

#include <string>

#include "app/viewer/key_table.h"

namespace viewer {
namespace {

/// Two columns, the input and what it does, one row per input.
template <typename Rows, typename Input, typename Note>
void input_table(const char* id, const Rows& rows, Input input, Note note) {
    if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        return;
    }
    ImGui::TableSetupColumn("input", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("action", ImGuiTableColumnFlags_WidthStretch);
    int index = 0;
    for (const auto& row : rows) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        const std::string_view name = input(row);
        ImGui::TextUnformatted(name.data(), name.data() + name.size());
        ImGui::TableSetColumnIndex(1);
        // Wrapped at the column's edge: a long line must not run out of the window.
        ImGui::TextWrapped("%.*s", static_cast<int>(row.what.size()), row.what.data());
        note(row, index++);
    }
    ImGui::EndTable();
}

}  // namespace

void draw_help(bool& open, float centre_x, float centre_y, WidgetRects& rects) {
    if (!open) {
        return;
    }
    // Sized to its text at once: an auto-fitted window is hidden in the frame it first appears.
    const float em = ImGui::GetFontSize();
    ImGui::SetNextWindowSize(ImVec2(34.0f * em, 0.0f), ImGuiCond_Always);
    ImGui::SetNextWindowPos(ImVec2(centre_x, centre_y), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(1.0f);
    if (ImGui::Begin("vkshade help (F1)", &open,
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove)) {
        ImGui::TextUnformatted("Keys (a text field being edited takes every key):");
        input_table(
            "##help_keys", key_bindings(), [](const KeyBinding& k) { return k.name; },
            [&](const KeyBinding& k, int) { rects.note("help_key_" + std::string(k.name)); });
        ImGui::Spacing();
        ImGui::TextUnformatted("Mouse and files:");
        input_table(
            "##help_mouse", mouse_bindings(), [](const MouseBinding& m) { return m.input; },
            [&](const MouseBinding&, int i) { rects.note("help_mouse_" + std::to_string(i)); });
        rects.note_window("help");
    }
    ImGui::End();
}

}  // namespace viewer
