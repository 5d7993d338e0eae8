// engine/scene/teapot.h — the Utah teapot, tessellated at run time from Newell's Bézier patches.
//
// The 32 bicubic patches and their 306 control points are Martin Newell's 1975 measurements
// (public-domain facts); teapot.cpp holds them and evaluates the patches on a regular grid.
#pragma once

#include "engine/scene/mesh.h"

namespace engine {

/// The teapot as a smooth mesh: each patch split into `segments`×`segments` quads (>= 1),
/// vertices on shared patch edges welded, smooth normals as for the sphere (degenerate triangles
/// at the lid's and bottom's collapsed patch rows contribute nothing). +Y is up, the spout points
/// to +X, the bounding box is centred at the origin and its largest side is 1. patch_ids are the
/// Bézier patch index 0..31.
Mesh make_teapot(int segments);

}  // namespace engine
