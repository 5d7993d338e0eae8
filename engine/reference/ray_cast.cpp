// engine/reference/ray_cast.cpp — the CPU reference's visibility pass (Möller–Trumbore at pixel
// centres, a double depth buffer).
#include "engine/reference/ray_cast.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace engine::ray_cast {

namespace {

// A ray o + s·d; the camera's rays have s in [0, 1] between the near and far planes.
struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction;
};

// Where a ray meets a triangle: ray parameter s and the barycentrics (u, v) of b and c.
struct RayHit {
    double s, u, v;
};

// The camera's rays: pixel centre (x, y) unprojects to the point at NDC depth 0 (origin) and the
// one at depth 1 (origin + direction), so s in [0, 1] along the ray is exactly the depth range.
struct RayCamera {
    glm::dmat4 view_proj;
    glm::dmat4 inverse_view_proj;
    uint32_t width, height;
    double near_plane, far_plane;

    glm::dvec2 ndc(uint32_t x, uint32_t y) const {
        return {(x + 0.5) / width * 2.0 - 1.0, (y + 0.5) / height * 2.0 - 1.0};
    }
    Ray ray(uint32_t x, uint32_t y) const {
        const glm::dvec2 p = ndc(x, y);
        const glm::dvec4 near_h = inverse_view_proj * glm::dvec4(p, 0.0, 1.0);
        const glm::dvec4 far_h = inverse_view_proj * glm::dvec4(p, 1.0, 1.0);
        const glm::dvec3 origin = glm::dvec3(near_h) / near_h.w;
        return {origin, glm::dvec3(far_h) / far_h.w - origin};
    }
};

// How far outside a triangle (in barycentric units) a hit still counts. Rounding puts a pixel
// centre that lies on the edge shared by two triangles a few ulps outside both of them, which
// would punch a background pixel into the surface; the slack closes the seam, and its width
// (1e-9 of the triangle) is far below anything a pixel can show.
constexpr double kEdgeSlack = 1e-9;

// Möller–Trumbore, or nullopt when the ray misses (or the triangle has no area).
std::optional<RayHit> intersect(const Ray& ray, const SceneTriangle& tri) {
    const glm::dvec3 e1 = tri.b - tri.a;
    const glm::dvec3 e2 = tri.c - tri.a;
    const glm::dvec3 p = glm::cross(ray.direction, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0 || !std::isfinite(det)) {
        return std::nullopt;
    }
    const double inv_det = 1.0 / det;
    const glm::dvec3 to_origin = ray.origin - tri.a;
    const double u = glm::dot(to_origin, p) * inv_det;
    if (u < -kEdgeSlack || u > 1.0 + kEdgeSlack) {
        return std::nullopt;
    }
    const glm::dvec3 q = glm::cross(to_origin, e1);
    const double v = glm::dot(ray.direction, q) * inv_det;
    if (v < -kEdgeSlack || u + v > 1.0 + kEdgeSlack) {
        return std::nullopt;
    }
    return RayHit{glm::dot(e2, q) * inv_det, u, v};
}

// Which way a triangle faces the eye. Front means counter-clockwise seen from the eye (at the
// origin); a mirrored model turns the mesh's outward faces clockwise, and the GPU then declares
// clockwise front, so `mirrored` flips the test. Zero-area triangles face neither way (they are
// not rasterised).
enum class Facing { kFront, kBack, kEdgeOn };
Facing facing(const SceneTriangle& tri, bool mirrored) {
    const double f = glm::dot(glm::cross(tri.b - tri.a, tri.c - tri.a), tri.a);
    if (f == 0.0 || !std::isfinite(f)) {
        return Facing::kEdgeOn;
    }
    return (mirrored ? f > 0.0 : f < 0.0) ? Facing::kFront : Facing::kBack;
}

// Clamps a pixel coordinate before it is converted to an integer (a vertex may project far away).
uint32_t clamp_pixel(double value, uint32_t size) {
    return static_cast<uint32_t>(std::clamp(value, 0.0, static_cast<double>(size - 1)));
}

// Pixel box [x0, x1] × [y0, y1] whose centres may lie in the triangle, or false when none can.
// Clip w is the distance along the view axis and varies linearly over the triangle, so a triangle
// wholly nearer than the near plane or beyond the far plane shows nowhere; one that crosses the
// near plane gets the whole image, since its vertices' projections are meaningless there.
bool pixel_box(const RayCamera& cam, const SceneTriangle& tri, uint32_t box[4]) {
    const glm::dvec4 clip[3] = {cam.view_proj * glm::dvec4(tri.a, 1.0),
                                cam.view_proj * glm::dvec4(tri.b, 1.0),
                                cam.view_proj * glm::dvec4(tri.c, 1.0)};
    const double min_w = std::min({clip[0].w, clip[1].w, clip[2].w});
    const double max_w = std::max({clip[0].w, clip[1].w, clip[2].w});
    if (max_w < cam.near_plane || min_w > cam.far_plane) {
        return false;
    }
    if (!(min_w > cam.near_plane)) {
        box[0] = 0;
        box[1] = cam.width - 1;
        box[2] = 0;
        box[3] = cam.height - 1;
        return true;
    }
    glm::dvec2 lo(std::numeric_limits<double>::infinity());
    glm::dvec2 hi(-std::numeric_limits<double>::infinity());
    for (const glm::dvec4& c : clip) {
        // Continuous pixel coordinates in which pixel centres are the integers.
        const glm::dvec2 ndc = glm::dvec2(c) / c.w;
        const glm::dvec2 px((ndc.x + 1.0) * 0.5 * cam.width - 0.5,
                            (ndc.y + 1.0) * 0.5 * cam.height - 0.5);
        lo = glm::min(lo, px);
        hi = glm::max(hi, px);
    }
    // One pixel of slack each way: the ray test decides, the box only has to contain the centres.
    lo -= 1.0;
    hi += 1.0;
    if (hi.x < 0.0 || hi.y < 0.0 || lo.x > cam.width - 1.0 || lo.y > cam.height - 1.0) {
        return false;
    }
    box[0] = clamp_pixel(std::floor(lo.x), cam.width);
    box[1] = clamp_pixel(std::ceil(hi.x), cam.width);
    box[2] = clamp_pixel(std::floor(lo.y), cam.height);
    box[3] = clamp_pixel(std::ceil(hi.y), cam.height);
    return true;
}

