// engine/scene/enum_names.h — one table per scene enumeration: each value with the one name the
// command line, the scene file, capture.json, the panel and the messages all spell it with.
//
// to_string() (engine/scene/scene_params.h, engine/scene/mistake.h) reads these tables; the front
// ends list, parse and offer the choices from them (app/params/scene_param_table.h), so a new
// value is added in one line here.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "engine/scene/scene_params.h"

namespace engine {

/// A value of an enumeration and its name.
template <typename E>
struct EnumName {
    E value;
    const char* name;
};

inline constexpr EnumName<Shading> kShadingNames[] = {
    {Shading::kPhong, "phong"}, {Shading::kGouraud, "gouraud"}, {Shading::kFlat, "flat"}};
inline constexpr EnumName<LightingModel> kLightingModelNames[] = {
    {LightingModel::kPhong, "phong"}, {LightingModel::kBlinnPhong, "blinn-phong"}};
inline constexpr EnumName<SpecularTint> kSpecularTintNames[] = {{SpecularTint::kObject, "object"},
                                                                {SpecularTint::kLight, "light"}};
/// In the order the scene file's "one of ..." lists them: the built-in meshes, then obj.
inline constexpr EnumName<MeshKind> kMeshKindNames[] = {
    {MeshKind::kCube, "cube"},   {MeshKind::kSphere, "sphere"}, {MeshKind::kTorus, "torus"},
    {MeshKind::kPlane, "plane"}, {MeshKind::kTeapot, "teapot"}, {MeshKind::kObj, "obj"}};
inline constexpr EnumName<NormalsMode> kNormalsModeNames[] = {
    {NormalsMode::kFile, "file"}, {NormalsMode::kSmooth, "smooth"}, {NormalsMode::kFlat, "flat"}};
inline constexpr EnumName<UpAxis> kUpAxisNames[] = {{UpAxis::kY, "y"}, {UpAxis::kZ, "z"}};
inline constexpr EnumName<MaterialsMode> kMaterialsModeNames[] = {{MaterialsMode::kFile, "file"},
                                                                  {MaterialsMode::kNone, "none"}};
inline constexpr EnumName<Mistake> kMistakeNames[] = {
    {Mistake::kNone, "none"},
    {Mistake::kModelMatrixNormals, "model-matrix-normals"},
    {Mistake::kNoRenormalize, "no-renormalize"},
    {Mistake::kUnclampedDiffuse, "unclamped-diffuse"},
    {Mistake::kSpecularBehind, "specular-behind"},
    {Mistake::kReflectSign, "reflect-sign"},
    {Mistake::kSpecularAtVertices, "gouraud-specular-only-vertices"},
    {Mistake::kGammaTwice, "gamma-twice"},
    {Mistake::kViewSpaceMix, "view-space-mix"}};
inline constexpr EnumName<NormalsOverlay> kNormalsOverlayNames[] = {
    {NormalsOverlay::kNone, "none"},
    {NormalsOverlay::kVertex, "vertex"},
    {NormalsOverlay::kFace, "face"}};

/// The table of `E`, in the order its choices are listed.
template <typename E>
constexpr std::span<const EnumName<E>> enum_names();
template <>
constexpr std::span<const EnumName<Shading>> enum_names<Shading>() {
    return kShadingNames;
}
template <>
constexpr std::span<const EnumName<LightingModel>> enum_names<LightingModel>() {
    return kLightingModelNames;
}
template <>
constexpr std::span<const EnumName<SpecularTint>> enum_names<SpecularTint>() {
    return kSpecularTintNames;
}
template <>
constexpr std::span<const EnumName<MeshKind>> enum_names<MeshKind>() {
    return kMeshKindNames;
}
template <>
constexpr std::span<const EnumName<NormalsMode>> enum_names<NormalsMode>() {
    return kNormalsModeNames;
}
template <>
constexpr std::span<const EnumName<UpAxis>> enum_names<UpAxis>() {
    return kUpAxisNames;
}
template <>
constexpr std::span<const EnumName<MaterialsMode>> enum_names<MaterialsMode>() {
    return kMaterialsModeNames;
}
template <>
constexpr std::span<const EnumName<Mistake>> enum_names<Mistake>() {
    return kMistakeNames;
}
template <>
constexpr std::span<const EnumName<NormalsOverlay>> enum_names<NormalsOverlay>() {
    return kNormalsOverlayNames;
}

/// The name of `value`; "unknown" for a value outside the table.
template <typename E>
constexpr const char* name_of(E value) {
    for (const EnumName<E>& entry : enum_names<E>()) {
        if (entry.value == value) {
            return entry.name;
        }
    }
    return "unknown";
}

/// The value named `name` (exactly as the table spells it), or nullopt.
template <typename E>
constexpr std::optional<E> value_named(std::string_view name) {
    for (const EnumName<E>& entry : enum_names<E>()) {
        if (name == entry.name) {
            return entry.value;
        }
    }
    return std::nullopt;
}

}  // namespace engine
