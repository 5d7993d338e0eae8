// app/viewer/view_framing.cpp — first views of the built-in meshes, framing a model.
#include "app/viewer/view_framing.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include "engine/scene/transform.h"

namespace viewer {

engine::Camera first_view(engine::MeshKind kind, const engine::Camera& start) {
    if (kind != engine::MeshKind::kTorus && kind != engine::MeshKind::kPlane) {
        return start;
    }
    const glm::dvec3 offset = start.eye - start.target;
    const double distance = glm::length(offset);
    const glm::dvec3 up = glm::normalize(start.up);
    const glm::dvec3 level = offset - glm::dot(offset, up) * up;  // the offset's horizontal part
    if (!(distance > 0.0) || glm::length(level) < 1e-9 * distance) {
        return start;  // already looking straight down or up
    }
    const double pitch = glm::radians(kFlatMeshPitchDeg);
    engine::Camera view = start;
    view.eye =
        start.target + distance * (std::cos(pitch) * glm::normalize(level) + std::sin(pitch) * up);
    return view;
}

engine::Camera frame_bounds(const engine::Camera& camera, const engine::MeshBounds& bounds,
                            const engine::Transform& transform, double aspect) {
    const glm::dmat4 model = engine::model_matrix(transform);
    glm::dvec3 lo(0.0), hi(0.0);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? bounds.max.x : bounds.min.x,
                           (corner & 2) ? bounds.max.y : bounds.min.y,
                           (corner & 4) ? bounds.max.z : bounds.min.z);
        const glm::dvec3 world = glm::dvec3(model * glm::dvec4(p, 1.0));
        lo = corner == 0 ? world : glm::min(lo, world);
        hi = corner == 0 ? world : glm::max(hi, world);
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double radius = std::max(0.5 * glm::length(hi - lo), 1e-6);
    const double half_v = glm::radians(camera.fov_deg) / 2.0;
    const double half_h = std::atan(std::tan(half_v) * std::max(aspect, 1e-6));
    const double distance = radius / std::sin(std::min(half_v, half_h));
    glm::dvec3 direction = camera.eye - camera.target;
    direction = glm::length(direction) > 0.0 ? glm::normalize(direction) : glm::dvec3(0, 0, 1);
    engine::Camera framed = camera;
    framed.target = centre;
    framed.eye = centre + distance * direction;
    // The planes move only where they would cut the model.
    framed.far_plane = std::max(camera.far_plane, 2.0 * (distance + radius));
    if (camera.near_plane > 0.5 * (distance - radius)) {
        framed.near_plane = std::max(0.5 * (distance - radius), 1e-4 * radius);
    }
    return framed;
}

}  // namespace viewer
