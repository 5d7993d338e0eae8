// engine/scene/transform.h — the object's model matrix and its normal matrix, in double.
//
// The normal matrix is the cofactor matrix of the model's upper 3×3 (cof(M) = det(M)·M⁻ᵀ), which is
// defined for singular and mirrored transforms where the inverse-transpose is not. Shaders
// re-normalise the transformed normal, so the cofactor's scale does not matter, but its sign does:
// for a mirror (det < 0) cof(M) = det·M⁻ᵀ points normals inward, so normal_matrix() negates it
// to keep outward normals outward.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "engine/scene/scene_params.h"

namespace engine {

/// model = T · R · S, exactly as glm::translate(glm::rotate(glm::scale(...))) composes them.
glm::dmat4 model_matrix(const Transform& transform);

/// The cofactor matrix of m: column j, row i holds (−1)^(i+j) times the minor of m[j][i].
glm::dmat3 cofactor(const glm::dmat3& m);

/// The matrix that maps model-space normals to world-space normals (up to a positive scale):
/// cofactor(M3) · sign(det M3), with sign(0) = +1. Finite for every finite M.
glm::dmat3 normal_matrix(const glm::dmat4& model);

/// The view matrix of the camera with the eye moved to the origin: positions reach the GPU relative
/// to the camera (computed in double), so only the rotation is left.
glm::dmat4 camera_relative_view(const Camera& camera);

/// The light the view-space-mix mistake lights with, in camera-relative world space: a student who
/// lights in view space (position, normal and eye there) but passes the world-space light position
/// lights as if the light were at transpose(view) · light_world (view is camera_relative_view, a
/// rotation, so every dot product is the same in both spaces).
glm::dvec3 view_space_light(const glm::dmat4& camera_view, const glm::dvec3& light_world);

/// Vulkan projection: depth 0..1, Y flipped so that +Y is up in the image.
glm::dmat4 projection(const Camera& camera, double aspect);

}  // namespace engine
