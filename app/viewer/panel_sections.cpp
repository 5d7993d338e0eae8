// app/viewer/panel_sections.cpp — the controls of each panel section: the layout, with the scalar
// controls drawn from the scene parameter table (app/viewer/panel_params.h).
#include "app/viewer/panel_sections.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cstdio>
#include <string>

#include "app/viewer/panel_params.h"
#include "app/viewer/term_formulas.h"
#include "engine/scene/enum_names.h"

namespace viewer::sections {

namespace {

/// A colour with three value fields and a picker; `rects` checks that "1.000" fits each field.
/// Returns whether it was edited.
bool color_edit(const char* label, const char* name, glm::dvec3& color, WidgetRects& rects) {
    float c[3] = {float(color.r), float(color.g), float(color.b)};
    const float width = ImGui::CalcItemWidth();
    const bool edited = ImGui::ColorEdit3(label, c, ImGuiColorEditFlags_Float);
    if (edited) {
        color = glm::dvec3(double(c[0]), double(c[1]), double(c[2]));
    }
    // ColorEdit3's own split of its width: the swatch, then three fields.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float square = ImGui::GetFrameHeight();
    const float fields = width - square - style.ItemInnerSpacing.x;
    rects.note(name, "1.000", (fields - 2.0f * style.ItemInnerSpacing.x) / 3.0f);
    if (rects.enabled()) {  // the swatch that opens the picker: right of the fields
        const ImVec2 min = ImGui::GetItemRectMin();
        const int right = int(min.x + width);
        rects.note_rect(std::string(name) + "_swatch",
                        {right - int(square), int(min.y), right, int(min.y + square)});
    }
    return edited;
}

/// An OBJ model's materials, read-only: a swatch, the name and the triangles of each; and the
/// checkbox of --materials (on: the file's; turning it on gives the file's values back to what
/// the panel's colour, specular and shininess had taken over).
void mesh_materials(PanelState& s, const std::vector<engine::MeshPart>& parts, WidgetRects& rects) {
    engine::MtlUse& mtl = s.draft.mtl;
    bool file = mtl.mode == engine::MaterialsMode::kFile;
    if (ImGui::Checkbox("OBJ materials (Kd, Ks, Ns)", &file)) {
        mtl = {};
        mtl.mode = file ? engine::MaterialsMode::kFile : engine::MaterialsMode::kNone;
    }
    rects.note("materials");
    ImGui::BeginDisabled(!file);
    for (const engine::MeshPart& part : parts) {
        const glm::dvec3 c =
            part.has_material && part.material.color ? *part.material.color : s.draft.object_color;
        ImGui::ColorButton(part.material.name.c_str(),
                           ImVec4(float(c.r), float(c.g), float(c.b), 1.0f),
                           ImGuiColorEditFlags_NoTooltip);
        ImGui::SameLine();
        ImGui::Text("%s (%u triangles)",
                    part.has_material ? part.material.name.c_str() : "(no material)",
                    part.triangle_count);
    }
    ImGui::EndDisabled();
}

bool drag3(const char* label, glm::dvec3& v, float speed) {
    return ImGui::DragScalarN(label, ImGuiDataType_Double, &v.x, 3, speed, nullptr, nullptr,
                              "%.2f");
}

/// A combo of `count` choices named by `names`, noted for the tests as `id` and `id`_0, _1, ...;
/// returns whether `value` changed.
template <typename Enum>
bool enum_combo(const char* label, const char* id, Enum& value, const Enum* choices,
                const char* const* names, int count, WidgetRects& rects) {
    int at = 0;
    for (int i = 0; i < count; ++i) {
        at = choices[i] == value ? i : at;
    }
    bool changed = false;
    if (ImGui::BeginCombo(label, names[at])) {
        for (int i = 0; i < count; ++i) {
            if (ImGui::Selectable(names[i], i == at)) {
                changed = choices[i] != value;
                value = choices[i];
            }
            if (rects.enabled()) {
                rects.note(std::string(id) + "_" + std::to_string(i));
            }
        }
        ImGui::EndCombo();
    }
    rects.note(id);
    return changed;
}

/// An OBJ model's own settings (the flags --up, --normals, --crease-angle).
void obj_settings(engine::MeshParams& m, ParamControls& controls, WidgetRects& rects) {
    static constexpr engine::UpAxis kUps[] = {engine::UpAxis::kY, engine::UpAxis::kZ};
    static constexpr const char* kUpNames[] = {"+Y (as drawn)", "+Z (turned to +Y)"};
    enum_combo("up axis", "obj_up", m.up, kUps, kUpNames, 2, rects);
    static constexpr engine::NormalsMode kModes[] = {
        engine::NormalsMode::kFile, engine::NormalsMode::kSmooth, engine::NormalsMode::kFlat};
    static constexpr const char* kModeNames[] = {"file (else smooth)", "smooth", "flat"};
    enum_combo("normals", "obj_normals", m.normals, kModes, kModeNames, 3, rects);
    ImGui::BeginDisabled(m.normals == engine::NormalsMode::kFlat);
    controls.draw(engine::Param::kCreaseAngle);
    ImGui::EndDisabled();
}

/// The overlays (docs/overlays.md), on one row of the camera section: the wireframe's checkbox and
/// a combo for
/// --show-normals, noted for the tests as normals and normals_0 (none), _1 (vertex), _2 (face).
void overlays(PanelState& s, ParamControls& controls, WidgetRects& rects) {
    controls.draw(engine::Param::kWireframe);
    ImGui::SameLine();
    static constexpr engine::NormalsOverlay kModes[] = {engine::NormalsOverlay::kNone,
                                                        engine::NormalsOverlay::kVertex,
                                                        engine::NormalsOverlay::kFace};
    static constexpr const char* kNames[] = {"none", "vertex", "face"};
    ImGui::SetNextItemWidth(ImGui::CalcTextSize("vertex").x + ImGui::GetFrameHeight() * 1.5f);
    enum_combo("normals", "normals", s.draft.overlays.normals, kModes, kNames, 3, rects);
}

/// The terms' row: the arrow of a node that starts closed, then the term toggles on the same
/// row, so the terms add one row to the panel (the panel's other sections stay in view in an
/// 800x600 window). Opened, the node shows each term's formula with its current values
/// (app/viewer/term_formulas.h), a term left out greyed, wrapped to the panel's width.
void terms_row(PanelState& s, ParamControls& controls, WidgetRects& rects) {
    const bool open = ImGui::TreeNode("##formulas");
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("the formulas of the terms, with their values");
    }
    rects.note("formulas");
    ImGui::SameLine();
    controls.draw(engine::Param::kTerms);
    if (!open) {
        return;
    }
    const std::array<TermFormula, 4> lines = viewer::term_formulas(s.draft);
    for (size_t i = 0; i < lines.size(); ++i) {
        ImGui::BeginDisabled(!lines[i].drawn);
        ImGui::TextWrapped("%s", lines[i].text.c_str());
        ImGui::EndDisabled();
        if (i < engine::kTermNames.size()) {
            rects.note(std::string("formula_") + engine::kTermNames[i]);
        }
    }
    ImGui::TreePop();
}

}  // namespace

