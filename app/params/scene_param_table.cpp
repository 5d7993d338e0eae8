// app/params/scene_param_table.cpp — the scene parameter table (app/params/scene_param_table.h).
//
// One entry per parameter, in --help's order within each group. The ranges in the help texts are
// the engine's constants (engine/scene/scene_params.h limits::), which engine::validate checks.
#include "app/params/scene_param_table.h"

#include <algorithm>
#include <cassert>
#include <string>
#include <type_traits>

#include "app/common/text.h"

namespace app {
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

std::vector<SceneParam> output_params() {
    return {
        // --size WxH sets both (app/cli/flag_table.cpp).
        {.param = P::kWidth,
         .field = field<&S::width>(),
         .group = "Output",
         .flag = "--size",
         .value_name = "WxH",
         .help = "image size in pixels",
         .custom_flag = true,
         .key = "width"},
        {.param = P::kHeight, .field = field<&S::height>(), .key = "height"},
        {.param = P::kClearColor,
         .field = field<&S::clear_color>(),
         .group = "Output",
         .flag = "--clear-color",
         .value_name = "R,G,B",
         .help = "background colour, each 0.." + num(L::kMaxColor),
         .key = "clear_color"},
        {.param = P::kFps,
         .field = field<&S::fps>(),
         .group = "Output",
         .flag = "--fps",
         .value_name = "F",
         .help = "capture time step: frame k is at t = k / F; F >= " + num(L::kMinFps),
         .key = "fps"},
        {.param = P::kSrgb,
         .field = field<&S::srgb>(),
         .group = "Output",
         .flag = "--srgb",
         .help = "gamma-correct output instead of linear values in UNORM",
         .key = "srgb",
         .panel = {W::kCheckbox, "sRGB output", "srgb"}},
    };
}

std::vector<SceneParam> mesh_params() {
    constexpr auto m = &S::mesh;
    return {
        {.param = P::kShading,
         .field = choice<&S::shading>("shading"),
         .group = "Mesh",
         .flag = "--shading",
         .help = "lighting per fragment (phong) or per vertex (gouraud)",
         .key = "shading"},
        // --mesh also takes FILE.obj, which sets the OBJ path (app/cli/flag_table.cpp).
        {.param = P::kMeshKind,
         .field = choice<m, &MeshParams::kind>("mesh"),
         .group = "Mesh",
         .flag = "--mesh",
         .value_name = "cube|sphere|torus|plane|teapot|FILE.obj",
         .help = "the lit object",
         .custom_flag = true,
         .key = "mesh.kind"},
        // Read relative to the scene file's folder, written absolute
        // (app/scene_io/scene_schema.cpp).
        {.param = P::kObjPath, .field = std::monostate{}, .key = "mesh.obj_path"},
        {.param = P::kSphereRings,
         .field = field<m, &MeshParams::sphere_rings>(),
         .group = "Mesh",
         .flag = "--sphere-rings",
         .value_name = "N",
         .help = "sphere latitude bands, 2..4096",
         .key = "mesh.sphere_rings",
         .panel = {W::kSlider, "rings", "", 2, 128}},
        {.param = P::kSphereSegments,
         .field = field<m, &MeshParams::sphere_segments>(),
         .group = "Mesh",
         .flag = "--sphere-segments",
         .value_name = "N",
         .help = "sphere longitude slices, 3..4096",
         .key = "mesh.sphere_segments",
         .panel = {W::kSlider, "segments", "", 3, 256}},
        {.param = P::kTorusRings,
         .field = field<m, &MeshParams::torus_rings>(),
         .group = "Mesh",
         .flag = "--torus-rings",
         .value_name = "N",
         .help = "torus slices around its axis, 3..4096",
         .key = "mesh.torus_rings",
         .panel = {W::kSlider, "rings", "", 3, 256}},
        {.param = P::kTorusSegments,
         .field = field<m, &MeshParams::torus_segments>(),
         .group = "Mesh",
         .flag = "--torus-segments",
         .value_name = "N",
         .help = "torus slices around the tube, 3..4096",
         .key = "mesh.torus_segments",
         .panel = {W::kSlider, "segments", "", 3, 128}},
        // --torus-radii MAJOR,MINOR sets both (app/cli/flag_table.cpp).
        {.param = P::kTorusMajor,
         .field = field<m, &MeshParams::torus_major>(),
         .group = "Mesh",
         .flag = "--torus-radii",
         .value_name = "MAJOR,MINOR",
         .help = "torus centre-to-tube distance and tube radius, each in (0, " +
                 num(L::kMaxTorusRadius) + "]",
         .custom_flag = true,
         .key = "mesh.torus_major"},
        {.param = P::kTorusMinor,
         .field = field<m, &MeshParams::torus_minor>(),
         .key = "mesh.torus_minor"},
        {.param = P::kTeapotSegments,
         .field = field<m, &MeshParams::teapot_segments>(),
         .group = "Mesh",
         .flag = "--teapot-segments",
         .value_name = "N",
         .help = "quads per side of each teapot patch, 1.." + std::to_string(L::kMaxTeapotSegments),
         .key = "mesh.teapot_segments",
         .panel = {W::kSlider, "segments", "", 1, 64}},
        {.param = P::kNormals,
         .field = choice<m, &MeshParams::normals>("normals"),
         .group = "Mesh",
         .flag = "--normals",
         .help = "OBJ normals: file = the file's normals when every corner has one, else its "
                 "smoothing groups (s) when it has any, else smooth; smooth; flat",
         .key = "mesh.normals"},
        {.param = P::kCreaseAngle,
         .field = field<m, &MeshParams::crease_angle_deg>(),
         .group = "Mesh",
         .flag = "--crease-angle",
         .value_name = "DEG",
         .help = "OBJ smooth normals: faces meeting above this angle keep a hard edge; 180 "
                 "smooths all (the plain average)",
         .key = "mesh.crease_angle_deg",
         .panel = {W::kSlider, "crease angle", "obj_crease", 0.0, 180.0, "%.1f deg"}},
        {.param = P::kUpAxis,
         .field = choice<m, &MeshParams::up>("up axis"),
         .group = "Mesh",
         .flag = "--up",
         .help = "OBJ: the model's up axis; z turns a Z-up model so +Z is up on screen (before "
                 "the fit)",
         .key = "mesh.up"},
        {.param = P::kMaterials,
         .field = choice<&S::mtl, &MtlUse::mode>("materials"),
         .group = "Mesh",
         .flag = "--materials",
         .help = "OBJ: file = each usemtl group in its MTL colour (Kd; Ks, Ns where given) unless "
                 "an explicit object colour, specular or shininess flag replaces it (the flag "
                 "wins); none = the whole model in the object colour",
         .key = "mtl.materials"},
        {.param = P::kTwoSided,
         .field = field<&S::two_sided>(),
         .group = "Mesh",
         .flag = "--two-sided",
         .help = "draw back faces too, lit with the flipped normal (default: back faces culled)",
         .key = "two_sided",
         .panel = {W::kCheckbox, "two-sided lighting", "two_sided"}},
        {.param = P::kFit,
         .field = field<m, &MeshParams::fit>(),
         .group = "Mesh",
         .flag = "--no-fit",
         .help = "keep an OBJ model's own position and size (default: centred, largest side 1)",
         .switch_clears = true,
         .key = "mesh.fit"},
    };
}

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

std::vector<SceneParam> make_table() {
    std::vector<SceneParam> table;
    for (auto part : {output_params, mesh_params, material_params, light_params, camera_params}) {
        for (SceneParam& entry : part()) {
            table.push_back(std::move(entry));
        }
    }
    return table;
}

}  // namespace

