// app/viewer/orbit_camera.cpp — orbit, zoom and pan in double precision.
#include "app/viewer/orbit_camera.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace viewer {

namespace {
constexpr double kRadiansPerPixel = 0.3 * std::numbers::pi / 180.0;
constexpr double kMaxPitch = 89.0 * std::numbers::pi / 180.0;
}  // namespace

OrbitCamera::OrbitCamera(const engine::Camera& start) : start_(start), target_(start.target) {
    const glm::dvec3 offset = start.eye - start.target;
    distance_ = std::max(glm::length(offset), 1e-6);
    yaw_ = std::atan2(offset.x, offset.z);
    pitch_ = std::asin(std::clamp(offset.y / distance_, -1.0, 1.0));
}

void OrbitCamera::orbit(double dx, double dy) {
    yaw_ -= dx * kRadiansPerPixel;
    pitch_ = std::clamp(pitch_ + dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(double steps) {
    distance_ = std::clamp(distance_ * std::pow(0.9, steps), 0.05, 1000.0);
}

void OrbitCamera::pan(double dx, double dy, double viewport_height, double fov_deg) {
    // World units per pixel at the target's depth.
    const double per_pixel = 2.0 * distance_ * std::tan(fov_deg * std::numbers::pi / 360.0) /
                             std::max(viewport_height, 1.0);
    const glm::dvec3 f = forward();
    const glm::dvec3 right = glm::normalize(glm::cross(f, glm::dvec3(0.0, 1.0, 0.0)));
    const glm::dvec3 up = glm::cross(right, f);
    target_ += (-dx * right + dy * up) * per_pixel;
}

glm::dvec3 OrbitCamera::forward() const {
    return -glm::dvec3(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_),
                       std::cos(pitch_) * std::cos(yaw_));
}

engine::Camera OrbitCamera::apply(engine::Camera camera) const {
    camera.target = target_;
    camera.eye = target_ - forward() * distance_;
    return camera;
}

}  // namespace viewer
