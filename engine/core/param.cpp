// engine/core/param.cpp — the engine's own names of the inputs (engine/core/param.h).
#include "engine/core/param.h"

namespace engine {

const char* param_name(Param param) {
    switch (param) {
        case Param::kNone:
            return "input";
        case Param::kShading:
            return "shading";
        case Param::kMeshKind:
            return "mesh";
        case Param::kObjPath:
            return "OBJ path";
        case Param::kSphereRings:
            return "sphere rings";
        case Param::kSphereSegments:
            return "sphere segments";
        case Param::kTorusRings:
            return "torus rings";
        case Param::kTorusSegments:
            return "torus segments";
        case Param::kTorusMajor:
            return "torus major radius";
        case Param::kTorusMinor:
            return "torus minor radius";
        case Param::kTeapotSegments:
            return "teapot segments";
        case Param::kNormals:
            return "normals";
        case Param::kCreaseAngle:
            return "crease angle";
        case Param::kFit:
            return "fit";
        case Param::kUpAxis:
            return "up axis";
        case Param::kTranslate:
            return "translation";
        case Param::kRotateAngle:
            return "rotation angle";
        case Param::kRotateAxis:
            return "rotation axis";
        case Param::kScale:
            return "scale";
        case Param::kAmbient:
            return "ambient";
        case Param::kDiffuse:
            return "diffuse";
        case Param::kSpecular:
            return "specular";
        case Param::kShininess:
            return "shininess";
        case Param::kObjectColor:
            return "object colour";
        case Param::kLightPos:
            return "light position";
        case Param::kLightColor:
            return "light colour";
        case Param::kLightMoving:
            return "moving light";
        case Param::kLightSpeed:
            return "light speed";
        case Param::kDrawLamp:
            return "lamp";
        case Param::kLampSize:
            return "lamp size";
        case Param::kCameraPos:
            return "camera position";
        case Param::kCameraTarget:
            return "camera target";
        case Param::kCameraUp:
            return "camera up";
        case Param::kFov:
            return "field of view";
        case Param::kNear:
            return "near plane";
        case Param::kFar:
            return "far plane";
        case Param::kClearColor:
            return "clear colour";
        case Param::kWidth:
            return "width";
        case Param::kHeight:
            return "height";
        case Param::kImageSize:
            return "image size";
        case Param::kSrgb:
            return "sRGB";
        case Param::kTwoSided:
            return "two-sided lighting";
        case Param::kMaterials:
            return "OBJ materials";
        case Param::kMtlSceneColor:
            return "object colour over the OBJ materials";
        case Param::kMtlSceneSpecular:
            return "specular over the OBJ materials";
        case Param::kMtlSceneShininess:
            return "shininess over the OBJ materials";
        case Param::kMistake:
            return "mistake";
        case Param::kFps:
            return "fps";
        case Param::kGpu:
            return "GPU index";
        case Param::kValidation:
            return "validation";
    }
    return "input";
}

}  // namespace engine
