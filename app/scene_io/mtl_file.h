// app/scene_io/mtl_file.h — Wavefront MTL material libraries: the colours vkshade draws an OBJ's
// `usemtl` groups with, strictly checked.
//
// Only what the lighting model has a place for is read: Kd (the object colour), Ks (the specular
// strength: the mean of its three components, so a grey "Ks 0.5 0.5 0.5" is ks 0.5) and Ns (the
// shininess). Textures (map_Kd, bump, ...) are counted, not drawn; other statements (Ka, Ke, Ni,
// d, illum, PBR extensions, ...) are passed over. A bad value is an error naming the file and the
// line, as the OBJ checks do: a malformed number, NaN or infinity, a negative value, a Kd or Ks
// component above 1.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"

namespace app {

/// One `newmtl` block: the values it gave (nullopt: not given, the scene's value is drawn).
struct MtlMaterial {
    std::string name;
    std::optional<glm::dvec3> diffuse;  ///< Kd, each in [0, 1]
    std::optional<double> specular;     ///< mean of Ks, in [0, 1]
    std::optional<double> shininess;    ///< Ns, finite and >= 0
};

struct MtlLibrary {
    std::vector<MtlMaterial> materials;  ///< in file order; a repeated name keeps its first block
    int64_t texture_statements = 0;      ///< map_*, bump, disp, decal, refl, norm: not drawn
};

/// Parses MTL `text`; `name` stands for the file in messages ("m.mtl:7: Kd: ...").
engine::Result<MtlLibrary> parse_mtl(std::string_view text, const std::string& name);

}  // namespace app
