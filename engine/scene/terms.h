// engine/scene/terms.h — which terms of the lighting model a frame draws (`--terms`).
//
// The list's names are the one spelling the flag, the scene file, capture.json and the panel use.
// A term left out is compiled out of the object's pipeline (the specialization constants of
// shaders/lighting.glsl) and left out by the CPU reference (phong_terms).
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "engine/core/error.h"

namespace engine {

/// The lighting terms drawn; the ones left out add nothing. Still times the object colour.
struct Terms {
    bool ambient = true;
    bool diffuse = true;
    bool specular = true;

    /// Whether at least one term is drawn (validate() refuses none).
    bool any() const { return ambient || diffuse || specular; }
    bool operator==(const Terms&) const = default;
};

/// The terms' names in the model's order: "ambient", "diffuse", "specular".
inline constexpr std::array<const char*, 3> kTermNames = {"ambient", "diffuse", "specular"};

/// Whether the term named kTermNames[index] is in `terms` (index < 3).
bool has_term(const Terms& terms, size_t index);
/// `terms` with the term named kTermNames[index] set to `on` (index < 3).
void set_term(Terms& terms, size_t index, bool on);

/// The terms drawn, in the model's order, joined by ',': "ambient,specular"; "" for none.
std::string to_string(const Terms& terms);

/// The terms `names` lists: each of ambient, diffuse and specular at most once, at least one.
/// An empty list, an unknown name or a name given twice is an error whose message says which
/// (without the input's own name, which the caller puts in front).
Result<Terms> terms_named(std::span<const std::string_view> names);
/// terms_named() of a comma list ("ambient,diffuse"), as `--terms` spells it.
Result<Terms> parse_terms(std::string_view list);

}  // namespace engine
