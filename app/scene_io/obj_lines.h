// app/scene_io/obj_lines.h — the line-by-line check of OBJ text before tinyobjloader reads it.
//
// tinyobjloader reads a bad number as 0, skips bad faces silently and reads each line as a C
// string: here every line is checked first, and a malformed statement, an index out of range, a
// NaN or infinite coordinate or a control byte is an error naming the file and the line. What the
// file holds that vkshade does not draw is counted.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/error.h"

namespace app {

/// The statements a model holds that vkshade does not draw (o, g, l, p,
/// free-form geometry, and words that are not OBJ at all): passed over, and counted for --verbose.
struct ObjIgnored {
    int64_t statements = 0;
    std::vector<std::pair<std::string, int64_t>> by_keyword;  ///< most frequent first, at most 32
};

/// Checks every line of `text` (`name` is the file, for messages); fills `ignored` and the number
/// of smoothing-group (`s`) statements when given. An `s` statement must be `s off` or `s N`.
/// `orphan_usemtl`, when given, gets the line of the first `usemtl` of a file that names no
/// `mtllib` (whose materials therefore cannot be found), else 0.
engine::Result<void> check_obj_text(std::string_view text, const std::string& name,
                                    ObjIgnored* ignored = nullptr,
                                    int64_t* smoothing_statements = nullptr,
                                    size_t* orphan_usemtl = nullptr);

/// The words of one line of an OBJ or MTL file: split at spaces, tabs and carriage returns.
std::vector<std::string_view> split_words(std::string_view line);

/// The longest line either loader reads: lines are split into words before they are checked, so
/// 1 MiB bounds that to a few MiB.
inline constexpr size_t kMaxLineBytes = size_t{1} << 20;

/// "m.obj: ignored 12 statement(s) that vkshade does not draw: usemtl 10, xyz 2".
std::string describe_ignored(const std::string& name, const ObjIgnored& ignored);

}  // namespace app