void error_text(const std::string& error) {
    if (error.empty()) {
        return;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.35f, 0.3f, 1.0f));
    ImGui::TextWrapped("%s", error.c_str());
    ImGui::PopStyleColor();
}

void view(PanelState& s, WidgetRects& rects) {
    int mode = static_cast<int>(s.view.mode);
    // The five views in a combo (five radio buttons do not fit an 800x600 window's panel); each
    // item is noted as view_item_NAME, the combo as view_mode, for the tests.
    // Named as --view names them; each item's id is the view's name (engine/view/view_settings.h).
    const auto& views = engine::view::kViewModeNames;
    // The view and the mistake share a row, so the panel keeps its height.
    const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2.0f;
    ImGui::SetNextItemWidth(std::max(
        1.0f, half - ImGui::CalcTextSize("view").x - ImGui::GetStyle().ItemInnerSpacing.x));
    if (ImGui::BeginCombo("view", views[static_cast<size_t>(mode)].flag)) {
        for (const engine::view::ViewModeName& v : views) {
            if (ImGui::Selectable(v.flag, mode == static_cast<int>(v.mode))) {
                mode = static_cast<int>(v.mode);
            }
            rects.note(std::string("view_item_") + v.name);
        }
        ImGui::EndCombo();
    }
    rects.note("view_mode");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(std::max(1.0f, ImGui::GetContentRegionAvail().x -
                                               ImGui::CalcTextSize("mistake").x -
                                               ImGui::GetStyle().ItemInnerSpacing.x));
    // A classic student mistake drawn on purpose (--mistake); its tooltip says what it does.
    // HeightLarge: all nine names in view, none behind a scroll bar.
    if (ImGui::BeginCombo("mistake", engine::to_string(s.draft.mistake),
                          ImGuiComboFlags_HeightLarge)) {
        for (const auto& [mistake, name] : engine::enum_names<engine::Mistake>()) {
            if (ImGui::Selectable(name, mistake == s.draft.mistake)) {
                s.draft.mistake = mistake;
            }
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("%s", engine::describe(mistake));
            }
            if (rects.enabled()) {
                rects.note(std::string("mistake_item_") + name);
            }
        }
        ImGui::EndCombo();
    }
    rects.note("mistake");
    s.view.mode = static_cast<ViewMode>(mode);
    // Split, difference and pair show both modes: the choice of one means nothing there, unless
    // a mistake is drawn (then they show it against the correct image in the chosen mode). The
    // terms view shows each term in the mode chosen.
    const bool compare = s.view.mode != ViewMode::kSingle && s.view.mode != ViewMode::kTerms &&
                         s.draft.mistake == engine::Mistake::kNone;
    ParamControls controls(s, rects, "Output");
    // The two axes (DESIGN.md) and the highlight's colour on one row, as the Gouraud checkbox was
    // before them, so the panel keeps its height; each combo's tooltip names its choice.
    const float combo =
        (ImGui::GetContentRegionAvail().x - 2.0f * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
    const auto axis = [&](engine::Param param, const char* what) {
        ImGui::SetNextItemWidth(std::max(1.0f, combo));
        controls.draw(param);
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
            ImGui::SetTooltip("%s", what);
        }
    };
    ImGui::BeginDisabled(compare);
    axis(engine::Param::kShading,
         compare ? "shading: split, diff and pair show Phong and Gouraud together"
                 : "shading frequency: flat, gouraud (per vertex), phong (per fragment)");
    ImGui::EndDisabled();
    ImGui::SameLine();
    axis(engine::Param::kLighting, "reflection model: phong or blinn-phong");
    ImGui::SameLine();
    axis(engine::Param::kSpecularTint, "highlight colour: the object's or the light's");
    controls.draw(engine::Param::kSrgb);
    ImGui::SameLine();  // one row for both
    controls.draw(engine::Param::kTwoSided);
    // The overlays are in the camera section, which starts closed: the default layout keeps its
    // height.
    controls.draw_rest({engine::Param::kWireframe});
}

