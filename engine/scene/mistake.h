// engine/scene/mistake.h — the classic student mistakes `--mistake NAME` renders on purpose.
//
// Each is one error a student typically makes in a Phong/Gouraud homework, drawn by the GPU
// shaders (shaders/mistakes.glsl: one specialization constant, so a correct pipeline compiles every
// mistake branch away) and by the CPU reference (engine/scene/lighting.cpp), so `compare
// --diagnose` can name the one that explains an image. docs/compare.md shows what each looks like.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace engine {

struct SceneParams;

/// The values are the shaders' kMistake specialization constant (shaders/mistakes.glsl).
enum class Mistake : int {
    kNone = 0,
    kModelMatrixNormals = 1,  ///< normals transformed by the model matrix, not the normal matrix
    kNoRenormalize = 2,       ///< Phong: the interpolated normal used as it is, not re-normalised
    kUnclampedDiffuse = 3,    ///< n·l used without max(n·l, 0)
    kSpecularBehind = 4,      ///< specular not gated on n·l > 0
    kReflectSign = 5,         ///< reflect(l, n) instead of reflect(-l, n)
    kSpecularAtVertices = 6,  ///< Phong: the specular term per vertex, interpolated
    kGammaTwice = 7,          ///< the colour sRGB-encoded in the shader and by the sRGB target
    kViewSpaceMix = 8,        ///< lit in view space with the light position left in world space
};

/// Every mistake, kNone first, in the order of the enum (and of --help, the panel and diagnose).
inline constexpr std::array<Mistake, 9> kAllMistakes{Mistake::kNone,
                                                     Mistake::kModelMatrixNormals,
                                                     Mistake::kNoRenormalize,
                                                     Mistake::kUnclampedDiffuse,
                                                     Mistake::kSpecularBehind,
                                                     Mistake::kReflectSign,
                                                     Mistake::kSpecularAtVertices,
                                                     Mistake::kGammaTwice,
                                                     Mistake::kViewSpaceMix};

/// The command-line and scene-file name: "none", "model-matrix-normals", ...
const char* to_string(Mistake mistake);
/// The mistake named `name` (as to_string spells it), or nullopt.
std::optional<Mistake> mistake_from_name(std::string_view name);
/// One line saying what the mistake does, for --help, the panel's tooltip and the docs.
const char* describe(Mistake mistake);

/// Whether frames are written sRGB-encoded: --srgb, or the gamma-twice mistake, whose student
/// enabled an sRGB target (which encodes) and encoded in the shader as well.
bool srgb_output(const SceneParams& params);

}  // namespace engine
