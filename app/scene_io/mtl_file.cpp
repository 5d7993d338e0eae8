// app/scene_io/mtl_file.cpp — MTL parsing and checking (app/scene_io/mtl_file.h).
#include "app/scene_io/mtl_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "app/scene_io/obj_lines.h"

namespace app {
namespace {

using engine::Result;

// More materials than any model has; bounds the memory a hostile file can ask for.
constexpr size_t kMaxMaterials = size_t{1} << 16;

bool is_texture_statement(std::string_view keyword) {
    return keyword.starts_with("map_") || keyword == "bump" || keyword == "disp" ||
           keyword == "decal" || keyword == "refl" || keyword == "norm";
}

/// One line's context for messages and number parsing.
struct Line {
    const std::string& file;
    size_t number;
    std::string_view keyword;

    engine::Error error(const std::string& what) const {
        return engine::invalid_input(file + ":" + std::to_string(number) + ": " +
                                     std::string(keyword) + ": " + what)
            .error();
    }

    /// A finite number >= 0 and <= `most`.
    Result<double> number_at(std::string_view text, double most) const {
        std::string_view digits = text;
        if (digits.size() > 1 && digits[0] == '+') {
            digits.remove_prefix(1);
        }
        double value = 0.0;
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        const std::string got = ", got '" + std::string(text.substr(0, 40)) + "'";
        if (ec != std::errc{} || end != digits.data() + digits.size() || !std::isfinite(value)) {
            return std::unexpected(error("must be a finite number" + got));
        }
        if (value < 0.0 || value > most) {
            char range[64];
            std::snprintf(range, sizeof range, "must be in [0, %g]", most);
            return std::unexpected(error(range + got));
        }
        return value;
    }

    /// "K r [g b]": one value is grey (g = b = r); each component in [0, 1].
    Result<std::optional<glm::dvec3>> color(const std::vector<std::string_view>& words) const {
        if (words.size() > 1 && (words[1] == "spectral" || words[1] == "xyz")) {
            return std::optional<glm::dvec3>();  // other colour spaces: passed over
        }
        if (words.size() != 2 && words.size() != 4) {
            return std::unexpected(
                error("expects 1 or 3 numbers (r [g b]), got " + std::to_string(words.size() - 1)));
        }
        glm::dvec3 c(0.0);
        for (int i = 0; i < 3; ++i) {
            const size_t at = words.size() == 2 ? 1 : size_t(i) + 1;
            auto value = number_at(words[at], 1.0);
            if (!value) {
                return std::unexpected(value.error());
            }
            c[i] = *value;
        }
        return std::optional<glm::dvec3>(c);
    }
};

/// Checks that one line is text an MTL reader can take: not too long, no control bytes.
Result<void> check_line(std::string_view line, const std::string& at) {
    if (line.size() > kMaxLineBytes) {
        return engine::invalid_input(at + "the line is longer than " +
                                     std::to_string(kMaxLineBytes) + " bytes");
    }
    if (std::ranges::any_of(line, [](char c) {
            const auto u = static_cast<unsigned char>(c);
            return (u < 0x20 && u != '\t') || u == 0x7F;
        })) {
        return engine::invalid_input(at + "a control byte; an MTL file is text");
    }
    return {};
}

/// The library being read and the `newmtl` block its statements go to.
class MtlStatements {
  public:
    /// One statement (a line's words, not empty, not a comment).
    Result<void> statement(const Line& here, const std::vector<std::string_view>& words) {
        if (words[0] == "newmtl") {
            return newmtl(here, words);
        }
        if (is_texture_statement(words[0])) {
            ++library_.texture_statements;
            return {};
        }
        const bool read = words[0] == "Kd" || words[0] == "Ks" || words[0] == "Ns";
        if (!read) {
            return {};  // Ka, Ke, Ni, d, Tr, illum, Pr, ...: no place in the lighting model
        }
        if (current_index_ == kNone) {
            return std::unexpected(here.error("comes before any newmtl"));
        }
        MtlMaterial& current =
            current_index_ == kRepeated ? repeated_ : library_.materials[current_index_];
        return words[0] == "Ns" ? shininess(here, words, current) : color(here, words, current);
    }

    MtlLibrary take() { return std::move(library_); }

  private:
    // The block being read: an index into library_.materials (not a pointer: they move as the
    // vector grows), or `kRepeated` for a name seen before (read and checked, not kept).
    static constexpr size_t kNone = SIZE_MAX;
    static constexpr size_t kRepeated = SIZE_MAX - 1;

    Result<void> newmtl(const Line& here, const std::vector<std::string_view>& words) {
        if (words.size() < 2) {
            return std::unexpected(here.error("needs a material name"));
        }
        const std::string material(words[1]);
        const bool seen = std::ranges::any_of(
            library_.materials, [&](const MtlMaterial& m) { return m.name == material; });
        if (seen) {
            repeated_ = MtlMaterial{material, {}, {}, {}};
            current_index_ = kRepeated;
            return {};
        }
        if (library_.materials.size() >= kMaxMaterials) {
            return std::unexpected(
                here.error("more than " + std::to_string(kMaxMaterials) + " materials"));
        }
        current_index_ = library_.materials.size();
        library_.materials.push_back(MtlMaterial{material, {}, {}, {}});
        return {};
    }

    static Result<void> shininess(const Line& here, const std::vector<std::string_view>& words,
                                  MtlMaterial& current) {
        if (words.size() != 2) {
            return std::unexpected(
                here.error("expects 1 number, got " + std::to_string(words.size() - 1)));
        }
        auto value = here.number_at(words[1], 1e30);
        if (!value) {
            return std::unexpected(value.error());
        }
        current.shininess = *value;
        return {};
    }

    /// Kd or Ks.
    static Result<void> color(const Line& here, const std::vector<std::string_view>& words,
                              MtlMaterial& current) {
        auto value = here.color(words);
        if (!value) {
            return std::unexpected(value.error());
        }
        if (words[0] == "Kd") {
            current.diffuse = *value;
        } else if (value->has_value()) {
            const glm::dvec3 ks = **value;
            current.specular = (ks.x + ks.y + ks.z) / 3.0;
        }
        return {};
    }

    MtlLibrary library_;
    size_t current_index_ = kNone;
    MtlMaterial repeated_;
};

}  // namespace

Result<MtlLibrary> parse_mtl(std::string_view text, const std::string& name) {
    MtlStatements reader;
    size_t line_number = 0;
    size_t start = 0;
    while (start < text.size()) {
        const size_t end = std::min(text.find_first_of("\r\n", start), text.size());
        const size_t next = text.substr(end).starts_with("\r\n") ? end + 2 : end + 1;
        ++line_number;
        const std::string_view line = text.substr(start, end - start);
        start = next;
        if (auto checked = check_line(line, name + ":" + std::to_string(line_number) + ": ");
            !checked) {
            return std::unexpected(checked.error());
        }
        const std::vector<std::string_view> words = split_words(line);
        if (words.empty() || words[0].starts_with('#')) {
            continue;
        }
        if (auto read = reader.statement(Line{name, line_number, words[0]}, words); !read) {
            return std::unexpected(read.error());
        }
    }
    return reader.take();
}

}  // namespace app
