// app/scene_io/scene_schema.cpp — the scene-file key table (app/scene_io/scene_schema.h).
//
// The keys are the scene parameter table's (app/params/scene_param_table.h): each is read and
// written through the one field accessor of its entry, so the read and the write of a key touch
// the same field by construction, with the JSON type of the field's type.
#include "app/scene_io/scene_schema.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "app/params/scene_param_table.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using engine::Param;
using engine::SceneParams;
using nlohmann::json;
using Problem = std::optional<std::string>;

/// A key whose value is one JSON type: `read` converts it or says what it must be.
template <typename T, typename Read>
SceneKey typed(const SceneParam& entry, FieldOf<T> get, Read read) {
    return {
        entry.key, entry.param,
        [=](const json& v, SceneParams& p, const fs::path&) -> Problem { return read(v, get(p)); },
        [=](const SceneParams& p) { return json(get(const_cast<SceneParams&>(p))); }};
}

Problem read_number(const json& v, double& out) {
    if (!v.is_number()) {
        return "a number";
    }
    out = v.get<double>();
    return std::nullopt;
}

Problem read_integer(const json& v, int& out) {
    const bool ok = v.is_number_integer() && v.get<int64_t>() >= std::numeric_limits<int>::min() &&
                    v.get<int64_t>() <= std::numeric_limits<int>::max();
    if (!ok) {
        return "an integer";
    }
    out = v.get<int>();
    return std::nullopt;
}

Problem read_unsigned(const json& v, uint32_t& out) {
    if (!v.is_number_unsigned() || v.get<uint64_t>() > std::numeric_limits<uint32_t>::max()) {
        return "an unsigned integer";
    }
    out = v.get<uint32_t>();
    return std::nullopt;
}

Problem read_boolean(const json& v, bool& out) {
    if (!v.is_boolean()) {
        return "true or false";
    }
    out = v.get<bool>();
    return std::nullopt;
}

Problem read_vec3(const json& v, glm::dvec3& out) {
    const bool ok = v.is_array() && v.size() == 3 &&
                    std::ranges::all_of(v, [](const json& c) { return c.is_number(); });
    if (!ok) {
        return "an array of 3 numbers";
    }
    out = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
    return std::nullopt;
}

SceneKey vec3(const SceneParam& entry, FieldOf<glm::dvec3> get) {
    return {entry.key, entry.param,
            [=](const json& v, SceneParams& p, const fs::path&) { return read_vec3(v, get(p)); },
            [=](const SceneParams& p) {
                const glm::dvec3& value = get(const_cast<SceneParams&>(p));
                return json::array({value.x, value.y, value.z});
            }};
}

/// A string naming one of the choice's values, spelled as engine/scene/enum_names.h spells it.
SceneKey choice(const SceneParam& entry, const ChoiceField& c) {
    return {entry.key, entry.param,
            [c](const json& v, SceneParams& p, const fs::path&) -> Problem {
                if (v.is_string() && c.set(p, v.get<std::string>())) {
                    return std::nullopt;
                }
                std::string expected;
                for (const char* name : c.names) {
                    expected += (expected.empty() ? "" : ", ") + std::string(name);
                }
                return "one of " + expected;
            },
            [c](const SceneParams& p) { return json(c.get(p)); }};
}

/// An array of term names (["ambient", "specular"]), each at most once, at least one.
SceneKey terms(const SceneParam& entry, FieldOf<engine::Terms> get) {
    return {entry.key, entry.param,
            [=](const json& v, SceneParams& p, const fs::path&) -> Problem {
                const Problem expected =
                    "a non-empty array of distinct names of ambient, diffuse, specular";
                if (!v.is_array() ||
                    !std::ranges::all_of(v, [](const json& name) { return name.is_string(); })) {
                    return expected;
                }
                std::vector<std::string> names;
                for (const json& name : v) {
                    names.push_back(name.get<std::string>());
                }
                const std::vector<std::string_view> views(names.begin(), names.end());
                auto parsed = engine::terms_named(views);
                if (!parsed) {
                    return expected;
                }
                get(p) = *parsed;
                return std::nullopt;
            },
            [=](const SceneParams& p) {
                const engine::Terms& value = get(const_cast<SceneParams&>(p));
                json names = json::array();
                for (size_t i = 0; i < engine::kTermNames.size(); ++i) {
                    if (engine::has_term(value, i)) {
                        names.push_back(engine::kTermNames[i]);
                    }
                }
                return names;
            }};
}

