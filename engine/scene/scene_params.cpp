// engine/scene/scene_params.cpp — validation of SceneParams, the moving light, and enum names.
//
// validate() is the one gate between user input (flags, scene file, GUI) and the GPU: every
// message names the parameter by its command-line spelling so the user knows what to fix, whichever
// path the value came from.
#include "engine/scene/scene_params.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace engine {
namespace {

// Generated meshes above this per-axis count would need more than 2^24 vertices for no visual gain.
constexpr int kMaxTessellation = 4096;
// sin(angle) below which camera-up counts as parallel to the view direction: lookAt would divide
// by a cross product that is zero or pure rounding noise.
constexpr double kMinUpSine = 1e-9;

std::string format_number(double value) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc{} ? std::string(buffer, end) : std::string("?");
}

std::string format_vec3(const glm::dvec3& v) {
    return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

bool is_finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool is_non_negative(const glm::dvec3& v) {
    return v.x >= 0.0 && v.y >= 0.0 && v.z >= 0.0;
}

/// Runs every check and keeps the first failure, so validate() reads as a list of rules.
class Checker {
  public:
    void require(bool ok, std::string_view flag, std::string_view rule, const std::string& got) {
        if (!ok && !first_) {
            first_ = std::string(flag) + ": " + std::string(rule) + ", got " + got;
        }
    }
    void finite(std::string_view flag, double value) {
        require(std::isfinite(value), flag, "must be a finite number", format_number(value));
    }
    void finite(std::string_view flag, const glm::dvec3& value) {
        require(is_finite(value), flag, "must be three finite numbers", format_vec3(value));
    }
    void non_negative(std::string_view flag, double value) {
        require(std::isfinite(value) && value >= 0.0, flag, "must be a finite number >= 0",
                format_number(value));
    }
    void positive(std::string_view flag, double value) {
        require(std::isfinite(value) && value > 0.0, flag, "must be a finite number > 0",
                format_number(value));
    }
    void colour(std::string_view flag, const glm::dvec3& value) {
        require(is_finite(value) && is_non_negative(value), flag,
                "must be three finite numbers >= 0", format_vec3(value));
    }
    void count(std::string_view flag, int value, int min) {
        require(value >= min && value <= kMaxTessellation, flag,
                "must be an integer in " + std::to_string(min) + ".." +
                    std::to_string(kMaxTessellation),
                std::to_string(value));
    }
    Result<void> result() const {
        if (first_) {
            return fail(Error::Kind::kInvalidInput, *first_);
        }
        return {};
    }

  private:
    std::optional<std::string> first_;
};

void check_mesh(Checker& c, const MeshParams& mesh) {
    c.count("--sphere-rings", mesh.sphere_rings, 2);
    c.count("--sphere-segments", mesh.sphere_segments, 3);
    c.count("--torus-rings", mesh.torus_rings, 3);
    c.count("--torus-segments", mesh.torus_segments, 3);
    const bool radii_ok = std::isfinite(mesh.torus_major) && std::isfinite(mesh.torus_minor) &&
                          mesh.torus_major > 0.0 && mesh.torus_minor > 0.0;
    c.require(radii_ok, "--torus-radii", "major and minor radii must be finite numbers > 0",
              format_number(mesh.torus_major) + "," + format_number(mesh.torus_minor));
    c.require(mesh.kind != MeshKind::kObj || !mesh.obj_path.empty(), "--mesh",
              "an obj mesh needs a file path", "an empty path");
    c.count("--teapot-segments", mesh.teapot_segments, 1);
    c.require(std::isfinite(mesh.crease_angle_deg) && mesh.crease_angle_deg >= 0.0 &&
                  mesh.crease_angle_deg <= 180.0,
              "--crease-angle", "must be a number of degrees in [0, 180]",
              format_number(mesh.crease_angle_deg));
}

void check_transform(Checker& c, const Transform& transform) {
    c.finite("--translate", transform.translate);
    c.finite("--rotate", transform.rotate_deg);
    c.finite("--rotate", transform.rotate_axis);
    c.require(transform.rotate_deg == 0.0 || transform.rotate_axis != glm::dvec3(0.0), "--rotate",
              "the axis must be non-zero", format_vec3(transform.rotate_axis));
    // Zero and negative scales are allowed: the normal matrix is the cofactor, defined for both.
    c.finite("--scale", transform.scale);
}

void check_light(Checker& c, const Light& light) {
    c.finite("--light-pos", light.position);
    c.colour("--light-color", light.color);
    c.finite("--light-speed", light.speed);
    c.positive("--lamp-size", light.lamp_size);
}

// Largest |component|, so the parallel test below neither overflows nor underflows.
double max_abs(const glm::dvec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

void check_camera(Checker& c, const Camera& camera) {
    c.finite("--camera-pos", camera.eye);
    c.finite("--camera-target", camera.target);
    c.finite("--camera-up", camera.up);
    c.require(std::isfinite(camera.fov_deg) && camera.fov_deg > 0.0 && camera.fov_deg < 180.0,
              "--fov", "must be a number of degrees in (0, 180)", format_number(camera.fov_deg));
    c.positive("--near", camera.near_plane);
    c.require(std::isfinite(camera.far_plane) && camera.far_plane > camera.near_plane, "--far",
              "must be a finite number > --near (" + format_number(camera.near_plane) + ")",
              format_number(camera.far_plane));
    if (!is_finite(camera.eye) || !is_finite(camera.target) || !is_finite(camera.up)) {
        return;  // already reported; the geometry below would only add noise
    }
    const glm::dvec3 forward = camera.target - camera.eye;
    c.require(forward != glm::dvec3(0.0), "--camera-target", "must differ from --camera-pos",
              format_vec3(camera.target));
    c.require(is_finite(forward), "--camera-target", "must be a finite distance from --camera-pos",
              format_vec3(camera.target));
    if (forward == glm::dvec3(0.0) || !is_finite(forward)) {
        return;
    }
    const double up_scale = max_abs(camera.up);
    bool up_ok = up_scale > 0.0;
    if (up_ok) {
        const glm::dvec3 f = glm::normalize(forward / max_abs(forward));
        const glm::dvec3 u = glm::normalize(camera.up / up_scale);
        up_ok = glm::length(glm::cross(f, u)) > kMinUpSine;
    }
    c.require(up_ok, "--camera-up", "must be non-zero and not parallel to the view direction",
              format_vec3(camera.up));
}

void check_output(Checker& c, const SceneParams& params) {
    const bool size_ok = params.width >= 1 && params.width <= kMaxImageSide && params.height >= 1 &&
                         params.height <= kMaxImageSide;
    c.require(size_ok, "--size", "width and height must be in 1.." + std::to_string(kMaxImageSide),
              std::to_string(params.width) + "x" + std::to_string(params.height));
    c.colour("--clear-color", params.clear_color);
    c.positive("--fps", params.fps);
}

}  // namespace

Result<void> validate(const SceneParams& params) {
    Checker c;
    c.non_negative("--ambient", params.material.ambient);
    c.non_negative("--diffuse", params.material.diffuse);
    c.non_negative("--specular", params.material.specular);
    c.non_negative("--shininess", params.material.shininess);
    c.colour("--object-color", params.object_color);
    check_mesh(c, params.mesh);
    check_transform(c, params.transform);
    check_light(c, params.light);
    check_camera(c, params.camera);
    check_output(c, params);
    return c.result();
}

glm::dvec3 light_position_at(const Light& light, double t) {
    if (!light.moving) {
        return light.position;
    }
    // The seed's orbit, absolute: it replaces the configured position rather than offsetting it.
    const double s = t * light.speed;
    return {1.0 + 2.0 * std::sin(s), 1.0, 2.0 * std::sin(s / 2.0)};
}

const char* to_string(Shading shading) {
    switch (shading) {
        case Shading::kPhong:
            return "phong";
        case Shading::kGouraud:
            return "gouraud";
    }
    return "unknown";
}

const char* to_string(MeshKind kind) {
    switch (kind) {
        case MeshKind::kCube:
            return "cube";
        case MeshKind::kSphere:
            return "sphere";
        case MeshKind::kTorus:
            return "torus";
        case MeshKind::kPlane:
            return "plane";
        case MeshKind::kObj:
            return "obj";
        case MeshKind::kTeapot:
            return "teapot";
    }
    return "unknown";
}

const char* to_string(NormalsMode mode) {
    switch (mode) {
        case NormalsMode::kFile:
            return "file";
        case NormalsMode::kSmooth:
            return "smooth";
        case NormalsMode::kFlat:
            return "flat";
    }
    return "unknown";
}

}  // namespace engine
