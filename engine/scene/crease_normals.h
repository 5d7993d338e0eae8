// engine/scene/crease_normals.h — smooth vertex normals that keep hard edges hard (a crease angle).
#pragma once

#include "engine/scene/mesh.h"

namespace engine {

/// Gives every triangle corner the normalised sum of the normals of the faces around its vertex
/// that lie within `crease_angle_deg` of the corner's own face normal, then splits each vertex
/// into one vertex per distinct corner normal. The mesh must be welded (corners at one position
/// share a vertex). 0 gives flat faces; >= 180 is exactly compute_smooth_normals (unweighted).
/// The degenerate cases follow compute_smooth_normals: zero-area faces contribute nothing, their
/// corners get the first non-degenerate face normal around the vertex (or +Z); a sum that cancels
/// falls back to the corner's own face normal. Below 180, patch_ids become the triangle index, as
/// any two triangles may now meet at a normal discontinuity.
void compute_crease_normals(Mesh& mesh, double crease_angle_deg);

}  // namespace engine
