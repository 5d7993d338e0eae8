// engine/reference/reference_renderer.cpp — the CPU reference: a double-precision ray caster.
//
// Its only input is the frame's FrameDesc (engine/scene/frame_desc.h), as the GPU recorder's.
// Everything happens in camera-relative world space (the eye at the origin), as on the GPU. The
// renderer works in two passes: visibility (per triangle, the pixel centres in its screen bounding
// box are ray-tested against it and the nearest hit is kept in a depth buffer) and then shading
// (each pixel is shaded once, from the triangle and barycentrics that won it).
#include "engine/reference/reference_renderer.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include "engine/scene/frame_desc.h"
#include "engine/scene/lighting.h"
#include "engine/scene/transform.h"

namespace engine {

namespace {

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

// The pixels a pass computes: the whole image, or the one pixel a probe asks about.
struct PixelWindow {
    uint32_t x0, y0, width, height;
};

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

// Everything the shading pass needs, in camera-relative world space.
struct ShadingContext {
    const FrameDesc& frame;
    const Mesh& mesh;
    glm::dvec3 light_pos;  ///< camera-relative (the view-space-mix mistake's light for that one)
    /// Per draw (empty for the lamp's): Gouraud's and flat's lighting per mesh vertex, front and
    /// back (a vertex two draws share is lit once in each, as each draw lights it); Phong with
    /// gouraud-specular-only-vertices: the specular term alone, before the object colour.
    std::vector<std::vector<glm::dvec3>> vertex_colors;
    std::vector<std::vector<glm::dvec3>> back_vertex_colors;  ///< Gouraud, two-sided only

