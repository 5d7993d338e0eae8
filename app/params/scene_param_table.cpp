// app/params/scene_param_table.cpp — the scene parameter table (app/params/scene_param_table.h).
//
// One entry per parameter, in --help's order within each group; the entries are in
// app/params/scene_entries_*.cpp, one function per group.
#include "app/params/scene_param_table.h"

#include <algorithm>
#include <cassert>
#include <string>
#include <type_traits>

#include "app/common/text.h"
#include "app/params/scene_param_entries.h"

namespace app {
namespace {

std::vector<SceneParam> make_table() {
    std::vector<SceneParam> table;
    for (auto part : {entries::output_params, entries::mesh_params, entries::material_params,
                      entries::light_params, entries::camera_params, entries::overlay_params}) {
        for (SceneParam& entry : part()) {
            table.push_back(std::move(entry));
        }
    }
    return table;
}

}  // namespace

std::span<const SceneParam> scene_params() {
    static const std::vector<SceneParam> table = make_table();
    return table;
}

const SceneParam& scene_param(engine::Param param) {
    const auto table = scene_params();
    const auto it = std::ranges::find(table, param, &SceneParam::param);
    assert(it != table.end() && "scene_param: a Param without a table entry");
    return *it;
}

const SceneParam* scene_param_of_flag(std::string_view flag) {
    const auto table = scene_params();
    const auto it = std::ranges::find_if(
        table, [&](const SceneParam& entry) { return !flag.empty() && entry.flag == flag; });
    return it == table.end() ? nullptr : &*it;
}

std::string default_text(const SceneParam& entry) {
    const engine::SceneParams defaults;
    return std::visit(
        [&](const auto& get) -> std::string {
            using F = std::remove_cvref_t<decltype(get)>;
            if constexpr (std::is_same_v<F, ChoiceField>) {
                return get.get(defaults);
            } else if constexpr (std::is_same_v<F, FieldOf<engine::Terms>>) {
                return engine::to_string(get(const_cast<engine::SceneParams&>(defaults)));
            } else if constexpr (std::is_same_v<F, FieldOf<double>> ||
                                 std::is_same_v<F, FieldOf<int>> ||
                                 std::is_same_v<F, FieldOf<glm::dvec3>>) {
                return show(get(const_cast<engine::SceneParams&>(defaults)));
            } else {
                return "";  // switches, sizes and the path show no default
            }
        },
        entry.field);
}

std::string value_name(const SceneParam& entry) {
    const auto* choice = std::get_if<ChoiceField>(&entry.field);
    if (*entry.value_name != '\0' || choice == nullptr) {
        return entry.value_name;
    }
    std::string names;
    for (const char* name : choice->names) {
        names += (names.empty() ? "" : "|") + std::string(name);
    }
    return names;
}

std::string expected_names(const ChoiceField& choice) {
    return expected_names(std::span<const char* const>(choice.names));
}

std::string expected_names(std::span<const char* const> names) {
    // Up to five read as a sentence ("file, smooth or flat"); a longer list as a list.
    const bool long_list = names.size() > 5;
    std::string text = long_list ? "one of " : "";
    for (size_t i = 0; i < names.size(); ++i) {
        const bool last = i + 1 == names.size();
        text += std::string(i == 0 ? "" : (last && !long_list ? " or " : ", ")) + names[i];
    }
    return text;
}

}  // namespace app