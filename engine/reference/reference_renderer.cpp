// engine/reference/reference_renderer.cpp — the CPU reference: a double-precision ray caster.
//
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

#include "engine/scene/lighting.h"
#include "engine/scene/mesh_parts.h"
#include "engine/scene/transform.h"

namespace engine {

namespace {

// A triangle ready for ray tests, in camera-relative world space.
struct SceneTriangle {
    glm::dvec3 a, b, c;
    size_t mesh_triangle;  ///< index into the mesh's triangles (or the lamp's)
    bool lamp;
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

// The GPU culls back faces. Front means counter-clockwise seen from the eye (at the origin); a
// mirrored model turns the mesh's outward faces clockwise, and the GPU then declares clockwise
// front, so `mirrored` flips the test. Zero-area triangles are never front (nor rasterised).
bool is_front_facing(const SceneTriangle& tri, bool mirrored) {
    const double facing = glm::dot(glm::cross(tri.b - tri.a, tri.c - tri.a), tri.a);
    return mirrored ? facing > 0.0 : facing < 0.0;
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

// Ray-tests the pixel centres in the triangle's box and keeps the nearest hit with depth in [0, 1].
// On equal depth the earlier triangle wins, as with a LESS depth test.
void rasterize(const RayCamera& cam, const SceneTriangle& tri, std::vector<PixelHit>& hits) {
    uint32_t box[4];
    if (!pixel_box(cam, tri, box)) {
        return;
    }
    for (uint32_t y = box[2]; y <= box[3]; ++y) {
        for (uint32_t x = box[0]; x <= box[1]; ++x) {
            const std::optional<RayHit> found = intersect(cam.ray(x, y), tri);
            if (!found || found->s < 0.0 || found->s > 1.0) {
                continue;
            }
            PixelHit& hit = hits[size_t{y} * cam.width + x];
            if (found->s < hit.s) {
                hit = PixelHit{found->s, &tri, found->u, found->v};
            }
        }
    }
}

// The mesh's triangles moved by the model matrix and the camera offset, front faces only.
void add_mesh_triangles(const Mesh& mesh, const glm::dmat4& model, const glm::dvec3& eye,
                        bool mirrored, bool lamp, std::vector<SceneTriangle>& out) {
    const auto to_scene = [&](uint32_t index) {
        const glm::dvec3 p(mesh.vertices[index].position);
        return glm::dvec3(model * glm::dvec4(p, 1.0)) - eye;
    };
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
        SceneTriangle tri{to_scene(mesh.indices[3 * t]), to_scene(mesh.indices[3 * t + 1]),
                          to_scene(mesh.indices[3 * t + 2]), t, lamp};
        if (is_front_facing(tri, mirrored)) {
            out.push_back(tri);
        }
    }
}

// Everything the shading pass needs, in camera-relative world space.
struct ShadingContext {
    const SceneParams& params;
    const Mesh& mesh;
    glm::dmat4 model;
    glm::dmat3 normal_matrix;
    glm::dvec3 eye;
    glm::dvec3 light_pos;  ///< camera-relative
    /// The draws, as the GPU makes them (engine/scene/mesh_parts.h), and each triangle's draw.
    std::vector<DrawnPart> parts;
    std::vector<uint32_t> part_of_triangle;
    /// Gouraud: the lighting model per part and mesh vertex (a vertex two parts share is lit
    /// once in each, as each draw lights it). Phong with gouraud-specular-only-vertices: the
    /// specular term alone, before the object colour.
    std::vector<std::vector<glm::dvec3>> vertex_colors;

    LightingInputs inputs(const glm::dvec3& position, const glm::dvec3& normal,
                          const Surface& surface) const {
        return LightingInputs{position,           normal,        light_pos,        glm::dvec3(0.0),
                              params.light.color, surface.color, surface.material, params.mistake};
    }
    glm::dvec3 shade_at(const glm::dvec3& position, const glm::dvec3& normal,
                        const Surface& surface) const {
        return shade(inputs(position, normal, surface));
    }
    glm::dvec3 vertex_position(uint32_t index) const {
        return glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.vertices[index].position), 1.0)) - eye;
    }
    /// The vertex's normal as the vertex stage passes it on: through the normal matrix (the
    /// model matrix for model-matrix-normals), unit for no-renormalize (lighting.glsl).
    glm::dvec3 vertex_normal(uint32_t index) const {
        const glm::dvec3 n = normal_matrix * glm::dvec3(mesh.vertices[index].normal);
        return params.mistake == Mistake::kNoRenormalize ? safe_normalize(n, glm::dvec3(0.0)) : n;
    }
};

