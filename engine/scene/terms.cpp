// engine/scene/terms.cpp — the lighting terms a frame draws (engine/scene/terms.h).
#include "engine/scene/terms.h"

#include <cassert>
#include <vector>

namespace engine {

bool has_term(const Terms& terms, size_t index) {
    assert(index < kTermNames.size() && "has_term: index out of range");
    return index == 0 ? terms.ambient : index == 1 ? terms.diffuse : terms.specular;
}

void set_term(Terms& terms, size_t index, bool on) {
    assert(index < kTermNames.size() && "set_term: index out of range");
    (index == 0 ? terms.ambient : index == 1 ? terms.diffuse : terms.specular) = on;
}

std::string to_string(const Terms& terms) {
    std::string text;
    for (size_t i = 0; i < kTermNames.size(); ++i) {
        if (has_term(terms, i)) {
            text += (text.empty() ? "" : ",") + std::string(kTermNames[i]);
        }
    }
    return text;
}

Result<Terms> terms_named(std::span<const std::string_view> names) {
    if (names.empty()) {
        return invalid_input("no term given (expected a comma list of ambient, diffuse, specular)");
    }
    Terms terms{false, false, false};
    for (const std::string_view name : names) {
        size_t index = kTermNames.size();
        for (size_t i = 0; i < kTermNames.size(); ++i) {
            if (name == kTermNames[i]) {
                index = i;
            }
        }
        if (index == kTermNames.size()) {
            return invalid_input("unknown term '" + std::string(name) +
                                 "' (expected ambient, diffuse or specular)");
        }
        if (has_term(terms, index)) {
            return invalid_input("term '" + std::string(name) + "' given twice");
        }
        set_term(terms, index, true);
    }
    return terms;
}

Result<Terms> parse_terms(std::string_view list) {
    std::vector<std::string_view> names;
    if (!list.empty()) {
        size_t start = 0;
        while (true) {
            const size_t comma = list.find(',', start);
            names.push_back(
                list.substr(start, comma == std::string_view::npos ? comma : comma - start));
            if (comma == std::string_view::npos) {
                break;
            }
            start = comma + 1;
        }
    }
    return terms_named(names);
}

}  // namespace engine
