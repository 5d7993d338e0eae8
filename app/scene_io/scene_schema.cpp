// app/scene_io/scene_schema.cpp — the scene-file key table (app/scene_io/scene_schema.h).
//
// Each entry is built from the member path of the SceneParams field it stands for, so the read and
// the write of a key touch the same field by construction.
#include "app/scene_io/scene_schema.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace app {
namespace {

namespace fs = std::filesystem;
using engine::Param;
using engine::SceneParams;
using nlohmann::json;
using Problem = std::optional<std::string>;

template <typename... Path>
SceneKey number(std::string_view path, Param param, Path... member) {
    return {path, param,
            [=](const json& v, SceneParams& p, const fs::path&) -> Problem {
                if (!v.is_number()) {
                    return "a number";
                }
                (p.*....*member) = v.get<double>();
                return std::nullopt;
            },
            [=](const SceneParams& p) { return json((p.*....*member)); }};
}

template <typename... Path>
SceneKey integer(std::string_view path, Param param, Path... member) {
    return {path, param,
            [=](const json& v, SceneParams& p, const fs::path&) -> Problem {
                const bool ok = v.is_number_integer() &&
                                v.get<int64_t>() >= std::numeric_limits<int>::min() &&
                                v.get<int64_t>() <= std::numeric_limits<int>::max();
                if (!ok) {
                    return "an integer";
                }
                (p.*....*member) = v.get<int>();
                return std::nullopt;
            },
            [=](const SceneParams& p) { return json((p.*....*member)); }};
}

template <typename... Path>
SceneKey unsigned_integer(std::string_view path, Param param, Path... member) {
    return {path, param,
            [=](const json& v, SceneParams& p, const fs::path&) -> Problem {
                if (!v.is_number_unsigned() ||
                    v.get<uint64_t>() > std::numeric_limits<uint32_t>::max()) {
                    return "an unsigned integer";
                }
                (p.*....*member) = v.get<uint32_t>();
                return std::nullopt;
            },
            [=](const SceneParams& p) { return json((p.*....*member)); }};
}

template <typename... Path>
SceneKey boolean(std::string_view path, Param param, Path... member) {
    return {path, param,
            [=](const json& v, SceneParams& p, const fs::path&) -> Problem {
                if (!v.is_boolean()) {
                    return "true or false";
                }
                (p.*....*member) = v.get<bool>();
                return std::nullopt;
            },
            [=](const SceneParams& p) { return json((p.*....*member)); }};
}

template <typename... Path>
SceneKey vec3(std::string_view path, Param param, Path... member) {
    return {path, param,
            [=](const json& v, SceneParams& p, const fs::path&) -> Problem {
                const bool ok = v.is_array() && v.size() == 3 &&
                                std::ranges::all_of(v, [](const json& c) { return c.is_number(); });
                if (!ok) {
                    return "an array of 3 numbers";
                }
                (p.*....*member) = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
                return std::nullopt;
            },
            [=](const SceneParams& p) {
                const glm::dvec3& value = (p.*....*member);
                return json::array({value.x, value.y, value.z});
            }};
}

/// A string naming one of `values`, spelled as engine::to_string spells it.
template <typename E, typename... Path>
SceneKey choice(std::string_view path, Param param, std::vector<E> values, Path... member) {
    return {path, param,
            [=](const json& v, SceneParams& p, const fs::path&) -> Problem {
                std::string expected;
                for (const E value : values) {
                    if (v.is_string() && v.get<std::string>() == engine::to_string(value)) {
                        (p.*....*member) = value;
                        return std::nullopt;
                    }
                    expected +=
                        (expected.empty() ? "" : ", ") + std::string(engine::to_string(value));
                }
                return "one of " + expected;
            },
            [=](const SceneParams& p) { return json(engine::to_string((p.*....*member))); }};
}

/// Absolute when written, so the file can be read from any folder; a relative path read from a
/// file is taken relative to that file's folder.
SceneKey obj_path() {
    return {"mesh.obj_path", Param::kObjPath,
            [](const json& v, SceneParams& p, const fs::path& folder) -> Problem {
                if (!v.is_string()) {
                    return "a string";
                }
                const fs::path path = v.get<std::string>();
                p.mesh.obj_path = path.empty() || path.is_absolute()
                                      ? path.string()
                                      : (folder / path).lexically_normal().string();
                return std::nullopt;
            },
            [](const SceneParams& p) {
                if (p.mesh.obj_path.empty()) {
                    return json(p.mesh.obj_path);
                }
                std::error_code ec;  // without a current folder the path stays as given
                const fs::path absolute = fs::absolute(p.mesh.obj_path, ec);
                return json(ec ? p.mesh.obj_path : absolute.lexically_normal().string());
            }};
}

/// Free text for people ("what the scene shows"): checked to be a string, not stored.
SceneKey description() {
    return {"description",
            Param::kNone,
            [](const json& v, SceneParams&, const fs::path&) -> Problem {
                return v.is_string() ? Problem{} : Problem{"a string"};
            },
            {}};
}

std::vector<SceneKey> make_keys() {
    using engine::Camera;
    using engine::Light;
    using engine::Material;
    using engine::MeshKind;
    using engine::MeshParams;
    using engine::NormalsMode;
    using engine::Shading;
    using engine::Transform;
    using S = SceneParams;
    const auto m = &S::mesh;
    return {
        description(),
        choice("shading", Param::kShading, std::vector{Shading::kPhong, Shading::kGouraud},
               &S::shading),
        choice("mesh.kind", Param::kMeshKind,
               std::vector{MeshKind::kCube, MeshKind::kSphere, MeshKind::kTorus, MeshKind::kPlane,
                           MeshKind::kTeapot, MeshKind::kObj},
               m, &MeshParams::kind),
        obj_path(),
        integer("mesh.sphere_rings", Param::kSphereRings, m, &MeshParams::sphere_rings),
        integer("mesh.sphere_segments", Param::kSphereSegments, m, &MeshParams::sphere_segments),
        integer("mesh.torus_rings", Param::kTorusRings, m, &MeshParams::torus_rings),
        integer("mesh.torus_segments", Param::kTorusSegments, m, &MeshParams::torus_segments),
        number("mesh.torus_major", Param::kTorusMajor, m, &MeshParams::torus_major),
        number("mesh.torus_minor", Param::kTorusMinor, m, &MeshParams::torus_minor),
        integer("mesh.teapot_segments", Param::kTeapotSegments, m, &MeshParams::teapot_segments),
        choice("mesh.normals", Param::kNormals,
               std::vector{NormalsMode::kFile, NormalsMode::kSmooth, NormalsMode::kFlat}, m,
               &MeshParams::normals),
        number("mesh.crease_angle_deg", Param::kCreaseAngle, m, &MeshParams::crease_angle_deg),
        boolean("mesh.fit", Param::kFit, m, &MeshParams::fit),
        choice("mesh.up", Param::kUpAxis, std::vector{engine::UpAxis::kY, engine::UpAxis::kZ}, m,
               &MeshParams::up),
        vec3("transform.translate", Param::kTranslate, &S::transform, &Transform::translate),
        number("transform.rotate_deg", Param::kRotateAngle, &S::transform, &Transform::rotate_deg),
        vec3("transform.rotate_axis", Param::kRotateAxis, &S::transform, &Transform::rotate_axis),
        vec3("transform.scale", Param::kScale, &S::transform, &Transform::scale),
        number("material.ambient", Param::kAmbient, &S::material, &Material::ambient),
        number("material.diffuse", Param::kDiffuse, &S::material, &Material::diffuse),
        number("material.specular", Param::kSpecular, &S::material, &Material::specular),
        number("material.shininess", Param::kShininess, &S::material, &Material::shininess),
        vec3("object_color", Param::kObjectColor, &S::object_color),
        vec3("light.position", Param::kLightPos, &S::light, &Light::position),
        vec3("light.color", Param::kLightColor, &S::light, &Light::color),
        boolean("light.moving", Param::kLightMoving, &S::light, &Light::moving),
        number("light.speed", Param::kLightSpeed, &S::light, &Light::speed),
        boolean("light.draw_lamp", Param::kDrawLamp, &S::light, &Light::draw_lamp),
        number("light.lamp_size", Param::kLampSize, &S::light, &Light::lamp_size),
        vec3("camera.eye", Param::kCameraPos, &S::camera, &Camera::eye),
        vec3("camera.target", Param::kCameraTarget, &S::camera, &Camera::target),
        vec3("camera.up", Param::kCameraUp, &S::camera, &Camera::up),
        number("camera.fov_deg", Param::kFov, &S::camera, &Camera::fov_deg),
        number("camera.near", Param::kNear, &S::camera, &Camera::near_plane),
        number("camera.far", Param::kFar, &S::camera, &Camera::far_plane),
        vec3("clear_color", Param::kClearColor, &S::clear_color),
        unsigned_integer("width", Param::kWidth, &S::width),
        unsigned_integer("height", Param::kHeight, &S::height),
        boolean("srgb", Param::kSrgb, &S::srgb),
        boolean("two_sided", Param::kTwoSided, &S::two_sided),
        // An OBJ model's MTL materials: drawn or not, and which scene values replace every
        // material's (what --object-color, --specular and --shininess on the command line set).
        choice("mtl.materials", Param::kMaterials,
               std::vector{engine::MaterialsMode::kFile, engine::MaterialsMode::kNone}, &S::mtl,
               &engine::MtlUse::mode),
        boolean("mtl.scene_color", Param::kMtlSceneColor, &S::mtl, &engine::MtlUse::scene_color),
        boolean("mtl.scene_specular", Param::kMtlSceneSpecular, &S::mtl,
                &engine::MtlUse::scene_specular),
        boolean("mtl.scene_shininess", Param::kMtlSceneShininess, &S::mtl,
                &engine::MtlUse::scene_shininess),
        number("fps", Param::kFps, &S::fps),
        choice("mistake", Param::kMistake,
               std::vector(engine::kAllMistakes.begin(), engine::kAllMistakes.end()), &S::mistake),
    };
}

}  // namespace

const std::vector<SceneKey>& scene_keys() {
    static const std::vector<SceneKey> keys = make_keys();
    return keys;
}

const SceneKey* find_scene_key(std::string_view path) {
    const auto& keys = scene_keys();
    const auto it = std::ranges::find_if(keys, [&](const SceneKey& k) { return k.path == path; });
    return it == keys.end() ? nullptr : &*it;
}

bool is_scene_group(std::string_view path) {
    return std::ranges::any_of(scene_keys(), [&](const SceneKey& k) {
        return k.path.size() > path.size() && k.path.starts_with(path) &&
               k.path[path.size()] == '.';
    });
}

std::string scene_key_of(engine::Param param) {
    if (param == Param::kImageSize) {
        return "width and height";
    }
    for (const SceneKey& k : scene_keys()) {
        if (k.param == param && param != Param::kNone) {
            return std::string(k.path);
        }
    }
    return {};
}

}  // namespace app
