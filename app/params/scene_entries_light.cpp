// app/params/scene_entries_light.cpp — the scene parameter table's entries of the material, the
// light and the camera (app/params/scene_param_entries.h). The ranges in the help texts are the
// engine's constants (engine/scene/scene_params.h limits::), which engine::validate checks.
#include <string>

#include "app/params/scene_param_entries.h"

namespace app::entries {
namespace {

using P = engine::Param;
using W = PanelControl::Widget;
using engine::Camera;
using engine::Light;
using engine::Material;
using engine::MeshParams;
using engine::MtlUse;
using engine::Transform;
using S = engine::SceneParams;
namespace L = engine::limits;

/// A bound as the engine's messages write it ("1e6").
std::string num(double value) {
    return engine::format_number(value);
}

}  // namespace

std::vector<SceneParam> material_params() {
    constexpr auto mat = &S::material;
    const std::string strength = ", 0.." + num(L::kMaxStrength);
    return {
        {.param = P::kAmbient,
         .field = field<mat, &Material::ambient>(),
         .group = "Material",
         .flag = "--ambient",
         .value_name = "K",
         .help = "ambient strength ka" + strength,
         .key = "material.ambient",
         .panel = {W::kSlider, "ambient", "ambient", 0.0, 1.0, "%.3f"},
         .symbol = "k_a"},
        {.param = P::kDiffuse,
         .field = field<mat, &Material::diffuse>(),
         .group = "Material",
         .flag = "--diffuse",
         .value_name = "K",
         .help = "diffuse strength kd" + strength,
         .key = "material.diffuse",
         .panel = {W::kSlider, "diffuse", "diffuse", 0.0, 1.0, "%.3f"},
         .symbol = "k_d"},
        {.param = P::kSpecular,
         .field = field<mat, &Material::specular>(),
         .group = "Material",
         .flag = "--specular",
         .value_name = "K",
         .help = "specular strength ks" + strength,
         .key = "material.specular",
         .panel = {W::kSlider, "specular", "specular", 0.0, 1.0, "%.3f"},
         .symbol = "k_s"},
        // Logarithmic: 1..1024 spans three decades evenly.
        {.param = P::kShininess,
         .field = field<mat, &Material::shininess>(),
         .group = "Material",
         .flag = "--shininess",
         .value_name = "N",
         .help = "specular exponent, >= 0 (0 is a flat lobe)",
         .key = "material.shininess",
         .panel = {W::kLogSlider, "shininess", "shininess", 1.0, 1024.0, "%.1f", "", true},
         .symbol = "n"},
        {.param = P::kObjectColor,
         .field = field<&S::object_color>(),
         .group = "Material",
         .flag = "--object-color",
         .value_name = "R,G,B",
         .help = "object colour, each 0.." + num(L::kMaxColor),
         .key = "object_color"},
        {.param = P::kMistake,
         .field = choice<&S::mistake>("mistake"),
         .group = "Material",
         .flag = "--mistake",
         .help = "draw one classic student mistake on purpose (docs/compare.md shows each)",
         .key = "mistake"},
        // Whether the scene's value replaces every OBJ material's: set by that value's own flag
        // (app/cli/options.cpp), by the panel's control, or by these keys.
        {.param = P::kMtlSceneColor,
         .field = field<&S::mtl, &MtlUse::scene_color>(),
         .key = "mtl.scene_color"},
        {.param = P::kMtlSceneSpecular,
         .field = field<&S::mtl, &MtlUse::scene_specular>(),
         .key = "mtl.scene_specular"},
        {.param = P::kMtlSceneShininess,
         .field = field<&S::mtl, &MtlUse::scene_shininess>(),
         .key = "mtl.scene_shininess"},
    };
}

std::vector<SceneParam> light_params() {
    constexpr auto l = &S::light;
    return {
        {.param = P::kLightPos,
         .field = field<l, &Light::position>(),
         .group = "Light",
         .flag = "--light-pos",
         .value_name = "X,Y,Z",
         .help = "light position, each |X| <= " + num(L::kMaxCoordinate) +
                 " (unused with --move-light)",
         .key = "light.position"},
        {.param = P::kLightColor,
         .field = field<l, &Light::color>(),
         .group = "Light",
         .flag = "--light-color",
         .value_name = "R,G,B",
         .help = "light colour, each 0.." + num(L::kMaxColor) + " (above 1 is HDR)",
         .key = "light.color"},
        {.param = P::kLightSpeed,
         .field = field<l, &Light::speed>(),
         .group = "Light",
         .flag = "--light-speed",
         .value_name = "S",
         .help = "multiplies t in the --move-light orbit, |S| <= " + num(L::kMaxLightSpeed),
         .key = "light.speed",
         .panel = {W::kSlider, "speed", "speed", 0.0, 5.0, "%.2f"}},
        {.param = P::kLampSize,
         .field = field<l, &Light::lamp_size>(),
         .group = "Light",
         .flag = "--lamp-size",
         .value_name = "S",
         .help = "side of the lamp cube drawn at the light, in (0, " + num(L::kMaxCoordinate) + "]",
         .key = "light.lamp_size",
         .panel = {W::kLogSlider, "##lamp_size", "lamp_size", 0.01, 1.0, "size %.2f", "size 0.20"}},
        {.param = P::kLightMoving,
         .field = field<l, &Light::moving>(),
         .group = "Light",
         .flag = "--move-light",
         .help = "orbit the light: x = 1 + 2 sin(t), y = 1, z = 2 sin(t/2)",
         .key = "light.moving",
         .panel = {W::kCheckbox, "moving light (Space)", "moving"}},
        {.param = P::kDrawLamp,
         .field = field<l, &Light::draw_lamp>(),
         .group = "Light",
         .flag = "--no-lamp",
         .help = "do not draw the lamp cube",
         .switch_clears = true,
         .key = "light.draw_lamp",
         .panel = {W::kCheckbox, "lamp", "lamp"}},
    };
}

std::vector<SceneParam> camera_params() {
    constexpr auto c = &S::camera;
    constexpr auto t = &S::transform;
    const std::string coordinate = ", each |X| <= " + num(L::kMaxCoordinate);
    return {
        {.param = P::kCameraPos,
         .field = field<c, &Camera::eye>(),
         .group = "Camera and transform",
         .flag = "--camera-pos",
         .value_name = "X,Y,Z",
         .help = "eye position" + coordinate,
         .key = "camera.eye"},
        {.param = P::kCameraTarget,
         .field = field<c, &Camera::target>(),
         .group = "Camera and transform",
         .flag = "--camera-target",
         .value_name = "X,Y,Z",
         .help = "point looked at" + coordinate,
         .key = "camera.target"},
        {.param = P::kCameraUp,
         .field = field<c, &Camera::up>(),
         .group = "Camera and transform",
         .flag = "--camera-up",
         .value_name = "X,Y,Z",
         .help = "up direction",
         .key = "camera.up"},
        {.param = P::kFov,
         .field = field<c, &Camera::fov_deg>(),
         .group = "Camera and transform",
         .flag = "--fov",
         .value_name = "DEG",
         .help = "vertical field of view, in [" + num(L::kMinFovDeg) + ", 180)",
         .key = "camera.fov_deg",
         .panel = {W::kSlider, "fov", "fov", 1.0, 179.0, "%.1f deg"}},
        {.param = P::kNear,
         .field = field<c, &Camera::near_plane>(),
         .group = "Camera and transform",
         .flag = "--near",
         .value_name = "D",
         .help = "near plane distance, in (0, " + num(L::kMaxCoordinate) + "]",
         .key = "camera.near"},
        {.param = P::kFar,
         .field = field<c, &Camera::far_plane>(),
         .group = "Camera and transform",
         .flag = "--far",
         .value_name = "D",
         .help = "far plane distance, in (--near, " + num(L::kMaxCoordinate) + "]",
         .key = "camera.far"},
        {.param = P::kTranslate,
         .field = field<t, &Transform::translate>(),
         .group = "Camera and transform",
         .flag = "--translate",
         .value_name = "X,Y,Z",
         .help = "object translation T (model = T*R*S)" + coordinate,
         .key = "transform.translate"},
        // --rotate DEG:X,Y,Z sets the angle and the axis (app/cli/flag_table.cpp).
        {.param = P::kRotateAngle,
         .field = field<t, &Transform::rotate_deg>(),
         .group = "Camera and transform",
         .flag = "--rotate",
         .value_name = "DEG:X,Y,Z",
         .help = "object rotation R: DEG degrees about axis X,Y,Z",
         .custom_flag = true,
         .key = "transform.rotate_deg",
         .panel = {W::kSlider, "rotate", "rotate", -180.0, 180.0, "%.1f deg"}},
        {.param = P::kRotateAxis,
         .field = field<t, &Transform::rotate_axis>(),
         .key = "transform.rotate_axis"},
        // --scale S is S,S,S (app/cli/flag_table.cpp).
        {.param = P::kScale,
         .field = field<t, &Transform::scale>(),
         .group = "Camera and transform",
         .flag = "--scale",
         .value_name = "X,Y,Z|S",
         .help = "object scale S, each |S| <= " + num(L::kMaxScale) + "; zero and negative allowed",
         .custom_flag = true,
         .key = "transform.scale"},
    };
}

}  // namespace app::entries