    LightingInputs inputs(const glm::dvec3& position, const glm::dvec3& normal,
                          const Surface& surface) const {
        return LightingInputs{position,
                              normal,
                              light_pos,
                              glm::dvec3(0.0),
                              frame.lights.front().color,
                              surface.color,
                              surface.material,
                              frame.mistake,
                              frame.lighting,
                              frame.specular_tint};
    }
    glm::dvec3 shade_at(const glm::dvec3& position, const glm::dvec3& normal,
                        const Surface& surface) const {
        return phong_reflection(inputs(position, normal, surface), frame.terms);
    }
    glm::dvec3 vertex_position(const FrameDraw& draw, uint32_t index) const {
        return glm::dvec3(draw.model * glm::dvec4(glm::dvec3(mesh.vertices[index].position), 1.0)) -
               frame.eye;
    }
    /// The vertex's normal as the vertex stage passes it on: through the normal matrix (the
    /// model matrix for model-matrix-normals), unit for no-renormalize (lighting.glsl).
    glm::dvec3 vertex_normal(const FrameDraw& draw, uint32_t index) const {
        const glm::dmat3 m = frame.mistake == Mistake::kModelMatrixNormals ? glm::dmat3(draw.model)
                                                                           : draw.normal_matrix;
        const glm::dvec3 n = m * glm::dvec3(mesh.vertices[index].normal);
        return frame.mistake == Mistake::kNoRenormalize ? safe_normalize(n, glm::dvec3(0.0)) : n;
    }
};

// Where a mesh hit lies: its triangle's vertex indices and barycentric weights, the interpolated
// point and the interpolated normal (flipped on a back face, as phong.frag flips it).
struct HitPoint {
    uint32_t i0, i1, i2;
    double w0, u, v;
    glm::dvec3 position;
    glm::dvec3 normal;
};

// The hit's corners and weights only (Gouraud needs no more); hit_point adds the rest.
HitPoint hit_corners(const ShadingContext& ctx, const PixelHit& hit) {
    const size_t t = hit.triangle->mesh_triangle;
    return HitPoint{ctx.mesh.indices[3 * t],
                    ctx.mesh.indices[3 * t + 1],
                    ctx.mesh.indices[3 * t + 2],
                    1.0 - hit.u - hit.v,
                    hit.u,
                    hit.v,
                    {},
                    {}};
}

HitPoint hit_point(const ShadingContext& ctx, const PixelHit& hit) {
    HitPoint h = hit_corners(ctx, hit);
    const FrameDraw& draw = ctx.frame.draws[hit.triangle->draw];
    const glm::dvec3 interpolated = h.w0 * ctx.vertex_normal(draw, h.i0) +
                                    h.u * ctx.vertex_normal(draw, h.i1) +
                                    h.v * ctx.vertex_normal(draw, h.i2);
    h.normal = hit.triangle->back ? -interpolated : interpolated;
    h.position = h.w0 * hit.triangle->a + h.u * hit.triangle->b + h.v * hit.triangle->c;
    return h;
}

// The colour of a pixel that `hit` won: unlit light colour for the lamp; for the mesh, Phong
// shades the interpolated normal at the interpolated point, Gouraud interpolates vertex colours,
// flat takes the triangle's first (provoking) vertex's colour.
// A back face (two-sided) is lit with the flipped normal, as phong.frag and gouraud.vert do.
glm::dvec3 shade_hit(const ShadingContext& ctx, const PixelHit& hit) {
    if (hit.triangle->lamp) {
        return ctx.frame.lights.front().color;
    }
    const uint32_t d = hit.triangle->draw;
    const FrameDraw& draw = ctx.frame.draws[d];
    if (ctx.frame.shading != Shading::kPhong) {
        const HitPoint c = hit_corners(ctx, hit);
        const std::vector<glm::dvec3>& colors =
            hit.triangle->back ? ctx.back_vertex_colors[d] : ctx.vertex_colors[d];
        if (ctx.frame.shading == Shading::kFlat) {
            return colors[c.i0];
        }
        return c.w0 * colors[c.i0] + c.u * colors[c.i1] + c.v * colors[c.i2];
    }
    const HitPoint h = hit_point(ctx, hit);
    const uint32_t i0 = h.i0, i1 = h.i1, i2 = h.i2;
    const double w0 = h.w0;
    const glm::dvec3& n = h.normal;
    const glm::dvec3& p = h.position;
    const Surface& surface = ctx.frame.materials[draw.material];
    if (ctx.frame.mistake == Mistake::kSpecularAtVertices) {
        // Ambient and diffuse here, the specular interpolated from the vertices (phong.frag).
        const std::vector<glm::dvec3>& specular = ctx.vertex_colors[d];
        const glm::dvec3 lit =
            phong_terms(ctx.inputs(p, n, surface), Terms{.ambient = ctx.frame.terms.ambient,
                                                         .diffuse = ctx.frame.terms.diffuse,
                                                         .specular = false});
        const glm::dvec3 highlight =
            w0 * specular[i0] + hit.u * specular[i1] + hit.v * specular[i2];
        return ctx.frame.specular_tint == SpecularTint::kLight ? lit * surface.color + highlight
                                                               : (lit + highlight) * surface.color;
    }
    return ctx.shade_at(p, n, surface);
}

// The vertices' specular term alone, before the object colour: Phong with
// gouraud-specular-only-vertices lights it per vertex (phong.vert's vertex-specular variant),
// with the normal as the vertex stage has it (not flipped for back faces).
std::vector<glm::dvec3> vertex_specular(const ShadingContext& ctx, const FrameDraw& draw) {
    const Surface& surface = ctx.frame.materials[draw.material];
    std::vector<glm::dvec3> specular(ctx.mesh.vertices.size());
    for (uint32_t i = 0; i < specular.size(); ++i) {
        specular[i] = phong_terms(
            ctx.inputs(ctx.vertex_position(draw, i), ctx.vertex_normal(draw, i), surface),
            Terms{.ambient = false, .diffuse = false, .specular = ctx.frame.terms.specular});
    }
    return specular;
}

// Gouraud's per-vertex colours: each vertex lit with its own transformed normal (times `side`:
// -1 for the back faces' colours) and position, in the draw's material.
std::vector<glm::dvec3> gouraud_vertex_colors(const ShadingContext& ctx, const FrameDraw& draw,
                                              double side) {
    const Surface& surface = ctx.frame.materials[draw.material];
    std::vector<glm::dvec3> colors(ctx.mesh.vertices.size());
    for (uint32_t i = 0; i < colors.size(); ++i) {
        colors[i] =
            ctx.shade_at(ctx.vertex_position(draw, i), side * ctx.vertex_normal(draw, i), surface);
    }
    return colors;
}

// 1 where any pixel of the 3×3 neighbourhood (clipped to the image) has a different patch id.
std::vector<uint8_t> patch_boundary_mask(const std::vector<int32_t>& patch, uint32_t width,
                                         uint32_t height) {
    std::vector<uint8_t> mask(patch.size(), 0);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const int32_t id = patch[size_t{y} * width + x];
            const uint32_t y0 = y > 0 ? y - 1 : 0, y1 = std::min(y + 1, height - 1);
            const uint32_t x0 = x > 0 ? x - 1 : 0, x1 = std::min(x + 1, width - 1);
            bool differs = false;
            for (uint32_t ny = y0; ny <= y1 && !differs; ++ny) {
                for (uint32_t nx = x0; nx <= x1 && !differs; ++nx) {
                    differs = patch[size_t{ny} * width + nx] != id;
                }
            }
            mask[size_t{y} * width + x] = differs ? 1 : 0;
        }
    }
    return mask;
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

ShadingContext shading_context(const FrameDesc& frame, const Mesh& mesh) {
    const glm::dvec3 light_world = frame.lights.front().position;
    ShadingContext ctx{frame,
                       mesh,
                       frame.mistake == Mistake::kViewSpaceMix
                           ? view_space_light(frame.view, light_world)
                           : light_world - frame.eye,
                       {},
                       {}};
    ctx.vertex_colors.resize(frame.draws.size());
    ctx.back_vertex_colors.resize(frame.draws.size());
    for (size_t d = 0; d < frame.draws.size(); ++d) {
        const FrameDraw& draw = frame.draws[d];
        if (draw.lamp) {
            continue;
        }
        if (frame.shading != Shading::kPhong) {
            ctx.vertex_colors[d] = gouraud_vertex_colors(ctx, draw, 1.0);
            if (frame.two_sided) {
                ctx.back_vertex_colors[d] = gouraud_vertex_colors(ctx, draw, -1.0);
            }
        } else if (frame.mistake == Mistake::kSpecularAtVertices) {
            ctx.vertex_colors[d] = vertex_specular(ctx, draw);
        }
    }
    return ctx;
}

// The colour of a pixel: the clear colour where nothing was hit, else shade_hit (encoded as the
// gamma-twice shader encodes it).
glm::dvec3 pixel_color(const ShadingContext& ctx, const PixelHit& hit) {
    if (hit.triangle == nullptr) {
        return ctx.frame.clear_color;
    }
    const glm::dvec3 color = shade_hit(ctx, hit);
    if (ctx.frame.mistake == Mistake::kGammaTwice && !hit.triangle->lamp) {
        return srgb_encode(color);  // the shader's encoding; the target's comes later
    }
    return color;
}

// Each pixel's colour and patch id, then the mask.
ReferenceImage shade_pixels(const ShadingContext& ctx, const std::vector<PixelHit>& hits) {
    const uint32_t width = ctx.frame.width, height = ctx.frame.height;
    ReferenceImage image;
    image.color = ImageRgba32f{width, height, std::vector<glm::vec4>(hits.size())};
    image.patch.assign(hits.size(), kBackgroundPatch);
    // Flat shading changes colour at every triangle's edge: the mask follows triangles then.
    const bool flat = ctx.frame.shading == Shading::kFlat;
    std::vector<int32_t> region(flat ? hits.size() : 0, kBackgroundPatch);
    for (size_t i = 0; i < hits.size(); ++i) {
        const glm::dvec3 color = pixel_color(ctx, hits[i]);
        if (hits[i].triangle != nullptr) {
            image.patch[i] =
                hits[i].triangle->lamp
                    ? kLampPatch
                    : static_cast<int32_t>(ctx.mesh.patch_ids[hits[i].triangle->mesh_triangle]);
            if (flat) {
                region[i] = hits[i].triangle->lamp
                                ? kLampPatch
                                : static_cast<int32_t>(hits[i].triangle->mesh_triangle);
            }
        }
        image.color.pixels[i] = glm::vec4(glm::dvec4(color, 1.0));
    }
    image.mask = patch_boundary_mask(flat ? region : image.patch, width, height);
    return image;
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

// The terms of a mesh hit before the object colour: Phong's at the pixel (`inputs`), Gouraud's
// interpolated from the vertices' (each vertex lit as gouraud_vertex_colors lights it), flat's
// the provoking vertex's.
void hit_terms(const ShadingContext& ctx, const PixelHit& hit, const HitPoint& h,
               const LightingInputs& inputs, ReferencePixel& out) {
    // Each term alone, and only where the frame draws it (--terms).
    const Terms drawn = ctx.frame.terms;
    const Terms kAlone[3] = {{.ambient = drawn.ambient, .diffuse = false, .specular = false},
                             {.ambient = false, .diffuse = drawn.diffuse, .specular = false},
                             {.ambient = false, .diffuse = false, .specular = drawn.specular}};
    glm::dvec3* terms[3] = {&out.ambient, &out.diffuse, &out.specular};
    const FrameDraw& draw = ctx.frame.draws[hit.triangle->draw];
    const Surface& surface = ctx.frame.materials[draw.material];
    const double side = hit.triangle->back ? -1.0 : 1.0;
    const auto vertex_term = [&](uint32_t i, Terms alone) {
        return phong_terms(
            ctx.inputs(ctx.vertex_position(draw, i), side * ctx.vertex_normal(draw, i), surface),
            alone);
    };
    for (int k = 0; k < 3; ++k) {
        switch (ctx.frame.shading) {
            case Shading::kGouraud:
                *terms[k] = h.w0 * vertex_term(h.i0, kAlone[k]) +
                            h.u * vertex_term(h.i1, kAlone[k]) + h.v * vertex_term(h.i2, kAlone[k]);
                break;
            case Shading::kFlat:  // the provoking (first) vertex's, as shade_hit takes
                *terms[k] = vertex_term(h.i0, kAlone[k]);
                break;
            case Shading::kPhong:
                *terms[k] = phong_terms(inputs, kAlone[k]);
                break;
        }
    }
    if (ctx.frame.shading == Shading::kPhong && ctx.frame.mistake == Mistake::kSpecularAtVertices) {
        const std::vector<glm::dvec3>& s = ctx.vertex_colors[hit.triangle->draw];
        out.specular = h.w0 * s[h.i0] + h.u * s[h.i1] + h.v * s[h.i2];
    }
}

}  // namespace

ReferencePixel reference_pixel(const FrameDesc& frame, const Mesh& mesh, uint32_t x, uint32_t y) {
    assert(x < frame.width && y < frame.height && "reference_pixel: outside the image");
    const Mesh lamp = make_cube(1.0f);
    const std::vector<SceneTriangle> triangles = scene_triangles(frame, mesh, lamp);
    const PixelHit hit = visible_hits(frame, triangles, PixelWindow{x, y, 1, 1}).front();
    const ShadingContext ctx = shading_context(frame, mesh);
    ReferencePixel out;
    out.color = pixel_color(ctx, hit);
    if (hit.triangle == nullptr || hit.triangle->lamp) {
        out.hit =
            hit.triangle == nullptr ? ReferencePixel::Hit::kBackground : ReferencePixel::Hit::kLamp;
        return out;
    }
    out.hit = ReferencePixel::Hit::kObject;
    out.draw = hit.triangle->draw;
    out.triangle = hit.triangle->mesh_triangle;
    const HitPoint h = hit_point(ctx, hit);
    out.inputs = ctx.inputs(h.position, h.normal, frame.materials[frame.draws[out.draw].material]);
    hit_terms(ctx, hit, h, out.inputs, out);
    return out;
}

double ReferenceImage::masked_fraction() const {
    if (mask.empty()) {
        return 0.0;
    }
    const auto masked = std::count_if(mask.begin(), mask.end(), [](uint8_t m) { return m != 0; });
    return static_cast<double>(masked) / static_cast<double>(mask.size());
}

ReferenceImage render_reference(const FrameDesc& frame, const Mesh& mesh) {
    assert(frame.width > 0 && frame.height > 0 && "render_reference: empty image");
    assert(mesh.patch_ids.size() == mesh.triangle_count() &&
           "render_reference: the mesh needs one patch id per triangle");
    const Mesh lamp = make_cube(1.0f);
    const std::vector<SceneTriangle> triangles = scene_triangles(frame, mesh, lamp);
    const std::vector<PixelHit> hits =
        visible_hits(frame, triangles, PixelWindow{0, 0, frame.width, frame.height});
    return shade_pixels(shading_context(frame, mesh), hits);
}

ReferenceImage render_reference(const SceneParams& params, const Mesh& mesh, double t) {
    return render_reference(describe_frame(params, mesh, t), mesh);
}

}  // namespace engine