void material(PanelState& s, const PanelInfo& info, WidgetRects& rects) {
    // Edited here, a value wins over an OBJ's materials, as the flag does on the command line.
    engine::MtlUse& mtl = s.draft.mtl;
    ParamControls controls(s, rects, "Material");
    controls.draw(engine::Param::kAmbient);
    controls.draw(engine::Param::kDiffuse);
    mtl.scene_specular = controls.draw(engine::Param::kSpecular) || mtl.scene_specular;
    mtl.scene_shininess = controls.draw(engine::Param::kShininess) || mtl.scene_shininess;
    terms_row(s, controls, rects);
    mtl.scene_color =
        color_edit("object", "object_color", s.draft.object_color, rects) || mtl.scene_color;
    refusal_at(s, engine::Param::kObjectColor, rects);
    if (info.mesh_parts != nullptr && !info.mesh_parts->empty()) {
        mesh_materials(s, *info.mesh_parts, rects);
    }
    controls.draw_rest();
}

void light(PanelState& s, const PanelInfo& info, WidgetRects& rects) {
    engine::Light& l = s.draft.light;
    color_edit("light", "light_color", l.color, rects);
    refusal_at(s, engine::Param::kLightColor, rects);
    if (l.moving) {
        // The orbit decides the position: show where the light is now instead of the field.
        glm::dvec3 now = info.light_now;
        ImGui::BeginDisabled();
        drag3("position", now, 0.0f);
        ImGui::EndDisabled();
    } else {
        drag3("position", l.position, 0.01f);
    }
    rects.note("light_pos");
    refusal_at(s, engine::Param::kLightPos, rects);
    ParamControls controls(s, rects, "Light");
    controls.draw(engine::Param::kLightMoving);
    controls.draw(engine::Param::kLightSpeed);
    controls.draw(engine::Param::kDrawLamp);
    ImGui::SameLine();  // the lamp's size right of its checkbox, to the panel's edge
    ImGui::SetNextItemWidth(-FLT_MIN);
    controls.draw(engine::Param::kLampSize);
    controls.draw_rest();
}

