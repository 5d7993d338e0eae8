// app/scene_io/obj_lines.cpp — checking OBJ text line by line (app/scene_io/obj_lines.h).
#include "app/scene_io/obj_lines.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>

#include "app/common/json_text.h"
#include "app/common/text.h"

namespace app {
namespace {

using engine::Error;
using engine::Result;

// tinyobjloader ear-clips polygons in time quadratic in their corners (measured: 1000 corners
// 0.015 s, 4000 corners 0.35 s, 16000 corners 4.5 s).
constexpr size_t kMaxFaceCorners = 1024;
// The engine's indices are uint32 and each triangle costs ~100 bytes on the way to the GPU.
constexpr int64_t kMaxTriangles = int64_t{1} << 26;

/// The position of the first byte below 0x20 other than a tab (lines end at "\r" and "\n"
/// before this sees them), or of a DEL (0x7F); nullopt for a clean line.
std::optional<size_t> first_control_byte(std::string_view line) {
    for (size_t i = 0; i < line.size(); ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        if ((c < 0x20 && c != '\t') || c == 0x7F) {
            return i;
        }
    }
    return std::nullopt;
}

/// Calls fn(line_number, words) for each line that is not blank or a comment.
template <typename Fn>
Result<void> for_each_line(std::string_view text, const std::string& name, Fn fn) {
    size_t line_number = 0;
    size_t start = 0;
    while (start < text.size()) {
        // Lines end where tinyobjloader ends them: at "\n", "\r\n" or a lone "\r". (A fuzzer
        // finding: with "\n" only, a face after a lone "\r" reached tinyobjloader unchecked.)
        const size_t end = std::min(text.find_first_of("\r\n", start), text.size());
        const size_t next = text.substr(end).starts_with("\r\n") ? end + 2 : end + 1;
        ++line_number;
        if (end - start > kMaxLineBytes) {
            return engine::invalid_input(name + ":" + std::to_string(line_number) +
                                         ": the line is longer than " +
                                         std::to_string(kMaxLineBytes) + " bytes");
        }
        const std::string_view line = text.substr(start, end - start);
        if (auto control = first_control_byte(line)) {
            // tinyobjloader reads a line as a C string: a NUL would cut it (a line starting with
            // one vanished and a later line took the blame), and other control bytes are not
            // OBJ. Comments too: a control byte means the file is not text.
            char what[64];
            std::snprintf(what, sizeof what, ": a control byte (0x%02X) at column %zu; ",
                          static_cast<unsigned>(static_cast<unsigned char>(line[*control])),
                          *control + 1);
            return engine::invalid_input(name + ":" + std::to_string(line_number) + what +
                                         "an OBJ file is text");
        }
        const std::vector<std::string_view> words = split_words(line);
        start = next;
        if (words.empty() || words[0].starts_with('#')) {
            continue;
        }
        if (auto ok = fn(line_number, words); !ok) {
            return ok;
        }
    }
    return {};
}

/// A coordinate tinyobjloader will store as a finite float; "1e39", "nan" and "1.5x" are not.
bool is_float_number(std::string_view text) {
    if (text.size() > 1 && text[0] == '+') {
        text.remove_prefix(1);
    }
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc{} && end == text.data() + text.size() && std::isfinite(value) &&
           std::abs(value) <= double(std::numeric_limits<float>::max());
}

struct Counts {
    int64_t v = 0;
    int64_t vt = 0;
    int64_t vn = 0;
};

/// Checks the statements that carry geometry; other statements (o, g, s, usemtl, ...) pass.
class LineChecker {
  public:
    LineChecker(const std::string& name, Counts totals) : name_(name), totals_(totals) {}

