// engine/scene/overlay_lines.h — the line lists of the wireframe and normals overlays, built on the
// CPU from a mesh (once per mesh), and the length of the normal lines.
//
// Both are plain line lists of engine::Vertex, two vertices per line, drawn by
// engine/rendering/overlay_renderer.h with the object's model and normal matrices. A normal line's
// two vertices are equal (the surface point and its normal): shaders/overlay.vert moves the
// second of each pair along the transformed normal, so the lines keep their length under any
// transform and the line list does not depend on the scene.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <vector>

#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// Every edge of the mesh's triangles once (edges with the same two end positions are one, so a
/// face's diagonal and the cube's edges between faces are drawn once), normal zero. The default
/// cube has 18: its 12 edges and the 6 face diagonals.
std::vector<Vertex> wireframe_lines(const Mesh& mesh);

/// The normals overlay's lines: kVertex, one per vertex at its position with its normal; kFace,
/// one per triangle at its centroid with the unit face normal (counter-clockwise cross product;
/// zero for a zero-area triangle, which draws a point). kNone: none.
std::vector<Vertex> normal_lines(const Mesh& mesh, NormalsOverlay mode);

/// The normal lines are this fraction of the object's size: the diagonal of the world-space box
/// around the mesh's model-space box (its 8 corners through `model`).
inline constexpr double kNormalLineFraction = 0.1;

/// kNormalLineFraction times that diagonal, for the box [lo, hi] drawn with `model`.
double normal_line_length(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dmat4& model);

}  // namespace engine
