// app/common/text.cpp — the shared text parsers (app/common/text.h).
#include "app/common/text.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace app {
namespace {}  // namespace

std::string one_line(std::string_view text) {
    std::string out;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", unsigned{byte});
            out += escaped;
        } else {
            out += c;
        }
    }
    return out;
}

std::string show(double value) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc{} ? std::string(buffer, end) : std::string("?");
}
std::string show(const glm::dvec3& v) {
    return show(v.x) + "," + show(v.y) + "," + show(v.z);
}
std::string show(int value) {
    return std::to_string(value);
}

std::string lower(std::string_view text) {
    std::string out(text);
    std::ranges::transform(out, out.begin(),
                           [](char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    size_t start = 0;
    for (size_t at = text.find(separator); at != std::string_view::npos;
         at = text.find(separator, start)) {
        parts.push_back(text.substr(start, at - start));
        start = at + 1;
    }
    parts.push_back(text.substr(start));
    return parts;
}

std::string_view strip_plus(std::string_view text) {
    return text.size() > 1 && text[0] == '+' && text[1] != '-' ? text.substr(1) : text;
}

engine::Result<long long> parse_integer(const std::string& flag, std::string_view text,
                                        long long min, long long max) {
    const auto value = parse_number<long long>(flag, text);
    if (value && (*value < min || *value > max)) {
        return engine::invalid_input(flag + ": must be an integer in " + std::to_string(min) +
                                     ".." + std::to_string(max) + ", got " + std::string(text));
    }
    return value;
}

engine::Result<std::vector<double>> parse_list(const std::string& flag, std::string_view text,
                                               size_t count, std::string_view form) {
    const auto parts = split(text, ',');
    if (parts.size() != count) {
        return engine::invalid_input(flag + ": expected " + std::string(form) + ", got '" +
                                     std::string(text) + "'");
    }
    std::vector<double> values;
    for (const std::string_view part : parts) {
        const auto value = parse_number<double>(flag, part);
        if (!value) {  // name the whole list too: "'' is not a number" alone hides where
            return engine::invalid_input(value.error().message + " (in '" + std::string(text) +
                                         "')");
        }
        values.push_back(*value);
    }
    return values;
}

engine::Result<glm::dvec3> parse_vec3(const std::string& flag, const std::string& text) {
    const auto v = parse_list(flag, text, 3, "X,Y,Z (three comma-separated numbers)");
    if (!v) {
        return std::unexpected(v.error());
    }
    return glm::dvec3((*v)[0], (*v)[1], (*v)[2]);
}

}  // namespace app