    Result<void> check(size_t line, const std::vector<std::string_view>& words) {
        line_ = line;
        const std::string_view key = words[0];
        if (key == "v") {
            ++so_far_.v;
            return numbers(words, 3, 7, "a vertex needs 3 finite coordinates ('v X Y Z')");
        }
        if (key == "vn") {
            ++so_far_.vn;
            return numbers(words, 3, 3, "a normal needs 3 finite numbers ('vn X Y Z')");
        }
        if (key == "vt") {
            ++so_far_.vt;
            return numbers(words, 1, 3, "a texture coordinate needs 1 to 3 finite numbers");
        }
        if (key == "f") {
            if (words.size() < 4) {
                return error("a face needs at least 3 corners, got " +
                             std::to_string(words.size() - 1));
            }
            if (words.size() - 1 > kMaxFaceCorners) {
                return error("a face may have at most " + std::to_string(kMaxFaceCorners) +
                             " corners, got " + std::to_string(words.size() - 1));
            }
            triangles_ += static_cast<int64_t>(words.size()) - 3;
            if (triangles_ > kMaxTriangles) {
                return error("the model has more than " + std::to_string(kMaxTriangles) +
                             " triangles");
            }
            for (size_t i = 1; i < words.size(); ++i) {
                if (auto ok = corner(words[i]); !ok) {
                    return ok;
                }
            }
            return {};
        }
        if (key == "s") {
            return smoothing_group(words);
        }
        if (key == "usemtl" || key == "mtllib") {
            return {};  // drawn: the materials (app/scene_io/mtl_file.h)
        }
        note_ignored(key);
        return {};
    }

    /// How many `s` statements the file holds: none means it says nothing about smoothing.
    int64_t smoothing_statements() const { return smoothing_statements_; }

    /// What was not drawn, by keyword, most frequent first.
    ObjIgnored ignored() const {
        ObjIgnored out;
        for (const auto& [keyword, count] : ignored_) {
            out.statements += count;
            out.by_keyword.emplace_back(keyword, count);
        }
        out.statements += ignored_other_;
        std::ranges::stable_sort(out.by_keyword,
                                 [](const auto& a, const auto& b) { return a.second > b.second; });
        return out;
    }

  private:
    // Keywords are counted as written, up to a few distinct ones: a hostile file of random words
    // must not grow the table without bound.
    static constexpr size_t kMaxKeywords = 32;
    static constexpr size_t kMaxKeywordBytes = 24;

    void note_ignored(std::string_view key) {
        const std::string keyword(key.substr(0, kMaxKeywordBytes));
        const auto it = ignored_.find(keyword);
        if (it != ignored_.end()) {
            ++it->second;
        } else if (ignored_.size() < kMaxKeywords) {
            ignored_.emplace(keyword, 1);
        } else {
            ++ignored_other_;
        }
    }

    std::unexpected<Error> error(const std::string& what) const {
        return engine::invalid_input(name_ + ":" + std::to_string(line_) + ": " + what);
    }

    Result<void> numbers(const std::vector<std::string_view>& words, size_t min, size_t max,
                         const char* rule) const {
        const size_t n = words.size() - 1;
        bool ok = n >= min && n <= max;
        for (size_t i = 1; ok && i < words.size(); ++i) {
            ok = is_float_number(words[i]);
        }
        return ok ? Result<void>{} : error(rule);
    }

    /// "s off" or "s N" (0 is off as well): tinyobjloader reads any other word as group 0.
    Result<void> smoothing_group(const std::vector<std::string_view>& words) {
        ++smoothing_statements_;
        constexpr const char* kRule =
            "a smoothing group is 's off' or 's N' with N a whole number from 0 to 2147483647";
        if (words.size() != 2) {
            return error(kRule);
        }
        if (words[1] == "off") {
            return {};
        }
        int64_t group = 0;
        const std::string_view w = words[1];
        const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), group);
        const bool ok = ec == std::errc{} && end == w.data() + w.size() && group >= 0 &&
                        group <= std::numeric_limits<int>::max();
        return ok ? Result<void>{} : error(kRule);
    }

