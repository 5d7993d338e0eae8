// app/cli/flag_docs.cpp — reading choices and path kinds out of a flag's value name
// (app/cli/flag_docs.h). flag_docs() itself is in app/cli/options.cpp, beside the parser it reads.
#include "app/cli/flag_docs.h"

#include <algorithm>
#include <string_view>

namespace app {
namespace {

std::vector<std::string> split_bars(const std::string& text) {
    std::vector<std::string> parts;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t bar = std::min(text.find('|', start), text.size());
        parts.push_back(text.substr(start, bar - start));
        start = bar + 1;
    }
    return parts;
}

bool is_word(std::string_view text) {
    return !text.empty() && std::ranges::all_of(text, [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
    });
}

}  // namespace

std::vector<std::string> value_choices(const std::string& value_name) {
    if (value_name.find('|') == std::string::npos) {
        return {};
    }
    std::vector<std::string> choices = split_bars(value_name);
    std::erase_if(choices, [](const std::string& c) { return !is_word(c); });
    return choices;
}

PathValue path_value(const std::string& value_name) {
    for (const std::string& part : split_bars(value_name)) {
        if (part == "DIR") {
            return {PathValue::Kind::kDir, ""};
        }
        if (part == "FILE" || part.starts_with("FILE.")) {
            return {PathValue::Kind::kFile, part.size() > 5 ? part.substr(5) : ""};
        }
    }
    return {};
}

}  // namespace app