void camera(PanelState& s, const PanelInfo& info, WidgetRects& rects) {
    engine::Camera shown = info.camera;
    bool edited = drag3("eye", shown.eye, 0.01f);
    rects.note("camera_pos");
    refusal_at(s, engine::Param::kCameraPos, rects);
    edited = drag3("target", shown.target, 0.01f) || edited;
    rects.note("camera_target");
    refusal_at(s, engine::Param::kCameraTarget, rects);
    if (edited) {
        s.camera_request = shown;
    }
    ParamControls controls(s, rects, "Camera and transform");
    controls.draw(engine::Param::kFov);
    if (ImGui::Button("reset camera (R)")) {
        s.reset_camera_requested = true;
    }
    rects.note("camera_reset");
    overlays(s, controls, rects);
    // The object's rotation is an OBJ model's control (mesh section, object_transform()).
    controls.draw_rest({engine::Param::kRotateAngle});
}

namespace {

/// The object's rotation and scale (--rotate, --scale) and "frame the model".
void object_transform(PanelState& s, ParamControls& controls, WidgetRects& rects) {
    engine::Transform& t = s.draft.transform;
    controls.draw(engine::Param::kRotateAngle);
    drag3("about axis", t.rotate_axis, 0.01f);
    rects.note("rotate_axis");
    refusal_at(s, engine::Param::kRotateAxis, rects);
    drag3("scale", t.scale, 0.01f);
    rects.note("scale");
    refusal_at(s, engine::Param::kScale, rects);
    if (ImGui::Button("frame the model (F)")) {
        s.frame_model_requested = true;
    }
    rects.note("frame_model");
}

}  // namespace

