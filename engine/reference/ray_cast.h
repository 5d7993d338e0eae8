// engine/reference/ray_cast.h — the CPU reference's visibility pass: the frame's triangles in
// camera-relative world space, ray-tested at pixel centres, the nearest hit kept per pixel.
//
// engine/reference/reference_renderer.cpp shades what this finds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/scene/frame_desc.h"
#include "engine/scene/mesh.h"

namespace engine::ray_cast {

// A triangle ready for ray tests, in camera-relative world space.
struct SceneTriangle {
    glm::dvec3 a, b, c;
    size_t mesh_triangle;  ///< index into the mesh's triangles (or the lamp's)
    uint32_t draw;         ///< index into FrameDesc::draws
    bool lamp;
    bool back;  ///< a back face, drawn with two-sided lighting (lit with the flipped normal)
};

// What the visibility pass leaves in a pixel: the ray parameter of the nearest hit (the depth
// buffer) and the triangle and barycentrics of b and c that produced it.
struct PixelHit {
    double s = std::numeric_limits<double>::infinity();
    const SceneTriangle* triangle = nullptr;
    double u = 0.0, v = 0.0;
};

// The pixels a pass computes: the whole image, or the one pixel a probe asks about.
struct PixelWindow {
    uint32_t x0, y0, width, height;
};

/// The draws' triangles in draw order, as the GPU draws them (the object's from `mesh`, then the
/// lamp cube's from `lamp`): front faces, and back faces too where the frame is two-sided.
std::vector<SceneTriangle> scene_triangles(const FrameDesc& frame, const Mesh& mesh,
                                           const Mesh& lamp);
/// The visibility pass over `window`: the nearest hit in each of its pixels, row by row.
std::vector<PixelHit> visible_hits(const FrameDesc& frame,
                                   const std::vector<SceneTriangle>& triangles,
                                   const PixelWindow& window);

}  // namespace engine::ray_cast
