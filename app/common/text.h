// app/common/text.h — the text parsers every front end shares: numbers, lists and vectors from flag
// or file text, and messages that stay one line.
//
// Each parser reads the whole text or refuses it with a kInvalidInput error whose message names
// `flag` (a flag, or a file key): "--shininess: 'x' is not a number". Nothing here prints or exits.
#pragma once

#include <glm/vec3.hpp>

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/core/error.h"

namespace app {

/// `text` with control characters (a newline in a flag value or a file name; C1 controls too) and
/// bytes that are not UTF-8 written as "\xNN", so an error that quotes the user's text stays one
/// line and sends the terminal nothing it would interpret.
std::string one_line(std::string_view text);

/// The shortest text that reads back as `value` ("0.1", "1e+300"); "?" if it cannot be written.
std::string show(double value);
/// "X,Y,Z", each as show(double).
std::string show(const glm::dvec3& v);
std::string show(int value);

/// `text` lower-cased (ASCII).
std::string lower(std::string_view text);

/// `text` cut at every `separator`; "a,,b" gives three parts, "" gives one empty part.
std::vector<std::string_view> split(std::string_view text, char separator);

/// `text` without one leading '+' ("+1" means 1; from_chars alone refuses it).
std::string_view strip_plus(std::string_view text);

/// Reads the whole of `text` as a T; "1.5x", "", "nan", "inf" and "1e999" are refused.
template <typename T>
engine::Result<T> parse_number(const std::string& flag, std::string_view text) {
    const std::string_view digits = strip_plus(text);
    T value{};
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const bool whole = !digits.empty() && end == digits.data() + digits.size();
    if (ec == std::errc::invalid_argument || !whole) {
        const char* kind = std::is_integral_v<T> ? "an integer" : "a number";
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            flag + ": '" + std::string(text) + "' is not " + kind);
    }
    bool finite = ec == std::errc{};
    if constexpr (std::is_floating_point_v<T>) {
        finite = finite && std::isfinite(value);  // from_chars reads "nan" and "inf"
    }
    if (!finite) {
        const char* why = std::is_integral_v<T> ? "' is out of range" : "' is not a finite number";
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            flag + ": '" + std::string(text) + why);
    }
    return value;
}

/// An integer in [min, max]; the error gives the range.
engine::Result<long long> parse_integer(const std::string& flag, std::string_view text,
                                        long long min, long long max);

/// Exactly `count` comma-separated numbers; `form` ("X,Y,Z") is what the error says was expected.
engine::Result<std::vector<double>> parse_list(const std::string& flag, std::string_view text,
                                               size_t count, std::string_view form);

/// Parses "X,Y,Z" into three finite doubles; the error names `flag`.
engine::Result<glm::dvec3> parse_vec3(const std::string& flag, const std::string& text);

}  // namespace app
