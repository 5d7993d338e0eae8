// engine/core/param.h — the user inputs an engine error can be about.
//
// The engine does not know how a front end spells its inputs (a flag, a scene-file key, a panel
// control): an error about an input carries one of these, and each front end words it its own way
// (app/cli/input_names.h for the command line and scene files). param_name() is the engine's own
// neutral wording, used in Error::message.
#pragma once

#include <cstddef>
#include <iterator>

namespace engine {

enum class Param {
    kNone,  ///< the error is not about one input
    // The scene (SceneParams), in its order.
    kShading,
    kLighting,      ///< the reflection model (`--lighting`)
    kSpecularTint,  ///< what colours the highlight (`--specular-tint`)
    kMeshKind,
    kObjPath,
    kSphereRings,
    kSphereSegments,
    kTorusRings,
    kTorusSegments,
    kTorusMajor,
    kTorusMinor,
    kTeapotSegments,
    kNormals,
    kCreaseAngle,
    kFit,
    kUpAxis,
    kTranslate,
    kRotateAngle,
    kRotateAxis,
    kScale,
    kAmbient,
    kDiffuse,
    kSpecular,
    kShininess,
    kObjectColor,
    kLightPos,
    kLightColor,
    kLightMoving,
    kLightSpeed,
    kDrawLamp,
    kLampSize,
    kCameraPos,
    kCameraTarget,
    kCameraUp,
    kFov,
    kNear,
    kFar,
    kClearColor,
    kWidth,
    kHeight,
    kImageSize,  ///< width and height together (device limits and memory)
    kSrgb,
    kTwoSided,
    kMaterials,          ///< an OBJ's MTL materials drawn or not (`--materials`)
    kMtlSceneColor,      ///< the object colour replaces every material's Kd
    kMtlSceneSpecular,   ///< the specular strength replaces every material's Ks
    kMtlSceneShininess,  ///< the shininess replaces every material's Ns
    kFps,
    kMistake,  ///< the classic mistake drawn on purpose (`--mistake`)
    /// The overlays (`--wireframe`, `--show-normals`).
    kWireframe,
    kShowNormals,
    kTerms,  ///< the lighting terms drawn (`--terms`)
    // The device.
    kGpu,
    kValidation,
};

/// An input and the engine's own name for it.
struct ParamName {
    Param param;
    const char* name;
};

/// The engine's names of the inputs, in the enum's order: a new Param adds its line here too.
inline constexpr ParamName kParamNames[] = {
    {Param::kNone, "input"},
    {Param::kShading, "shading"},
    {Param::kLighting, "lighting model"},
    {Param::kSpecularTint, "specular tint"},
    {Param::kMeshKind, "mesh"},
    {Param::kObjPath, "OBJ path"},
    {Param::kSphereRings, "sphere rings"},
    {Param::kSphereSegments, "sphere segments"},
    {Param::kTorusRings, "torus rings"},
    {Param::kTorusSegments, "torus segments"},
    {Param::kTorusMajor, "torus major radius"},
    {Param::kTorusMinor, "torus minor radius"},
    {Param::kTeapotSegments, "teapot segments"},
    {Param::kNormals, "normals"},
    {Param::kCreaseAngle, "crease angle"},
    {Param::kFit, "fit"},
    {Param::kUpAxis, "up axis"},
    {Param::kTranslate, "translation"},
    {Param::kRotateAngle, "rotation angle"},
    {Param::kRotateAxis, "rotation axis"},
    {Param::kScale, "scale"},
    {Param::kAmbient, "ambient"},
    {Param::kDiffuse, "diffuse"},
    {Param::kSpecular, "specular"},
    {Param::kShininess, "shininess"},
    {Param::kObjectColor, "object colour"},
    {Param::kLightPos, "light position"},
    {Param::kLightColor, "light colour"},
    {Param::kLightMoving, "moving light"},
    {Param::kLightSpeed, "light speed"},
    {Param::kDrawLamp, "lamp"},
    {Param::kLampSize, "lamp size"},
    {Param::kCameraPos, "camera position"},
    {Param::kCameraTarget, "camera target"},
    {Param::kCameraUp, "camera up"},
    {Param::kFov, "field of view"},
    {Param::kNear, "near plane"},
    {Param::kFar, "far plane"},
    {Param::kClearColor, "clear colour"},
    {Param::kWidth, "width"},
    {Param::kHeight, "height"},
    {Param::kImageSize, "image size"},
    {Param::kSrgb, "sRGB"},
    {Param::kTwoSided, "two-sided lighting"},
    {Param::kMaterials, "OBJ materials"},
    {Param::kMtlSceneColor, "object colour over the OBJ materials"},
    {Param::kMtlSceneSpecular, "specular over the OBJ materials"},
    {Param::kMtlSceneShininess, "shininess over the OBJ materials"},
    {Param::kFps, "fps"},
    {Param::kMistake, "mistake"},
    {Param::kWireframe, "wireframe"},
    {Param::kShowNormals, "normals overlay"},
    {Param::kTerms, "terms"},
    {Param::kGpu, "GPU index"},
    {Param::kValidation, "validation"},
};
static_assert(std::size(kParamNames) == static_cast<std::size_t>(Param::kValidation) + 1,
              "kParamNames: one name for each Param");

/// The input in words, as the engine names it: "shininess", "torus major radius".
const char* param_name(Param param);

}  // namespace engine
