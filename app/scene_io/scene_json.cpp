// app/scene_io/scene_json.cpp — writing SceneParams as JSON (app/scene_io/scene_file.cpp reads it
// back).
#include "app/scene_io/scene_json.h"

#include <filesystem>

namespace app {

namespace {

nlohmann::json vec3(const glm::dvec3& v) {
    return nlohmann::json::array({v.x, v.y, v.z});
}

std::string absolute_path(const std::string& path) {
    if (path.empty()) {
        return path;
    }
    std::error_code ec;  // without a current folder the path stays as given
    const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
    return ec ? path : absolute.lexically_normal().string();
}

}  // namespace

nlohmann::json scene_to_json(const engine::SceneParams& p) {
    using nlohmann::json;
    json mesh = {
        {"kind", engine::to_string(p.mesh.kind)},
        {"sphere_rings", p.mesh.sphere_rings},
        {"sphere_segments", p.mesh.sphere_segments},
        {"torus_rings", p.mesh.torus_rings},
        {"torus_segments", p.mesh.torus_segments},
        {"torus_major", p.mesh.torus_major},
        {"torus_minor", p.mesh.torus_minor},
        {"teapot_segments", p.mesh.teapot_segments},
        {"normals", engine::to_string(p.mesh.normals)},
        {"crease_angle_deg", p.mesh.crease_angle_deg},
        {"fit", p.mesh.fit},
    };
    // Absolute, so the file can be read from any folder (a relative path in a scene file is taken
    // relative to that file's folder).
    mesh["obj_path"] = absolute_path(p.mesh.obj_path);
    return json{
        {"shading", engine::to_string(p.shading)},
        {"mesh", mesh},
        {"transform",
         {{"translate", vec3(p.transform.translate)},
          {"rotate_deg", p.transform.rotate_deg},
          {"rotate_axis", vec3(p.transform.rotate_axis)},
          {"scale", vec3(p.transform.scale)}}},
        {"material",
         {{"ambient", p.material.ambient},
          {"diffuse", p.material.diffuse},
          {"specular", p.material.specular},
          {"shininess", p.material.shininess}}},
        {"object_color", vec3(p.object_color)},
        {"light",
         {{"position", vec3(p.light.position)},
          {"color", vec3(p.light.color)},
          {"moving", p.light.moving},
          {"speed", p.light.speed},
          {"draw_lamp", p.light.draw_lamp},
          {"lamp_size", p.light.lamp_size}}},
        {"camera",
         {{"eye", vec3(p.camera.eye)},
          {"target", vec3(p.camera.target)},
          {"up", vec3(p.camera.up)},
          {"fov_deg", p.camera.fov_deg},
          {"near", p.camera.near_plane},
          {"far", p.camera.far_plane}}},
        {"clear_color", vec3(p.clear_color)},
        {"width", p.width},
        {"height", p.height},
        {"srgb", p.srgb},
        {"fps", p.fps},
    };
}

}  // namespace app
