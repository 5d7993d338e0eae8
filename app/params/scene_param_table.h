// app/params/scene_param_table.h — the scene parameter table: every SceneParams input declared once
// with its type, field, command-line flag, scene-file key, panel control, help text and formula
// symbol.
//
// The flags and --help (app/cli/flag_table.cpp, flag_switches.cpp; the man page and the completion
// read --help's parser), the scene file read and written (app/scene_io/scene_schema.cpp) and the
// panel's scalar controls (app/viewer/panel_sections.cpp) are generated from it. The ranges are
// the engine's (engine::validate, engine/scene/scene_params.h limits::): the help text states them
// from the same constants, and the engine's error about a parameter is worded with the flag or key
// this table gives it (app/cli/input_names.h).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "engine/core/param.h"
#include "engine/scene/enum_names.h"
#include "engine/scene/scene_params.h"

namespace app {

/// A SceneParams field of type T, reached from the whole value.
template <typename T>
using FieldOf = T& (*)(engine::SceneParams&);

/// An enumeration field, reached by the names of engine/scene/enum_names.h.
struct ChoiceField {
    const char* noun;                ///< what a name names, for messages ("up axis")
    std::vector<const char*> names;  ///< in the order they are listed
    /// Sets the value named `name` (as the table spells it); false when no value has that name.
    bool (*set)(engine::SceneParams& params, std::string_view name);
    const char* (*get)(const engine::SceneParams& params);
};

/// Where a parameter's value lives and what type it has; std::monostate for an input with no
/// field of its own (the OBJ path is kept by the mesh flag and its own key). engine::Terms is a
/// set of names (engine/scene/terms.h): a comma list on the command line, an array in a scene
/// file.
using Field = std::variant<std::monostate, FieldOf<double>, FieldOf<int>, FieldOf<uint32_t>,
                           FieldOf<glm::dvec3>, FieldOf<bool>, ChoiceField, FieldOf<engine::Terms>>;

/// `params.a.b` for a member path &SceneParams::a, &A::b: field<&SceneParams::light,
/// &engine::Light::speed>().
template <auto... Path>
constexpr auto field() {
    using T = std::remove_cvref_t<decltype((std::declval<engine::SceneParams&>().*....*Path))>;
    return static_cast<FieldOf<T>>([](engine::SceneParams& p) -> T& { return (p.*....*Path); });
}

/// An enumeration field, named by engine::enum_names<E>(); `noun` says what a name names.
template <auto... Path>
ChoiceField choice(const char* noun) {
    using E = std::remove_cvref_t<decltype((std::declval<engine::SceneParams&>().*....*Path))>;
    ChoiceField c;
    c.noun = noun;
    for (const engine::EnumName<E>& entry : engine::enum_names<E>()) {
        c.names.push_back(entry.name);
    }
    c.set = [](engine::SceneParams& p, std::string_view name) {
        const auto value = engine::value_named<E>(name);
        if (value) {
            (p.*....*Path) = *value;
        }
        return value.has_value();
    };
    c.get = [](const engine::SceneParams& p) { return engine::name_of((p.*....*Path)); };
    return c;
}

/// The panel control of a parameter: a slider (numbers and integers), a checkbox (switches) or a
/// combo (a choice's names) or a row of toggles, one per name (a set of names: the terms).
struct PanelControl {
    enum class Widget { kNone, kSlider, kLogSlider, kCheckbox, kCombo, kToggles };
    Widget widget = Widget::kNone;
    const char* label = "";  ///< the control's label ("##..." hides it)
    const char* id = "";     ///< the name the layout tests find it by (app/viewer/widget_rects.h);
                             ///< toggles add "_NAME" for each one
    double lo = 0.0;         ///< the slider's span; Ctrl+click types any value validate() takes
    double hi = 0.0;
    const char* format = "";  ///< printf format of the slider's value
    const char* sample = "";  ///< the widest text the control must fit ("" = its label's)
    bool exact = false;  ///< the value is not rounded to the format (a typed value stays as typed)
};

/// One scene parameter.
struct SceneParam {
    engine::Param param;
    Field field;
    /// The --help group, also the panel section the control belongs to ("Material").
    const char* group = "";
    /// The command-line flag ("--light-speed"); a switch for a bool field; "" for none. With
    /// `custom_flag` the front end supplies the flag's setter (a flag that sets several fields).
    const char* flag = "";
    const char* value_name = "";  ///< the flag's value in --help ("S"); "" lists a choice's names
    std::string help = {};        ///< the flag's --help text
    bool custom_flag = false;
    bool switch_clears = false;  ///< the switch sets false ("--no-lamp")
    const char* key = "";        ///< the scene-file key ("light.speed"); "" for none
    PanelControl panel = {};
    /// The symbol of the lighting formula (docs/lighting.md), shown as the control's tooltip:
    /// "k_a", "n"; "" for none.
    const char* symbol = "";
};

/// Every scene parameter, in --help's order within each group.
std::span<const SceneParam> scene_params();

/// The entry of `param`; asserts that there is one.
const SceneParam& scene_param(engine::Param param);

/// The entry whose flag is `flag`, or nullptr.
const SceneParam* scene_param_of_flag(std::string_view flag);

/// A field's value as --help's default shows it ("0.2", "1,1,1", "phong"); "" for a switch.
std::string default_text(const SceneParam& entry);

/// The flag's value name: its own, or a choice's names joined by '|' ("phong|gouraud").
std::string value_name(const SceneParam& entry);

/// A choice's names for a message: "a or b", "a, b or c"; a long list as "one of a, b, c, ...".
std::string expected_names(const ChoiceField& choice);
std::string expected_names(std::span<const char* const> names);

/// A reference to `entry`'s field of type T in `params`; `entry` must hold that type.
template <typename T>
T& field_in(const SceneParam& entry, engine::SceneParams& params) {
    return std::get<FieldOf<T>>(entry.field)(params);
}
template <typename T>
const T& field_in(const SceneParam& entry, const engine::SceneParams& params) {
    // The accessor only forms the reference; nothing is written through it.
    return std::get<FieldOf<T>>(entry.field)(const_cast<engine::SceneParams&>(params));
}

}  // namespace app
