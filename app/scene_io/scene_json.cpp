// app/scene_io/scene_json.cpp — writing SceneParams as JSON, key by key from the scene-file table
// (app/scene_io/scene_schema.h) that app/scene_io/scene_file.cpp reads it back with.
#include "app/scene_io/scene_json.h"

#include <string>

#include "app/scene_io/scene_schema.h"

namespace app {

nlohmann::json scene_to_json(const engine::SceneParams& p) {
    nlohmann::json doc = nlohmann::json::object();
    for (const SceneKey& key : scene_keys()) {
        if (!key.write) {
            continue;  // read only ("description")
        }
        nlohmann::json* at = &doc;
        std::string_view rest = key.path;
        for (size_t dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
            at = &(*at)[std::string(rest.substr(0, dot))];
            rest.remove_prefix(dot + 1);
        }
        (*at)[std::string(rest)] = key.write(p);
    }
    return doc;
}

}  // namespace app