    /// One face corner "v", "v/t", "v//n" or "v/t/n"; indices are 1-based, negative ones count
    /// back from the latest element defined above the face.
    Result<void> corner(std::string_view ref) {
        const size_t slash1 = ref.find('/');
        const size_t slash2 = slash1 == std::string_view::npos ? slash1 : ref.find('/', slash1 + 1);
        const std::string_view v = ref.substr(0, slash1);
        const std::string_view t = slash1 == std::string_view::npos
                                       ? std::string_view{}
                                       : ref.substr(slash1 + 1, slash2 - slash1 - 1);
        const std::string_view n =
            slash2 == std::string_view::npos ? std::string_view{} : ref.substr(slash2 + 1);
        if (slash2 != std::string_view::npos &&
            ref.find('/', slash2 + 1) != std::string_view::npos) {
            return error("bad face corner '" + std::string(ref) +
                         "' (expected v, v/t, v//n or v/t/n)");
        }
        if (auto ok = index(v, ref, so_far_.v, totals_.v, "vertex"); !ok) {
            return ok;
        }
        if (!t.empty()) {
            if (auto ok = index(t, ref, so_far_.vt, totals_.vt, "texture coordinate"); !ok) {
                return ok;
            }
        }
        if (slash2 != std::string_view::npos || !n.empty()) {
            return index(n, ref, so_far_.vn, totals_.vn, "normal");
        }
        return {};
    }

    Result<void> index(std::string_view text, std::string_view ref, int64_t so_far, int64_t total,
                       const char* what) const {
        int64_t i = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
        if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || i == 0) {
            return error("bad face corner '" + std::string(ref) + "': " + what +
                         " index must be a non-zero integer");
        }
        if (i > total || (i < 0 && -i > so_far)) {
            return error(std::string(what) + " index " + std::to_string(i) + " in '" +
                         std::string(ref) + "' is out of range (" +
                         std::to_string(i > 0 ? total : so_far) + " defined" +
                         (i > 0 ? " in the file)" : " above this line)"));
        }
        return {};
    }

    const std::string& name_;
    Counts totals_;
    Counts so_far_;
    int64_t triangles_ = 0;
    size_t line_ = 0;
    std::map<std::string, int64_t> ignored_;
    int64_t ignored_other_ = 0;  // statements of keywords beyond kMaxKeywords
    int64_t smoothing_statements_ = 0;
};

}  // namespace

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    size_t at = 0;
    while (at < line.size()) {
        const size_t start = line.find_first_not_of(" \t\r", at);
        if (start == std::string_view::npos) {
            break;
        }
        const size_t end = std::min(line.find_first_of(" \t\r", start), line.size());
        words.push_back(line.substr(start, end - start));
        at = end;
    }
    return words;
}

Result<void> check_obj_text(std::string_view text, const std::string& name, ObjIgnored* ignored,
                            int64_t* smoothing_statements, size_t* orphan_usemtl) {
    Counts totals;
    size_t first_usemtl = 0;
    bool mtllib = false;
    // An error here (a line too long) is found again, and reported, by the checking pass.
    (void)for_each_line(text, name, [&](size_t line, const std::vector<std::string_view>& words) {
        totals.v += words[0] == "v";
        totals.vt += words[0] == "vt";
        totals.vn += words[0] == "vn";
        mtllib = mtllib || words[0] == "mtllib";
        if (words[0] == "usemtl" && first_usemtl == 0) {
            first_usemtl = line;
        }
        return Result<void>{};
    });
    if (orphan_usemtl != nullptr) {
        *orphan_usemtl = mtllib ? 0 : first_usemtl;
    }
    LineChecker checker(name, totals);
    auto checked =
        for_each_line(text, name, [&](size_t line, const std::vector<std::string_view>& words) {
            return checker.check(line, words);
        });
    if (checked && ignored != nullptr) {
        *ignored = checker.ignored();
    }
    if (checked && smoothing_statements != nullptr) {
        *smoothing_statements = checker.smoothing_statements();
    }
    return checked;
}

std::string describe_ignored(const std::string& name, const ObjIgnored& ignored) {
    std::string line = name + ": ignored " + std::to_string(ignored.statements) +
                       " statement(s) that vkshade does not draw";
    int64_t listed = 0;
    for (size_t i = 0; i < ignored.by_keyword.size(); ++i) {
        const auto& [keyword, count] = ignored.by_keyword[i];
        line += (i == 0 ? ": " : ", ") + utf8_or_escaped(one_line(keyword)) + " " +
                std::to_string(count);
        listed += count;
    }
    if (listed < ignored.statements) {
        line += ", other " + std::to_string(ignored.statements - listed);
    }
    return line;
}

}  // namespace app