/// Absolute when written, so the file can be read from any folder; a relative path read from a
/// file is taken relative to that file's folder.
SceneKey obj_path() {
    return {"mesh.obj_path", Param::kObjPath,
            [](const json& v, SceneParams& p, const fs::path& folder) -> Problem {
                if (!v.is_string()) {
                    return "a string";
                }
                const fs::path path = v.get<std::string>();
                p.mesh.obj_path = path.empty() || path.is_absolute()
                                      ? path.string()
                                      : (folder / path).lexically_normal().string();
                return std::nullopt;
            },
            [](const SceneParams& p) {
                if (p.mesh.obj_path.empty()) {
                    return json(p.mesh.obj_path);
                }
                std::error_code ec;  // without a current folder the path stays as given
                const fs::path absolute = fs::absolute(p.mesh.obj_path, ec);
                return json(ec ? p.mesh.obj_path : absolute.lexically_normal().string());
            }};
}

/// Free text for people ("what the scene shows"): checked to be a string, not stored.
SceneKey description() {
    return {"description",
            Param::kNone,
            [](const json& v, SceneParams&, const fs::path&) -> Problem {
                return v.is_string() ? Problem{} : Problem{"a string"};
            },
            {}};
}

/// The key of a table entry, read and written as its field's type.
SceneKey key_of(const SceneParam& entry) {
    return std::visit(
        [&](const auto& get) -> SceneKey {
            using F = std::remove_cvref_t<decltype(get)>;
            if constexpr (std::is_same_v<F, FieldOf<double>>) {
                return typed(entry, get, read_number);
            } else if constexpr (std::is_same_v<F, FieldOf<int>>) {
                return typed(entry, get, read_integer);
            } else if constexpr (std::is_same_v<F, FieldOf<uint32_t>>) {
                return typed(entry, get, read_unsigned);
            } else if constexpr (std::is_same_v<F, FieldOf<bool>>) {
                return typed(entry, get, read_boolean);
            } else if constexpr (std::is_same_v<F, FieldOf<glm::dvec3>>) {
                return vec3(entry, get);
            } else if constexpr (std::is_same_v<F, ChoiceField>) {
                return choice(entry, get);
            } else if constexpr (std::is_same_v<F, FieldOf<engine::Terms>>) {
                return terms(entry, get);
            } else {
                assert(entry.param == Param::kObjPath && "a key without a field");
                return obj_path();
            }
        },
        entry.field);
}

/// "description", then every table entry with a key, in the table's order.
std::vector<SceneKey> make_keys() {
    std::vector<SceneKey> keys = {description()};
    for (const SceneParam& entry : scene_params()) {
        if (*entry.key != '\0') {
            keys.push_back(key_of(entry));
        }
    }
    return keys;
}

}  // namespace

const std::vector<SceneKey>& scene_keys() {
    static const std::vector<SceneKey> keys = make_keys();
    return keys;
}

const SceneKey* find_scene_key(std::string_view path) {
    const auto& keys = scene_keys();
    const auto it = std::ranges::find_if(keys, [&](const SceneKey& k) { return k.path == path; });
    return it == keys.end() ? nullptr : &*it;
}

bool is_scene_group(std::string_view path) {
    return std::ranges::any_of(scene_keys(), [&](const SceneKey& k) {
        return k.path.size() > path.size() && k.path.starts_with(path) &&
               k.path[path.size()] == '.';
    });
}

std::string scene_key_of(engine::Param param) {
    if (param == Param::kImageSize) {
        return "width and height";
    }
    for (const SceneKey& k : scene_keys()) {
        if (k.param == param && param != Param::kNone) {
            return std::string(k.path);
        }
    }
    return {};
}

}  // namespace app
