// engine/scene/scene_params.cpp — validation of SceneParams, the moving light, and the enums'
// names (read from engine/scene/enum_names.h).
//
// validate() is the one gate between user input (flags, scene file, GUI) and the GPU. Its errors
// name the parameter as an engine::Param with the rule it broke and the bound it crossed; each
// front end words that for its user (a flag, a scene-file key). The bounds (limits:: in the header)
// are what keeps every value the GPU receives finite in float.
#include "engine/scene/scene_params.h"

#include "engine/scene/enum_names.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace engine {
namespace {

// sin(angle) below which camera-up counts as parallel to the view direction: lookAt would divide
// by a cross product that is zero or pure rounding noise.
constexpr double kMinUpSine = 1e-9;

bool is_finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string format_vec3(const glm::dvec3& v) {
    return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

/// "[0, 1e6]", "(0, 1e9]", "[1e-4, 180)": an interval as the rules state it.
std::string interval(double lo, double hi, bool lo_open, bool hi_open) {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
}

/// Runs every check and keeps the first failure, so validate() reads as a list of rules.
class Checker {
  public:
    void require(bool ok, Param param, std::string_view rule, const std::string& got,
                 std::optional<double> limit = std::nullopt) {
        if (!ok && !first_) {
            first_ = fail_input(param, std::string(rule) + ", got " + got, limit).error();
        }
    }
    /// A number in the interval; the bound it crossed is the error's limit.
    void in_range(Param param, double value, double lo, double hi, bool lo_open = false,
                  bool hi_open = false, std::string_view what = "a finite number") {
        const bool above = hi_open ? !(value < hi) : !(value <= hi);
        const bool below = lo_open ? !(value > lo) : !(value >= lo);
        require(!above && !below && std::isfinite(value), param,
                "must be " + std::string(what) + " in " + interval(lo, hi, lo_open, hi_open),
                format_number(value), bound_crossed(value, lo, hi));
    }
    /// Three numbers, each in [lo, hi].
    void in_range(Param param, const glm::dvec3& value, double lo, double hi) {
        double worst = 0.0;  // the component furthest outside, for the limit
        bool ok = true;
        for (int i = 0; i < 3; ++i) {
            const bool inside = value[i] >= lo && value[i] <= hi;
            if (!inside && ok) {
                worst = value[i];
            }
            ok = ok && inside;
        }
        require(ok, param, "must be three finite numbers in " + interval(lo, hi, false, false),
                format_vec3(value), bound_crossed(worst, lo, hi));
    }
    /// A finite number >= lo, with no upper bound.
    void at_least(Param param, double value, double lo) {
        require(std::isfinite(value) && value >= lo, param,
                "must be a finite number >= " + format_number(lo), format_number(value),
                value < lo ? std::optional<double>(lo) : std::nullopt);
    }
    void finite(Param param, double value) {
        require(std::isfinite(value), param, "must be a finite number", format_number(value));
    }
    void finite(Param param, const glm::dvec3& value) {
        require(is_finite(value), param, "must be three finite numbers", format_vec3(value));
    }
    void count(Param param, int value, int min, int max) {
        require(value >= min && value <= max, param,
                "must be an integer in " + std::to_string(min) + ".." + std::to_string(max),
                std::to_string(value),
                value > max ? std::optional<double>(max) : std::optional<double>(min));
    }
    Result<void> result() const {
        if (first_) {
            return std::unexpected(*first_);
        }
        return {};
    }

  private:
    static std::optional<double> bound_crossed(double value, double lo, double hi) {
        if (std::isnan(value)) {
            return std::nullopt;
        }
        return value > hi ? hi : (value < lo ? lo : std::optional<double>{});
    }
    std::optional<Error> first_;
};

void check_mesh(Checker& c, const MeshParams& mesh) {
    c.count(Param::kSphereRings, mesh.sphere_rings, 2, limits::kMaxTessellation);
    c.count(Param::kSphereSegments, mesh.sphere_segments, 3, limits::kMaxTessellation);
    c.count(Param::kTorusRings, mesh.torus_rings, 3, limits::kMaxTessellation);
    c.count(Param::kTorusSegments, mesh.torus_segments, 3, limits::kMaxTessellation);
    c.in_range(Param::kTorusMajor, mesh.torus_major, 0.0, limits::kMaxTorusRadius, true);
    c.in_range(Param::kTorusMinor, mesh.torus_minor, 0.0, limits::kMaxTorusRadius, true);
    c.require(mesh.kind != MeshKind::kObj || !mesh.obj_path.empty(), Param::kObjPath,
              "an obj mesh needs a file path", "an empty path");
    c.count(Param::kTeapotSegments, mesh.teapot_segments, 1, limits::kMaxTeapotSegments);
    c.in_range(Param::kCreaseAngle, mesh.crease_angle_deg, 0.0, 180.0, false, false,
               "a number of degrees");
}

void check_transform(Checker& c, const Transform& transform) {
    c.in_range(Param::kTranslate, transform.translate, -limits::kMaxCoordinate,
               limits::kMaxCoordinate);
    c.finite(Param::kRotateAngle, transform.rotate_deg);
    // Only a direction: model_matrix() normalises it safely whatever its magnitude.
    c.finite(Param::kRotateAxis, transform.rotate_axis);
    c.require(transform.rotate_deg == 0.0 || transform.rotate_axis != glm::dvec3(0.0),
              Param::kRotateAxis, "must be non-zero", format_vec3(transform.rotate_axis));
    // Zero and negative scales are allowed: the normal matrix is the cofactor, defined for both.
    c.in_range(Param::kScale, transform.scale, -limits::kMaxScale, limits::kMaxScale);
}

void check_light(Checker& c, const Light& light) {
    c.in_range(Param::kLightPos, light.position, -limits::kMaxCoordinate, limits::kMaxCoordinate);
    c.in_range(Param::kLightColor, light.color, 0.0, limits::kMaxColor);
    c.in_range(Param::kLightSpeed, light.speed, -limits::kMaxLightSpeed, limits::kMaxLightSpeed);
    c.in_range(Param::kLampSize, light.lamp_size, 0.0, limits::kMaxCoordinate, true);
}

// Largest |component|, so the parallel test below neither overflows nor underflows.
double max_abs(const glm::dvec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

void check_camera_frame(Checker& c, const Camera& camera) {
    const glm::dvec3 forward = camera.target - camera.eye;  // finite: both are bounded
    c.require(forward != glm::dvec3(0.0), Param::kCameraTarget,
              "must differ from the camera position", format_vec3(camera.target));
    if (forward == glm::dvec3(0.0)) {
        return;
    }
    const double up_scale = max_abs(camera.up);
    bool up_ok = up_scale > 0.0;
    if (up_ok) {
        const glm::dvec3 f = glm::normalize(forward / max_abs(forward));
        const glm::dvec3 u = glm::normalize(camera.up / up_scale);
        up_ok = glm::length(glm::cross(f, u)) > kMinUpSine;
    }
    c.require(up_ok, Param::kCameraUp, "must be non-zero and not parallel to the view direction",
              format_vec3(camera.up));
}

void check_camera(Checker& c, const Camera& camera) {
    c.in_range(Param::kCameraPos, camera.eye, -limits::kMaxCoordinate, limits::kMaxCoordinate);
    c.in_range(Param::kCameraTarget, camera.target, -limits::kMaxCoordinate,
               limits::kMaxCoordinate);
    // Only a direction: camera_relative_view() normalises it safely whatever its magnitude.
    c.finite(Param::kCameraUp, camera.up);
    c.in_range(Param::kFov, camera.fov_deg, limits::kMinFovDeg, 180.0, false, true,
               "a number of degrees");
    c.in_range(Param::kNear, camera.near_plane, 0.0, limits::kMaxCoordinate, true);
    const bool near_ok = camera.near_plane > 0.0 && camera.near_plane <= limits::kMaxCoordinate;
    if (near_ok) {  // else already reported; "> near" would only add noise
        c.in_range(Param::kFar, camera.far_plane, camera.near_plane, limits::kMaxCoordinate, true,
                   false, "a finite number (beyond the near plane)");
    }
    const auto inside = [](const glm::dvec3& v) {
        return is_finite(v) && max_abs(v) <= limits::kMaxCoordinate;
    };
    if (inside(camera.eye) && inside(camera.target) && is_finite(camera.up)) {
        check_camera_frame(c, camera);  // the geometry needs valid inputs; else already reported
    }
}

void check_output(Checker& c, const SceneParams& params) {
    const auto side = static_cast<int>(limits::kMaxImageSide);
    c.require(params.width <= limits::kMaxImageSide && params.width >= 1, Param::kWidth,
              "must be an integer in 1.." + std::to_string(side), std::to_string(params.width),
              params.width == 0 ? 1.0 : double(side));
    c.require(params.height <= limits::kMaxImageSide && params.height >= 1, Param::kHeight,
              "must be an integer in 1.." + std::to_string(side), std::to_string(params.height),
              params.height == 0 ? 1.0 : double(side));
    c.in_range(Param::kClearColor, params.clear_color, 0.0, limits::kMaxColor);
    c.at_least(Param::kFps, params.fps, limits::kMinFps);
}

}  // namespace

std::string format_number(double value) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    if (ec != std::errc{}) {
        return "?";
    }
    // "1e+06" -> "1e6", "1e-04" -> "1e-4": the exponent as people write it.
    std::string text(buffer, end);
    const size_t e = text.find('e');
    if (e != std::string::npos) {
        std::string exponent = text.substr(e + 1);
        const bool negative = exponent.starts_with('-');
        exponent.erase(0, exponent.find_first_not_of("+-"));
        exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
        text = text.substr(0, e + 1) + (negative ? "-" : "") + exponent;
    }
    return text;
}

Result<void> validate(const SceneParams& params) {
    Checker c;
    c.in_range(Param::kAmbient, params.material.ambient, 0.0, limits::kMaxStrength);
    c.in_range(Param::kDiffuse, params.material.diffuse, 0.0, limits::kMaxStrength);
    c.in_range(Param::kSpecular, params.material.specular, 0.0, limits::kMaxStrength);
    // No upper bound: the conversion to float carries any finite shininess (draw_constants.h).
    c.at_least(Param::kShininess, params.material.shininess, 0.0);
    c.require(params.terms.any(), Param::kTerms,
              "must name at least one of ambient, diffuse, specular", "none");
    c.in_range(Param::kObjectColor, params.object_color, 0.0, limits::kMaxColor);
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
    return name_of(shading);
}

const char* to_string(LightingModel model) {
    return name_of(model);
}

const char* to_string(SpecularTint tint) {
    return name_of(tint);
}

const char* to_string(MeshKind kind) {
    return name_of(kind);
}

const char* to_string(NormalsMode mode) {
    return name_of(mode);
}

const char* to_string(UpAxis up) {
    return name_of(up);
}

const char* to_string(MaterialsMode mode) {
    return name_of(mode);
}

}  // namespace engine
