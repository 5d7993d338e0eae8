// app/common/json_text.h — JSON to text without exceptions, and strings made safe to store in JSON.
//
// nlohmann's dump() throws type_error 316 on a string that is not valid UTF-8, and a path on Linux
// is any bytes: a mesh path like "caf\xe9.obj" used to abort the process at the end of a capture.
// Every JSON document vkshade writes goes through json_text; strings that must be kept exactly (a
// mesh path, which replays the scene) are checked with is_utf8 where they enter and refused
// otherwise; strings that only inform (a command line, a message) go in through utf8_or_escaped.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace app {

/// value.dump(indent) that never throws: a byte sequence that is not UTF-8 (which the inputs above
/// keep out) would be written as U+FFFD rather than abort the process.
std::string json_text(const nlohmann::json& value, int indent = -1);

/// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points > U+10FFFF).
bool is_utf8(std::string_view text);

/// `text` with each byte that is not part of well-formed UTF-8 written as "\xNN".
std::string utf8_or_escaped(std::string_view text);

}  // namespace app