void mesh(PanelState& s, WidgetRects& rects) {
    engine::MeshParams& m = s.draft.mesh;
    // "##kind": the label must differ from the "mesh" header's, or ImGui gives both one ID and
    // the combo never opens.
    ImGui::SetNextItemWidth(-FLT_MIN);
    if (ImGui::BeginCombo("##mesh_kind", m.kind == engine::MeshKind::kObj
                                             ? "OBJ file"
                                             : engine::to_string(m.kind))) {
        for (const auto& [kind, name] : engine::enum_names<engine::MeshKind>()) {
            if (kind == engine::MeshKind::kObj) {
                continue;  // an OBJ file is loaded by its path, below
            }
            if (ImGui::Selectable(name, kind == m.kind)) {
                m.kind = kind;
                s.first_view_requested = kind;
            }
            if (rects.enabled()) {
                rects.note(std::string("mesh_item_") + name);
            }
        }
        if (m.kind == engine::MeshKind::kObj) {
            ImGui::Selectable("OBJ file", true);
        }
        ImGui::EndCombo();
    }
    rects.note("mesh");
    ParamControls controls(s, rects, "Mesh");
    if (m.kind == engine::MeshKind::kSphere) {
        controls.draw(engine::Param::kSphereRings);
        controls.draw(engine::Param::kSphereSegments);
    } else if (m.kind == engine::MeshKind::kTorus) {
        controls.draw(engine::Param::kTorusRings);
        controls.draw(engine::Param::kTorusSegments);
    } else if (m.kind == engine::MeshKind::kTeapot) {
        controls.draw(engine::Param::kTeapotSegments);
    }
    const char* hint = "OBJ file (or drop one)";
    const float button =
        ImGui::CalcTextSize("load OBJ").x + 2.0f * ImGui::GetStyle().FramePadding.x;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - button -
                            ImGui::GetStyle().ItemSpacing.x);
    // Enter in the field loads the file, as the button does.
    const bool entered = ImGui::InputTextWithHint(
        "##obj", hint, s.obj_path.data(), s.obj_path.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    rects.note("obj_path", hint);
    ImGui::SameLine();
    if (ImGui::Button("load OBJ") || entered) {
        m.kind = engine::MeshKind::kObj;
        m.obj_path = s.obj_path.data();
    }
    rects.note("obj_load");
    if (m.kind == engine::MeshKind::kObj) {  // what an imported model may need fixed
        obj_settings(m, controls, rects);
        object_transform(s, controls, rects);
    }
}

void scene(PanelState& s, WidgetRects& rects) {
    const char* hint = "scene file (or drop a .json)";
    ImGui::SetNextItemWidth(-FLT_MIN);
    ImGui::InputTextWithHint("##scene", hint, s.scene_path.data(), s.scene_path.size());
    rects.note("scene_path", hint);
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
    if (ImGui::Button("save PNG + JSON (F12)")) {
        s.screenshot_requested = true;
    }
    rects.note("screenshot");
    if (ImGui::Button("reset to defaults")) {
        s.reset_requested = true;
    }
    rects.note("reset");
}

void stats(const FramePlot& stats, const PanelInfo& info) {
    const double interval = stats.latest_interval();
    ImGui::Text("frame %.2f ms (%.0f/s)", interval, interval > 0.0 ? 1000.0 / interval : 0.0);
    if (stats.latest_gpu()) {
        ImGui::Text("CPU %.2f ms   GPU %.2f ms", stats.latest_cpu(), *stats.latest_gpu());
    } else {
        ImGui::Text("CPU %.2f ms   GPU -", stats.latest_cpu());
    }
    ImGui::PlotLines("cpu ms", stats.cpu(), stats.count(), stats.offset(), nullptr, 0.0f, FLT_MAX,
                     ImVec2(0, 2.5f * ImGui::GetFontSize()));
    ImGui::PlotLines("gpu ms", stats.gpu(), stats.count(), stats.offset(), nullptr, 0.0f, FLT_MAX,
                     ImVec2(0, 2.5f * ImGui::GetFontSize()));
    ImGui::TextWrapped("%s", info.device.c_str());
    ImGui::TextWrapped("driver %s", info.driver.c_str());
    ImGui::TextWrapped("view %ux%u, %s, %zu triangles", info.view.width, info.view.height,
                       info.present_mode, info.triangles);
    ImGui::TextWrapped("drawing %s", info.pipeline.c_str());
}

}  // namespace viewer::sections
