// app/scene_io/scene_file.cpp — reading scene JSON strictly (every key known, every type checked),
// writing it.
//
// The key tables below mirror scene_to_json one to one; test_scene_file checks that every key it
// writes is read back, so a field added to one and not the other fails a test.
#include "app/scene_io/scene_file.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "app/common/text.h"
#include "app/scene_io/input_file.h"
#include "app/scene_io/scene_json.h"
#include "engine/core/atomic_file.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using engine::Error;
using engine::Result;
using engine::SceneParams;
using nlohmann::json;

std::unexpected<Error> invalid(const std::string& message) {
    return engine::fail(Error::Kind::kInvalidInput, message);
}

/// "a string (\"x\")": what the user wrote, for type errors.
std::string describe(const json& value) {
    std::string shown = value.dump();
    if (shown.size() > 40) {
        shown = shown.substr(0, 37) + "...";
    }
    return std::string(value.type_name()) + " " + shown;
}

/// Walks the JSON, writing each known key into SceneParams; the first problem is kept.
class SceneReader {
  public:
    using Handler = std::function<void(const json&, const std::string& key)>;
    using Fields = std::vector<std::pair<std::string_view, Handler>>;

    explicit SceneReader(fs::path folder) : folder_(std::move(folder)) {}

    void object(const json& value, const std::string& prefix, const Fields& fields) {
        if (!value.is_object()) {
            return type_error(prefix, "an object", value);
        }
        for (const auto& [name, item] : value.items()) {
            const std::string key = prefix.empty() ? name : prefix + "." + name;
            const auto it =
                std::ranges::find_if(fields, [&](const auto& f) { return f.first == name; });
            if (it == fields.end()) {
                // A hostile key may be megabytes long: the message shows its start.
                fail("unknown key '" + (key.size() > 60 ? key.substr(0, 57) + "..." : key) + "'");
            } else {
                it->second(item, key);
            }
        }
    }

    Handler number(double& out) {
        return [this, &out](const json& v, const std::string& key) {
            v.is_number() ? void(out = v.get<double>()) : type_error(key, "a number", v);
        };
    }
    Handler integer(int& out) {
        return [this, &out](const json& v, const std::string& key) {
            const bool ok = v.is_number_integer() &&
                            v.get<int64_t>() >= std::numeric_limits<int>::min() &&
                            v.get<int64_t>() <= std::numeric_limits<int>::max();
            ok ? void(out = v.get<int>()) : type_error(key, "an integer", v);
        };
    }
    Handler unsigned_integer(uint32_t& out) {
        return [this, &out](const json& v, const std::string& key) {
            const bool ok =
                v.is_number_unsigned() && v.get<uint64_t>() <= std::numeric_limits<uint32_t>::max();
            ok ? void(out = v.get<uint32_t>()) : type_error(key, "an unsigned integer", v);
        };
    }
    Handler boolean(bool& out) {
        return [this, &out](const json& v, const std::string& key) {
            v.is_boolean() ? void(out = v.get<bool>()) : type_error(key, "true or false", v);
        };
    }
    Handler vec3(glm::dvec3& out) {
        return [this, &out](const json& v, const std::string& key) {
            const bool ok = v.is_array() && v.size() == 3 &&
                            std::ranges::all_of(v, [](const json& c) { return c.is_number(); });
            ok ? void(out = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()})
               : type_error(key, "an array of 3 numbers", v);
        };
    }
    /// A string naming one of `names`' values.
    template <typename E>
    Handler choice(E& out, std::vector<std::pair<std::string_view, E>> names) {
        return [this, &out, names = std::move(names)](const json& v, const std::string& key) {
            std::string expected;
            for (const auto& [name, value] : names) {
                if (v.is_string() && v.get<std::string>() == name) {
                    out = value;
                    return;
                }
                expected += (expected.empty() ? "" : ", ") + std::string(name);
            }
            type_error(key, "one of " + expected, v);
        };
    }
    Handler path(std::string& out) {
        return [this, &out](const json& v, const std::string& key) {
            if (!v.is_string()) {
                return type_error(key, "a string", v);
            }
            const fs::path p = v.get<std::string>();
            out = p.empty() || p.is_absolute() ? p.string()
                                               : (folder_ / p).lexically_normal().string();
        };
    }
    Handler ignored_string() {
        return [this](const json& v, const std::string& key) {
            if (!v.is_string()) {
                type_error(key, "a string", v);
            }
        };
    }

    const std::optional<std::string>& error() const { return error_; }

  private:
    void fail(const std::string& message) {
        if (!error_) {
            error_ = message;
        }
    }
    void type_error(const std::string& key, const std::string& expected, const json& got) {
        fail("'" + key + "' must be " + expected + ", got " + describe(got));
    }

    fs::path folder_;
    std::optional<std::string> error_;
};

SceneReader::Fields mesh_fields(SceneReader& r, engine::MeshParams& m) {
    using engine::MeshKind;
    using engine::NormalsMode;
    return {{"kind", r.choice(m.kind, {{"cube", MeshKind::kCube},
                                       {"sphere", MeshKind::kSphere},
                                       {"torus", MeshKind::kTorus},
                                       {"plane", MeshKind::kPlane},
                                       {"teapot", MeshKind::kTeapot},
                                       {"obj", MeshKind::kObj}})},
            {"obj_path", r.path(m.obj_path)},
            {"sphere_rings", r.integer(m.sphere_rings)},
            {"sphere_segments", r.integer(m.sphere_segments)},
            {"torus_rings", r.integer(m.torus_rings)},
            {"torus_segments", r.integer(m.torus_segments)},
            {"torus_major", r.number(m.torus_major)},
            {"torus_minor", r.number(m.torus_minor)},
            {"teapot_segments", r.integer(m.teapot_segments)},
            {"normals", r.choice(m.normals, {{"file", NormalsMode::kFile},
                                             {"smooth", NormalsMode::kSmooth},
                                             {"flat", NormalsMode::kFlat}})},
            {"crease_angle_deg", r.number(m.crease_angle_deg)},
            {"fit", r.boolean(m.fit)}};
}

