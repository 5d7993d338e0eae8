// engine/core/param.h — the user inputs an engine error can be about.
//
// The engine does not know how a front end spells its inputs (a flag, a scene-file key, a panel
// control): an error about an input carries one of these, and each front end words it its own way
// (app/cli/input_names.h for the command line and scene files). param_name() is the engine's own
// neutral wording, used in Error::message.
#pragma once

namespace engine {

enum class Param {
    kNone,  ///< the error is not about one input
    // The scene (SceneParams), in its order.
    kShading,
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
    // The device.
    kGpu,
    kValidation,
};

/// The input in words, as the engine names it: "shininess", "torus major radius".
const char* param_name(Param param);

}  // namespace engine
