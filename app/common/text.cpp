// app/common/text.cpp — the shared text parsers (app/common/text.h).
#include "app/common/text.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace app {
namespace {

/// The length of the well-formed UTF-8 sequence at text[at] (RFC 3629: no overlong forms, no
/// surrogates, nothing above U+10FFFF), or 0 when the byte there does not start one.
size_t utf8_length(std::string_view text, size_t at) {
    const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[at + i]); };
    const unsigned lead = byte(0);
    size_t length = 0;
    unsigned low = 0x80, high = 0xbf;  // the allowed range of the second byte
    if (lead < 0x80) {
        return 1;
    } else if (lead >= 0xc2 && lead <= 0xdf) {
        length = 2;
    } else if (lead >= 0xe0 && lead <= 0xef) {
        length = 3;
        low = lead == 0xe0 ? 0xa0 : 0x80;
        high = lead == 0xed ? 0x9f : 0xbf;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
        length = 4;
        low = lead == 0xf0 ? 0x90 : 0x80;
        high = lead == 0xf4 ? 0x8f : 0xbf;
    } else {
        return 0;
    }
    if (at + length > text.size() || byte(1) < low || byte(1) > high) {
        return 0;
    }
    for (size_t i = 2; i < length; ++i) {
        if (byte(i) < 0x80 || byte(i) > 0xbf) {
            return 0;
        }
    }
    return length;
}

void append_escaped(std::string& out, unsigned char byte) {
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\x%02x", unsigned{byte});
    out += escaped;
}

}  // namespace

std::string one_line(std::string_view text) {
    std::string out;
    for (size_t at = 0; at < text.size();) {
        const auto byte = static_cast<unsigned char>(text[at]);
        const size_t length = utf8_length(text, at);
        // U+0080..U+009F (C2 80..C2 9F) are the C1 controls: escaped as their bytes.
        const bool c1 =
            length == 2 && byte == 0xc2 && static_cast<unsigned char>(text[at + 1]) < 0xa0;
        if (length == 0 || byte < 0x20 || byte == 0x7f) {
            append_escaped(out, byte);
            ++at;
        } else if (c1) {
            append_escaped(out, byte);
            append_escaped(out, static_cast<unsigned char>(text[at + 1]));
            at += 2;
        } else {
            out.append(text.substr(at, length));
            at += length;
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
