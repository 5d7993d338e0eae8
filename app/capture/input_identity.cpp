// app/capture/input_identity.cpp — capture.json's "inputs" and their comparison
// (app/capture/input_identity.h).
#include "app/capture/input_identity.h"

#include <filesystem>
#include <system_error>

#include "app/common/json_text.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// `path` relative to `folder` when it lies under it ("meshes/bunny.obj"), else empty.
fs::path under(const fs::path& path, const fs::path& folder) {
    if (folder.empty()) {
        return {};
    }
    std::error_code ec;
    const fs::path base = fs::absolute(folder, ec).lexically_normal();
    const fs::path relative = path.lexically_relative(base);
    if (ec || relative.empty() || *relative.begin() == "..") {
        return {};
    }
    return relative;
}

/// Where a record names `path`: under the scene file's folder, else under --out, else absolute.
std::string record_path(const std::string& path, const Options& options) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(path, ec).lexically_normal();
    if (ec) {
        return utf8_or_escaped(path);
    }
    fs::path relative;
    if (!options.scene_file.empty()) {
        const fs::path folder = options.scene_file.parent_path();
        relative = under(absolute, folder.empty() ? fs::path(".") : folder);
    }
    if (relative.empty()) {
        relative = under(absolute, options.out_dir);
    }
    return utf8_or_escaped((relative.empty() ? absolute : relative).string());
}

/// The role's words in messages: "OBJ file", "MTL file".
std::string role_words(const json& entry) {
    const json role = entry.value("role", json("input"));
    std::string words = role.is_string() ? role.get<std::string>() : "input";
    for (char& c : words) {
        c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
    }
    return words + " file";
}

/// The first 12 digits of an entry's hash, as messages show it.
std::string short_hash(const json& entry) {
    const json hash = entry.value("sha256", json());
    return hash.is_string() ? hash.get<std::string>().substr(0, 12) + "…" : "unknown";
}

/// How many entries of `inputs` have `role`.
size_t count_role(const json& inputs, const json& role) {
    size_t n = 0;
    for (const json& entry : inputs) {
        if (entry.is_object() && entry.value("role", json()) == role) {
            ++n;
        }
    }
    return n;
}

}  // namespace

json inputs_json(const std::vector<ObjFileRead>& read, const Options& options) {
    json inputs = json::array();
    for (const ObjFileRead& file : read) {
        inputs.push_back({{"role", file.role},
                          {"file", record_path(file.path, options)},
                          {"bytes", file.bytes},
                          {"sha256", file.sha256}});
    }
    return inputs;
}

json identity_scene(const json& record) {
    if (!record.is_object()) {
        return json();
    }
    json scene = record.value("scene", json());
    if (record.contains("inputs") && record["inputs"].is_array() && scene.is_object() &&
        scene.contains("mesh") && scene["mesh"].is_object()) {
        scene["mesh"].erase("obj_path");
    }
    return scene;
}

std::string inputs_difference(const json& ours, const json& theirs) {
    if (!ours.is_array() || !theirs.is_array()) {
        return ours == theirs ? "" : "a record without the content hashes of its files";
    }
    bool same_roles = ours.size() == theirs.size();
    for (size_t i = 0; i < ours.size() && i < theirs.size(); ++i) {
        const json& a = ours[i];
        const json& b = theirs[i];
        if (!a.is_object() || !b.is_object() ||
            a.value("role", json()) != b.value("role", json())) {
            same_roles = false;  // a different list of files: counted below
            break;
        }
        if (a.value("sha256", json()) != b.value("sha256", json()) ||
            a.value("bytes", json()) != b.value("bytes", json())) {
            const json file = a.value("file", json("?"));
            return "the " + role_words(a) + " " +
                   (file.is_string() ? file.get<std::string>() : json_text(file)) +
                   " has other content (sha256 " + short_hash(a) + ", not " + short_hash(b) + ")";
        }
    }
    if (same_roles) {
        return "";
    }
    for (const char* role : {"obj", "mtl"}) {
        const size_t a = count_role(ours, role), b = count_role(theirs, role);
        if (a != b) {
            const std::string upper = role == std::string("obj") ? "OBJ" : "MTL";
            return std::to_string(a) + " " + upper + " file(s) read, not " + std::to_string(b);
        }
    }
    return "other input files";
}

}  // namespace app
