// engine/scene/transform.cpp — model, normal, view and projection matrices, all in double.
//
// The explicit RH_ZO variants of lookAt/perspective are used so the depth range (0..1, Vulkan) and
// handedness do not depend on which GLM_FORCE_* macros a translation unit happened to see.
#include "engine/scene/transform.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace engine {
namespace {

/// Beyond these magnitudes the cofactor's products (and the determinant) could overflow or
/// underflow; normal_matrix() rescales by a power of two first, which is exact.
constexpr int kMaxExponent = 100;

/// m scaled by a power of two so its largest entry is near 1, when it is extreme; m otherwise.
glm::dmat3 tame_magnitude(const glm::dmat3& m) {
    double largest = 0.0;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            largest = std::max(largest, std::abs(m[c][r]));
        }
    }
    if (largest == 0.0 || !std::isfinite(largest)) {
        return m;
    }
    int exponent = 0;
    std::frexp(largest, &exponent);
    if (std::abs(exponent) <= kMaxExponent) {
        return m;
    }
    glm::dmat3 scaled = m;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            scaled[c][r] = std::ldexp(m[c][r], -exponent);
        }
    }
    return scaled;
}

/// v scaled so that its largest component is ±1: the same direction, and one that glm::normalize
/// can take whatever v's magnitude (a component of 1e-300 squares to 0, of 1e200 to infinity).
glm::dvec3 tame_direction(const glm::dvec3& v) {
    const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    return largest > 0.0 && std::isfinite(largest) ? v / largest : v;
}

}  // namespace

glm::dmat4 model_matrix(const Transform& transform) {
    glm::dmat4 model = glm::translate(glm::dmat4(1.0), transform.translate);
    // glm::rotate normalises the axis, so a zero axis would give NaN: treat it as no rotation
    // (validate() refuses a zero axis with a nonzero angle before it gets here).
    // Only the axis's direction matters: tamed first, a tiny or huge axis rotates like a unit one.
    const glm::dvec3 axis = tame_direction(transform.rotate_axis);
    if (transform.rotate_deg != 0.0 && axis != glm::dvec3(0.0)) {
        model = glm::rotate(model, glm::radians(transform.rotate_deg), axis);
    }
    return glm::scale(model, transform.scale);
}

glm::dmat3 cofactor(const glm::dmat3& m) {
    // The columns of cof(M) are the cross products of pairs of M's columns: Mᵀ·cof(M) = det(M)·I.
    return glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

glm::dmat3 normal_matrix(const glm::dmat4& model) {
    const glm::dmat3 m = tame_magnitude(glm::dmat3(model));
    const glm::dmat3 cof = cofactor(m);
    // det(M) = m0 · (m1 × m2); a mirror (det < 0) would flip normals inward without the sign.
    const double det = glm::dot(m[0], cof[0]);
    return det < 0.0 ? -cof : cof;
}

glm::dmat4 camera_relative_view(const Camera& camera) {
    // lookAt normalises the view direction and cross(forward, up): with both tamed, an eye 1e-300
    // from its target or an up of 1e-200 gives the frame their directions define, not NaN.
    const glm::dvec3 forward = tame_direction(camera.target - camera.eye);
    const glm::dvec3 up = tame_direction(camera.up);
    assert(forward != glm::dvec3(0.0) && "camera target equals eye; validate() should refuse it");
    assert(glm::length(glm::cross(forward, up)) > 0.0 &&
           "camera up is parallel to the view direction; validate() should refuse it");
    return glm::lookAtRH(glm::dvec3(0.0), forward, up);
}

glm::dmat4 projection(const Camera& camera, double aspect) {
    assert(aspect > 0.0 && "aspect ratio must be positive");
    glm::dmat4 proj = glm::perspectiveRH_ZO(glm::radians(camera.fov_deg), aspect, camera.near_plane,
                                            camera.far_plane);
    // Vulkan's framebuffer y points down; negating the y scale puts world +Y at the image's top.
    proj[1][1] *= -1.0;
    return proj;
}

glm::dvec3 view_space_light(const glm::dmat4& camera_view, const glm::dvec3& light_world) {
    return glm::transpose(glm::dmat3(camera_view)) * light_world;
}

}  // namespace engine