// The colour of a pixel that `hit` won: unlit light colour for the lamp; for the mesh, Phong
// shades the interpolated normal at the interpolated point, Gouraud interpolates vertex colours.
glm::dvec3 shade_hit(const ShadingContext& ctx, const PixelHit& hit) {
    if (hit.triangle->lamp) {
        return ctx.params.light.color;
    }
    const size_t t = hit.triangle->mesh_triangle;
    const uint32_t i0 = ctx.mesh.indices[3 * t];
    const uint32_t i1 = ctx.mesh.indices[3 * t + 1];
    const uint32_t i2 = ctx.mesh.indices[3 * t + 2];
    const double w0 = 1.0 - hit.u - hit.v;
    const uint32_t part = ctx.part_of_triangle[t];
    if (ctx.params.shading == Shading::kGouraud) {
        const std::vector<glm::dvec3>& colors = ctx.vertex_colors[part];
        return w0 * colors[i0] + hit.u * colors[i1] + hit.v * colors[i2];
    }
    const glm::dvec3 n =
        w0 * ctx.vertex_normal(i0) + hit.u * ctx.vertex_normal(i1) + hit.v * ctx.vertex_normal(i2);
    const glm::dvec3 p = w0 * hit.triangle->a + hit.u * hit.triangle->b + hit.v * hit.triangle->c;
    const Surface& surface = ctx.parts[part].surface;
    if (ctx.params.mistake == Mistake::kSpecularAtVertices) {
        // Ambient and diffuse here, the specular interpolated from the vertices (phong.frag).
        const std::vector<glm::dvec3>& specular = ctx.vertex_colors[part];
        const glm::dvec3 lit =
            lighting_terms(ctx.inputs(p, n, surface),
                           Terms{.ambient = true, .diffuse = true, .specular = false}) +
            (w0 * specular[i0] + hit.u * specular[i1] + hit.v * specular[i2]);
        return lit * surface.color;
    }
    return ctx.shade_at(p, n, surface);
}

// The vertices' specular term alone, before the object colour: Phong with
// gouraud-specular-only-vertices lights it per vertex (phong.vert's vertex-specular variant).
std::vector<glm::dvec3> vertex_specular(const ShadingContext& ctx, const Surface& surface) {
    std::vector<glm::dvec3> specular(ctx.mesh.vertices.size());
    for (uint32_t i = 0; i < specular.size(); ++i) {
        specular[i] =
            lighting_terms(ctx.inputs(ctx.vertex_position(i), ctx.vertex_normal(i), surface),
                           Terms{.ambient = false, .diffuse = false, .specular = true});
    }
    return specular;
}

