// app/scene_io/scene_file.cpp — reading scene JSON strictly (every key known, every type checked,
// no key twice) with bounded memory, and writing it.
//
// The keys, their types and the fields they set come from one table (app/scene_io/scene_schema.h),
// which scene_to_json writes from too. The text is parsed by parse_bounded_json, which builds only
// the scene's part of the document: a capture.json's per-frame timings stream by unstored.
#include "app/scene_io/scene_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "app/common/json_text.h"
#include "app/common/text.h"
#include "app/scene_io/bounded_json.h"
#include "app/scene_io/input_file.h"
#include "app/scene_io/scene_json.h"
#include "app/scene_io/scene_schema.h"
#include "engine/core/atomic_file.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using engine::Error;
using engine::Result;
using engine::SceneParams;
using nlohmann::json;

/// "a string \"x\"": what the user wrote, for type errors.
std::string describe(const json& value) {
    std::string shown = json_text(value);
    if (shown.size() > 40) {
        shown = shown.substr(0, 37) + "...";
    }
    return std::string(value.type_name()) + " " + shown;
}

/// Walks the kept document against the key table, writing each key into SceneParams; the first
/// problem is kept, and the parameters the file set are listed.
class SceneReader {
  public:
    SceneReader(SceneParams& params, fs::path folder, std::string shown_prefix)
        : params_(params), folder_(std::move(folder)), shown_prefix_(std::move(shown_prefix)) {}

    /// `value` is the object at `path` ("" for the scene itself, "camera" for a group).
    void object(const json& value, const std::string& path) {
        if (!value.is_object()) {
            return type_error(path, "an object", value);
        }
        for (const auto& [name, item] : value.items()) {
            const std::string key = path.empty() ? name : path + "." + name;
            if (is_scene_group(key)) {
                object(item, key);
            } else if (const SceneKey* entry = find_scene_key(key); entry != nullptr) {
                if (auto problem = entry->read(item, params_, folder_)) {
                    type_error(key, *problem, item);
                } else if (entry->param != engine::Param::kNone) {
                    set_.push_back(entry->param);
                }
            } else {
                unknown(key);
            }
        }
    }

    void unknown(const std::string& key) {
        const std::string shown = shown_prefix_ + key;
        // A hostile key may be megabytes long: the message shows its start.
        fail("unknown key '" + (shown.size() > 60 ? shown.substr(0, 57) + "..." : shown) + "'");
    }

    const std::optional<std::string>& error() const { return error_; }
    const std::vector<engine::Param>& set() const { return set_; }

  private:
    void fail(const std::string& message) {
        if (!error_) {
            error_ = message;
        }
    }
    void type_error(const std::string& key, const std::string& expected, const json& got) {
        fail("'" + shown_prefix_ + key + "' must be " + expected + ", got " + describe(got));
    }

    SceneParams& params_;
    fs::path folder_;
    std::string shown_prefix_;
    std::optional<std::string> error_;
    std::vector<engine::Param> set_;
};

// Limits against hostile files: a scene is a few hundred bytes and four levels deep, a capture.json
// of 100000 frames about 15 MB. Only the scene's part is stored (parse_bounded_json), and deeper
// nesting is refused while parsing, so no recursive walk of the document can exhaust the stack.
constexpr size_t kMaxSceneBytes = size_t{64} << 20;

/// Devices and folders are refused and the size is checked before reading
/// (app/scene_io/input_file.h).
Result<std::string> read_text(const fs::path& path) {
    return read_input_file(path, kMaxSceneBytes, "scene file");
}

/// A capture.json holds the scene under "scene"; a scene file's keys are the table's top level.
bool kept_at_top_level(std::string_view key) {
    const std::string name(key);
    return name == "scene" || is_scene_group(name) || find_scene_key(name) != nullptr;
}

}  // namespace

std::string scene_file_message(const std::string& name, const Error& error) {
    const std::string key = scene_key_of(error.param);
    if (error.param == engine::Param::kNone || key.empty()) {
        return name + ": " + error.message;
    }
    return name + ": " + key + ": " + error.detail;
}

Result<SceneParams> parse_scene_json(std::string_view text, const std::string& name,
                                     const fs::path& folder, const SceneParams& base,
                                     std::vector<engine::Param>* params_set) {
    auto doc = parse_bounded_json(text, kept_at_top_level);
    if (!doc) {
        return engine::invalid_input(name + ": " + one_line(doc.error().message));
    }
    const bool capture = doc->kept.contains("scene");
    SceneParams params = base;
    SceneReader reader(params, folder, capture ? "scene." : "");
    if (capture) {
        // The run's other keys (device, timings) describe the capture, not the scene.
        const json& scene = doc->kept["scene"];
        if (!scene.is_object()) {
            return engine::invalid_input(name + ": 'scene' must be an object, got " +
                                         describe(scene));
        }
        reader.object(scene, "");
    } else {
        if (!doc->skipped.empty()) {
            reader.unknown(doc->skipped.front());
        }
        reader.object(doc->kept, "");
    }
    if (reader.error()) {
        // Keys and strings are quoted from the file: a "\n" escape in a key would otherwise split
        // the error line (fuzzer finding 4).
        return engine::invalid_input(name + ": " + one_line(*reader.error()));
    }
    if (auto valid = engine::validate(params); !valid) {
        const bool from_file =
            std::ranges::find(reader.set(), valid.error().param) != reader.set().end();
        Error error = valid.error();
        error.message = from_file ? scene_file_message(name, error) : name + ": " + error.message;
        return std::unexpected(std::move(error));
    }
    if (params_set != nullptr) {
        *params_set = reader.set();
    }
    return params;
}

Result<SceneParams> read_scene_file(const fs::path& path, const SceneParams& base,
                                    std::vector<engine::Param>* params_set) {
    auto text = read_text(path);
    if (!text) {
        return std::unexpected(text.error());
    }
    return parse_scene_json(*text, path.string(), path.parent_path(), base, params_set);
}

Result<void> write_scene_file(const fs::path& path, const SceneParams& params) {
    const std::string text = json_text(scene_to_json(params), 2) + "\n";
    if (auto written =
            engine::write_file_atomic(path, std::vector<uint8_t>(text.begin(), text.end()));
        !written) {
        return engine::invalid_input("--save-scene " + path.string() + ": " +
                                     written.error().message);
    }
    return {};
}

}  // namespace app