// Ray-tests the pixel centres in the triangle's box (within `window`, whose pixels `hits` holds
// row by row) and keeps the nearest hit with depth in [0, 1]. On equal depth the earlier triangle
// wins, as with a LESS depth test.
void rasterize(const RayCamera& cam, const SceneTriangle& tri, const PixelWindow& window,
               std::vector<PixelHit>& hits) {
    uint32_t box[4];
    if (!pixel_box(cam, tri, box)) {
        return;
    }
    box[0] = std::max(box[0], window.x0);
    box[1] = std::min(box[1], window.x0 + window.width - 1);
    box[2] = std::max(box[2], window.y0);
    box[3] = std::min(box[3], window.y0 + window.height - 1);
    for (uint32_t y = box[2]; y <= box[3]; ++y) {
        for (uint32_t x = box[0]; x <= box[1]; ++x) {
            const std::optional<RayHit> found = intersect(cam.ray(x, y), tri);
            if (!found || found->s < 0.0 || found->s > 1.0) {
                continue;
            }
            PixelHit& hit = hits[size_t{y - window.y0} * window.width + (x - window.x0)];
            if (found->s < hit.s) {
                hit = PixelHit{found->s, &tri, found->u, found->v};
            }
        }
    }
}

// Triangles [first, first + count) of `mesh` moved by the draw's model matrix and the camera
// offset: front faces, and back faces too where `two_sided` (the GPU culls them otherwise).
void add_mesh_triangles(const Mesh& mesh, size_t first, size_t count, const FrameDraw& draw,
                        uint32_t draw_index, const glm::dvec3& eye, bool two_sided,
                        std::vector<SceneTriangle>& out) {
    const bool mirrored = glm::determinant(glm::dmat3(draw.model)) < 0.0;
    const auto to_scene = [&](uint32_t index) {
        const glm::dvec3 p(mesh.vertices[index].position);
        return glm::dvec3(draw.model * glm::dvec4(p, 1.0)) - eye;
    };
    for (size_t t = first; t < first + count; ++t) {
        SceneTriangle tri{to_scene(mesh.indices[3 * t]),
                          to_scene(mesh.indices[3 * t + 1]),
                          to_scene(mesh.indices[3 * t + 2]),
                          t,
                          draw_index,
                          draw.lamp,
                          false};
        const Facing f = facing(tri, mirrored);
        tri.back = f == Facing::kBack;
        if (f == Facing::kFront || (tri.back && two_sided)) {
            out.push_back(tri);
        }
    }
}

RayCamera ray_camera(const FrameDesc& frame) {
    const glm::dmat4 view_proj = frame.view_proj();
    return RayCamera{.view_proj = view_proj,
                     .inverse_view_proj = glm::inverse(view_proj),
                     .width = frame.width,
                     .height = frame.height,
                     .near_plane = frame.near_plane,
                     .far_plane = frame.far_plane};
}

}  // namespace

// The draws' triangles in draw order, as the GPU draws them (the object's, then the lamp cube's).
std::vector<SceneTriangle> scene_triangles(const FrameDesc& frame, const Mesh& mesh,
                                           const Mesh& lamp) {
    std::vector<SceneTriangle> triangles;
    for (uint32_t d = 0; d < frame.draws.size(); ++d) {
        const FrameDraw& draw = frame.draws[d];
        if (draw.lamp) {
            add_mesh_triangles(lamp, 0, lamp.triangle_count(), draw, d, frame.eye, false,
                               triangles);
        } else {
            add_mesh_triangles(mesh, draw.first_triangle, draw.triangle_count, draw, d, frame.eye,
                               frame.two_sided, triangles);
        }
    }
    return triangles;
}

// The visibility pass over `window`: the nearest hit in each of its pixels.
std::vector<PixelHit> visible_hits(const FrameDesc& frame,
                                   const std::vector<SceneTriangle>& triangles,
                                   const PixelWindow& window) {
    const RayCamera cam = ray_camera(frame);
    std::vector<PixelHit> hits(size_t{window.width} * window.height);
    for (const SceneTriangle& tri : triangles) {
        rasterize(cam, tri, window, hits);
    }
    return hits;
}

}  // namespace engine::ray_cast