SceneReader::Fields scene_fields(SceneReader& r, SceneParams& p) {
    using engine::Shading;
    auto sub = [&r](std::function<SceneReader::Fields()> make) -> SceneReader::Handler {
        return [&r, make](const json& v, const std::string& key) { r.object(v, key, make()); };
    };
    return {
        {"description", r.ignored_string()},  // for people: what the scene shows
        {"shading",
         r.choice(p.shading, {{"phong", Shading::kPhong}, {"gouraud", Shading::kGouraud}})},
        {"mesh", sub([&] { return mesh_fields(r, p.mesh); })},
        {"transform", sub([&]() -> SceneReader::Fields {
             return {{"translate", r.vec3(p.transform.translate)},
                     {"rotate_deg", r.number(p.transform.rotate_deg)},
                     {"rotate_axis", r.vec3(p.transform.rotate_axis)},
                     {"scale", r.vec3(p.transform.scale)}};
         })},
        {"material", sub([&]() -> SceneReader::Fields {
             return {{"ambient", r.number(p.material.ambient)},
                     {"diffuse", r.number(p.material.diffuse)},
                     {"specular", r.number(p.material.specular)},
                     {"shininess", r.number(p.material.shininess)}};
         })},
        {"object_color", r.vec3(p.object_color)},
        {"light", sub([&]() -> SceneReader::Fields {
             return {{"position", r.vec3(p.light.position)},
                     {"color", r.vec3(p.light.color)},
                     {"moving", r.boolean(p.light.moving)},
                     {"speed", r.number(p.light.speed)},
                     {"draw_lamp", r.boolean(p.light.draw_lamp)},
                     {"lamp_size", r.number(p.light.lamp_size)}};
         })},
        {"camera", sub([&]() -> SceneReader::Fields {
             return {{"eye", r.vec3(p.camera.eye)},
                     {"target", r.vec3(p.camera.target)},
                     {"up", r.vec3(p.camera.up)},
                     {"fov_deg", r.number(p.camera.fov_deg)},
                     {"near", r.number(p.camera.near_plane)},
                     {"far", r.number(p.camera.far_plane)}};
         })},
        {"clear_color", r.vec3(p.clear_color)},
        {"width", r.unsigned_integer(p.width)},
        {"height", r.unsigned_integer(p.height)},
        {"srgb", r.boolean(p.srgb)},
        {"fps", r.number(p.fps)},
    };
}

// Limits against hostile files: a scene is a few hundred bytes and four levels deep, a capture.json
// of 100000 frames about 15 MB. Deeper nesting is refused while parsing, so no recursive walk of
// the document (dump, comparison) can exhaust the stack.
constexpr size_t kMaxSceneBytes = size_t{64} << 20;
constexpr int kMaxNesting = 32;

/// Devices and folders are refused and the size is checked before reading
/// (app/scene_io/input_file.h).
Result<std::string> read_text(const fs::path& path) {
    return read_input_file(path, kMaxSceneBytes, "scene file");
}

}  // namespace

Result<SceneParams> parse_scene_json(std::string_view text, const std::string& name,
                                     const fs::path& folder, const SceneParams& base) {
    json doc;
    bool too_deep = false;
    // Returning false discards the too-deep value, so its contents are not even stored.
    const json::parser_callback_t limit_depth = [&](int depth, json::parse_event_t event, json&) {
        const bool opens =
            event == json::parse_event_t::object_start || event == json::parse_event_t::array_start;
        too_deep = too_deep || (opens && depth >= kMaxNesting);
        return !too_deep;
    };
    try {
        doc = json::parse(text, limit_depth);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for "1e999"
        // nlohmann's message carries the line and column: "[json.exception.parse_error.101] ..."
        std::string what = e.what();
        const size_t bracket = what.find("] ");
        return invalid(name + ": not valid JSON: " +
                       what.substr(bracket == std::string::npos ? 0 : bracket + 2));
    }
    if (too_deep) {
        return invalid(name + ": the JSON is nested deeper than " + std::to_string(kMaxNesting) +
                       " levels");
    }
    // A capture.json holds the scene under "scene" beside keys that describe the run.
    const bool capture = doc.is_object() && doc.contains("scene");
    const json& scene = capture ? doc["scene"] : doc;
    SceneParams params = base;
    SceneReader reader(folder);
    reader.object(scene, capture ? "scene" : "", scene_fields(reader, params));
    if (reader.error()) {
        // Keys and strings are quoted from the file: a "\n" escape in a key would otherwise split
        // the error line (fuzzer finding 4).
        return invalid(name + ": " + one_line(*reader.error()));
    }
    if (auto valid = engine::validate(params); !valid) {
        return invalid(name + ": " + valid.error().message);
    }
    return params;
}

Result<SceneParams> read_scene_file(const fs::path& path, const SceneParams& base) {
    auto text = read_text(path);
    if (!text) {
        return std::unexpected(text.error());
    }
    return parse_scene_json(*text, path.string(), path.parent_path(), base);
}

Result<void> write_scene_file(const fs::path& path, const SceneParams& params) {
    const std::string text = scene_to_json(params).dump(2) + "\n";
    if (auto written =
            engine::write_file_atomic(path, std::vector<uint8_t>(text.begin(), text.end()));
        !written) {
        return invalid("--save-scene " + path.string() + ": " + written.error().message);
    }
    return {};
}

}  // namespace app