std::span<const SceneParam> scene_params() {
    static const std::vector<SceneParam> table = make_table();
    return table;
}

const SceneParam& scene_param(engine::Param param) {
    const auto table = scene_params();
    const auto it = std::ranges::find(table, param, &SceneParam::param);
    assert(it != table.end() && "scene_param: a Param without a table entry");
    return *it;
}

const SceneParam* scene_param_of_flag(std::string_view flag) {
    const auto table = scene_params();
    const auto it = std::ranges::find_if(
        table, [&](const SceneParam& entry) { return !flag.empty() && entry.flag == flag; });
    return it == table.end() ? nullptr : &*it;
}

std::string default_text(const SceneParam& entry) {
    const engine::SceneParams defaults;
    return std::visit(
        [&](const auto& get) -> std::string {
            using F = std::remove_cvref_t<decltype(get)>;
            if constexpr (std::is_same_v<F, ChoiceField>) {
                return get.get(defaults);
            } else if constexpr (std::is_same_v<F, FieldOf<double>> ||
                                 std::is_same_v<F, FieldOf<int>> ||
                                 std::is_same_v<F, FieldOf<glm::dvec3>>) {
                return show(get(const_cast<engine::SceneParams&>(defaults)));
            } else {
                return "";  // switches, sizes and the path show no default
            }
        },
        entry.field);
}

std::string value_name(const SceneParam& entry) {
    const auto* choice = std::get_if<ChoiceField>(&entry.field);
    if (*entry.value_name != '\0' || choice == nullptr) {
        return entry.value_name;
    }
    std::string names;
    for (const char* name : choice->names) {
        names += (names.empty() ? "" : "|") + std::string(name);
    }
    return names;
}

std::string expected_names(const ChoiceField& choice) {
    const auto& names = choice.names;
    // Up to five read as a sentence ("file, smooth or flat"); a longer list as a list.
    const bool long_list = names.size() > 5;
    std::string text = long_list ? "one of " : "";
    for (size_t i = 0; i < names.size(); ++i) {
        const bool last = i + 1 == names.size();
        text += std::string(i == 0 ? "" : (last && !long_list ? " or " : ", ")) + names[i];
    }
    return text;
}

}  // namespace app
