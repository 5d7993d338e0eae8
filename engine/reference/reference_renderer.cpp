// engine/reference/reference_renderer.cpp — the CPU reference: a double-precision ray caster.
//
// Its only input is the frame's FrameDesc (engine/scene/frame_desc.h), as the GPU recorder's.
// Everything happens in camera-relative world space (the eye at the origin), as on the GPU. The
// renderer works in two passes: visibility (engine/reference/ray_cast.h: per triangle, the pixel
// centres in its screen bounding box are ray-tested against it and the nearest hit is kept in a
// depth buffer) and then shading, here (each pixel is shaded once, from the triangle and
// barycentrics that won it).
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

#include "engine/reference/ray_cast.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/lighting.h"
#include "engine/scene/transform.h"

namespace engine {

namespace {

using ray_cast::PixelHit;
using ray_cast::PixelWindow;
using ray_cast::scene_triangles;
using ray_cast::SceneTriangle;
using ray_cast::visible_hits;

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
