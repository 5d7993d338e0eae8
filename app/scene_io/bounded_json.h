// app/scene_io/bounded_json.h — a JSON object parsed with bounded memory: only the top-level values
// the caller wants are built into a document; the rest is checked and thrown away as it streams by.
//
// A scene file is a few hundred bytes, but --scene also takes a capture.json (megabytes of
// per-frame timings beside its "scene") and anything a user or an attacker points it at. Built
// whole, nlohmann's document costs ~30 bytes per byte of a 60 MB file (1.8 GB, 9 s, issue 13);
// here the SAX interface keeps what the scene needs and at most `max_kept_values` values of it.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"

namespace app {

struct JsonBounds {
    int max_depth = 32;                ///< deeper nesting is refused (no recursive walk overflows)
    size_t max_kept_values = 4096;     ///< values in the kept document (a scene has about 60)
    size_t max_top_level_keys = 4096;  ///< keys of the top-level object (a capture.json has ~12)
};

struct BoundedDocument {
    nlohmann::json kept = nlohmann::json::object();  ///< the kept top-level keys and their values
    std::vector<std::string> skipped;                ///< the other top-level keys, in file order
};

/// Parses `text`, which must be one JSON object, keeping the values of the top-level keys `keep`
/// accepts. Refused, as kInvalidInput with a message that does not name the file: text that is
/// not JSON ("not valid JSON: ... at line 4, column 1"), a top level that is not an object ("the
/// top level is an array, not an object"), a key that appears twice in an object that is kept or
/// at the top level ("duplicate key 'material.shininess'"), nesting deeper than max_depth, more
/// kept values or top-level keys than allowed.
engine::Result<BoundedDocument> parse_bounded_json(
    std::string_view text, const std::function<bool(std::string_view key)>& keep,
    const JsonBounds& bounds = {});

}  // namespace app
