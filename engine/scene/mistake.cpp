// engine/scene/mistake.cpp — the mistakes' names (engine/scene/enum_names.h) and descriptions
// (engine/scene/mistake.h).
#include "engine/scene/mistake.h"

#include "engine/scene/enum_names.h"
#include "engine/scene/scene_params.h"

namespace engine {

const char* to_string(Mistake mistake) {
    return name_of(mistake);
}

std::optional<Mistake> mistake_from_name(std::string_view name) {
    return value_named<Mistake>(name);
}

const char* describe(Mistake mistake) {
    switch (mistake) {
        case Mistake::kNone:
            return "the correct lighting model";
        case Mistake::kModelMatrixNormals:
            return "normals transformed by the model matrix instead of the normal matrix (shows "
                   "under a non-uniform --scale of a curved mesh)";
        case Mistake::kNoRenormalize:
            return "Phong: the interpolated normal used without re-normalising it (darker between "
                   "the vertices of a smooth mesh)";
        case Mistake::kUnclampedDiffuse:
            return "diffuse without max(n.l, 0): the unlit side goes below ambient, to black";
        case Mistake::kSpecularBehind:
            return "specular not gated on n.l > 0: highlights leak onto the unlit side";
        case Mistake::kReflectSign:
            return "reflect(l, n) instead of reflect(-l, n): the highlight vanishes or moves";
        case Mistake::kSpecularAtVertices:
            return "Phong: the specular term lit per vertex and interpolated, ambient and diffuse "
                   "per fragment";
        case Mistake::kGammaTwice:
            return "the colour sRGB-encoded in the shader and again by the sRGB target (turns "
                   "sRGB output on)";
        case Mistake::kViewSpaceMix:
            return "lit in view space (position, normal, eye) with the light position left in "
                   "world space";
    }
    return "?";
}

bool srgb_output(const SceneParams& params) {
    return params.srgb || params.mistake == Mistake::kGammaTwice;
}

}  // namespace engine
