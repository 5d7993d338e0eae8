// engine/scene/crease_normals.h — smooth vertex normals that keep hard edges hard (a crease angle).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/scene/mesh.h"

namespace engine {

/// Gives every triangle corner the normalised sum of the normals of the faces around its vertex
/// that lie within `crease_angle_deg` of the corner's own face normal (an angle within 1e-3 degrees
/// of `crease_angle_deg` is a crease, so exact ties such as a hexagonal prism's 60 degrees are
/// decided the same way on every edge), then splits each vertex
/// into one vertex per distinct corner normal. The mesh must be welded (corners at one position
/// share a vertex). 0 gives flat faces; >= 180 is exactly compute_smooth_normals (unweighted).
/// The degenerate cases follow compute_smooth_normals: zero-area faces contribute nothing, their
/// corners get the first non-degenerate face normal around the vertex (or +Z); a sum that cancels
/// falls back to the corner's own face normal. Below 180, patch_ids become the triangle index, as
/// any two triangles may now meet at a normal discontinuity.
void compute_crease_normals(Mesh& mesh, double crease_angle_deg);

/// As compute_crease_normals, with OBJ smoothing groups instead of an angle: a corner's normal
/// is the normalised sum of the normals of the faces around its vertex in the same group
/// (`groups`, one per triangle, whatever the angle between them); a face in group 0 (`s off`)
/// shares with none and is flat. The mesh must be welded; patch_ids become the triangle index.
void compute_group_normals(Mesh& mesh, const std::vector<uint32_t>& groups);

}  // namespace engine
