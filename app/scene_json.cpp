// app/scene_json.cpp — writing SceneParams as JSON.
#include "app/scene_json.h"

namespace app {

namespace {

nlohmann::json vec3(const glm::dvec3& v) {
    return nlohmann::json::array({v.x, v.y, v.z});
}

}  // namespace

nlohmann::json scene_to_json(const engine::SceneParams& p) {
    using nlohmann::json;
    json mesh = {
        {"kind", engine::to_string(p.mesh.kind)},    {"sphere_rings", p.mesh.sphere_rings},
        {"sphere_segments", p.mesh.sphere_segments}, {"torus_rings", p.mesh.torus_rings},
        {"torus_segments", p.mesh.torus_segments},   {"torus_major", p.mesh.torus_major},
        {"torus_minor", p.mesh.torus_minor},
    };
    if (p.mesh.kind == engine::MeshKind::kObj) {
        mesh["obj_path"] = p.mesh.obj_path;
    }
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