// Gouraud's per-vertex colours: each vertex lit with its own transformed normal and position, in
// the surface of `part`.
std::vector<glm::dvec3> gouraud_vertex_colors(const ShadingContext& ctx, const Surface& surface) {
    std::vector<glm::dvec3> colors(ctx.mesh.vertices.size());
    for (uint32_t i = 0; i < colors.size(); ++i) {
        colors[i] = ctx.shade_at(ctx.vertex_position(i), ctx.vertex_normal(i), surface);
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

RayCamera ray_camera(const SceneParams& params) {
    const glm::dmat4 view_proj = projection(params.camera, static_cast<double>(params.width) /
                                                               static_cast<double>(params.height)) *
                                 camera_relative_view(params.camera);
    return RayCamera{.view_proj = view_proj,
                     .inverse_view_proj = glm::inverse(view_proj),
                     .width = params.width,
                     .height = params.height,
                     .near_plane = params.camera.near_plane,
                     .far_plane = params.camera.far_plane};
}

// The object first, then the lamp, as the GPU draws them; the lamp is an axis-aligned cube.
std::vector<SceneTriangle> scene_triangles(const SceneParams& params, const Mesh& mesh,
                                           const glm::dmat4& model, const glm::dvec3& light_world) {
    const glm::dvec3 eye = params.camera.eye;
    const bool mirrored = glm::determinant(glm::dmat3(model)) < 0.0;
    std::vector<SceneTriangle> triangles;
    add_mesh_triangles(mesh, model, eye, mirrored, false, triangles);
    if (params.light.draw_lamp && !lamp_too_near(params, light_world)) {  // as the GPU
        const Mesh lamp = make_cube(1.0f);
        const glm::dmat4 lamp_model =
            glm::dmat4(glm::dvec4(params.light.lamp_size, 0, 0, 0),
                       glm::dvec4(0, params.light.lamp_size, 0, 0),
                       glm::dvec4(0, 0, params.light.lamp_size, 0), glm::dvec4(light_world, 1.0));
        add_mesh_triangles(lamp, lamp_model, eye, false, true, triangles);
    }
    return triangles;
}

ShadingContext shading_context(const SceneParams& params, const Mesh& mesh, const glm::dmat4& model,
                               const glm::dvec3& light_world) {
    const glm::dvec3 eye = params.camera.eye;
    const Mistake mistake = params.mistake;
    ShadingContext ctx{
        params,
        mesh,
        model,
        mistake == Mistake::kModelMatrixNormals ? glm::dmat3(model) : normal_matrix(model),
        eye,
        mistake == Mistake::kViewSpaceMix
            ? view_space_light(camera_relative_view(params.camera), light_world)
            : light_world - eye,
        drawn_parts(params, mesh),
        {},
        {}};
    ctx.part_of_triangle.resize(mesh.triangle_count());
    for (uint32_t p = 0; p < ctx.parts.size(); ++p) {
        const DrawnPart& part = ctx.parts[p];
        std::fill_n(ctx.part_of_triangle.begin() + part.first_triangle, part.triangle_count, p);
    }
    if (params.shading == Shading::kGouraud) {
        for (const DrawnPart& part : ctx.parts) {
            ctx.vertex_colors.push_back(gouraud_vertex_colors(ctx, part.surface));
        }
    } else if (mistake == Mistake::kSpecularAtVertices) {
        for (const DrawnPart& part : ctx.parts) {
            ctx.vertex_colors.push_back(vertex_specular(ctx, part.surface));
        }
    }
    return ctx;
}

// Each pixel's colour (the clear colour where nothing was hit) and patch id, then the mask.
ReferenceImage shade_pixels(const ShadingContext& ctx, const std::vector<PixelHit>& hits) {
    const uint32_t width = ctx.params.width, height = ctx.params.height;
    ReferenceImage image;
    image.color = ImageRgba32f{width, height, std::vector<glm::vec4>(hits.size())};
    image.patch.assign(hits.size(), kBackgroundPatch);
    for (size_t i = 0; i < hits.size(); ++i) {
        glm::dvec3 color = ctx.params.clear_color;
        if (hits[i].triangle != nullptr) {
            color = shade_hit(ctx, hits[i]);
            if (ctx.params.mistake == Mistake::kGammaTwice && !hits[i].triangle->lamp) {
                color = srgb_encode(color);  // the shader's encoding; the target's comes later
            }
            image.patch[i] =
                hits[i].triangle->lamp
                    ? kLampPatch
                    : static_cast<int32_t>(ctx.mesh.patch_ids[hits[i].triangle->mesh_triangle]);
        }
        image.color.pixels[i] = glm::vec4(glm::dvec4(color, 1.0));
    }
    image.mask = patch_boundary_mask(image.patch, width, height);
    return image;
}

}  // namespace

double ReferenceImage::masked_fraction() const {
    if (mask.empty()) {
        return 0.0;
    }
    const auto masked = std::count_if(mask.begin(), mask.end(), [](uint8_t m) { return m != 0; });
    return static_cast<double>(masked) / static_cast<double>(mask.size());
}

ReferenceImage render_reference(const SceneParams& params, const Mesh& mesh, double t) {
    assert(params.width > 0 && params.height > 0 && "render_reference: empty image");
    assert(mesh.patch_ids.size() == mesh.triangle_count() &&
           "render_reference: the mesh needs one patch id per triangle");
    const glm::dmat4 model = model_matrix(params.transform);
    const glm::dvec3 light_world = light_position_at(params.light, t);
    const RayCamera cam = ray_camera(params);
    const std::vector<SceneTriangle> triangles = scene_triangles(params, mesh, model, light_world);
    std::vector<PixelHit> hits(size_t{params.width} * params.height);
    for (const SceneTriangle& tri : triangles) {
        rasterize(cam, tri, hits);
    }
    return shade_pixels(shading_context(params, mesh, model, light_world), hits);
}

}  // namespace engine
