// app/report/report_extreme.cpp — the stiff and extreme cases, and the bad inputs that must be
// refused.
//
// Tolerances: the GPU computes in float what the reference computes in double, ~1e-7 relative per
// operation; tests/gpu/test_reference_match.cpp measured 6e-6 on a smooth sphere and allows 1e-4.
// Cases that amplify float rounding (a huge exponent, a point next to the light) say by how much.
#include "app/report/report_extreme.h"

#include <algorithm>
#include <cassert>
#include <memory>

#include "app/cli/options.h"
#include "engine/image/image_compare.h"
#include "engine/reference/reference_renderer.h"
#include "engine/rendering/offscreen.h"

namespace app {
namespace {

using engine::Shading;

// The default scene's sphere seen close up, small enough that the reference stays cheap.
constexpr uint32_t kWidth = 200, kHeight = 150;

engine::SceneParams sphere_scene(Shading shading = Shading::kPhong) {
    engine::SceneParams p;
    p.shading = shading;
    p.camera.eye = {0.3, 0.4, 1.5};
    p.light.position = {1.2, 1.0, 2.0};
    p.width = kWidth;
    p.height = kHeight;
    return p;
}

engine::Mesh sphere_mesh() {
    return engine::make_sphere(24, 48, 0.5f);
}

// The unit plane at y = 0 seen from above, light above it.
engine::SceneParams plane_scene(Shading shading = Shading::kPhong) {
    engine::SceneParams p = sphere_scene(shading);
    p.camera.eye = {0.0, 1.0, 1.0};
    p.light.position = {0.2, 0.6, 0.3};
    return p;
}

const char* suffix(Shading s) {
    return s == Shading::kPhong ? "_phong" : "_gouraud";
}

ExtremeCase make(std::string name, std::string what, engine::SceneParams params, engine::Mesh mesh,
                 double tolerance, std::string why) {
    ExtremeCase c;
    c.name = std::move(name);
    c.what = std::move(what);
    c.params = std::move(params);
    c.mesh = std::move(mesh);
    c.tolerance = tolerance;
    c.why = std::move(why);
    return c;
}

void add_shininess_cases(std::vector<ExtremeCase>& out) {
    struct S {
        const char* name;
        double value;
        double tolerance;
        double allowed;
        const char* why;
    };
    const S cases[] = {
        {"shininess_0", 0.0, 1e-4, 0.005,
         "flat lobe: a step at v.r = 0, so pixels on the step may differ by ks"},
        {"shininess_1e-6", 1e-6, 1e-4, 0.005,
         "x^1e-6 is a step at v.r = 0 like shininess 0; pixels on the step may differ by ks"},
        {"shininess_1", 1.0, 1e-4, 0.0, "smooth lobe: float rounding only"},
        {"shininess_2", 2.0, 1e-4, 0.0, "smooth lobe: float rounding only"},
        {"shininess_1e4", 1e4, 5e-3, 0.0,
         "d(x^s)/dx = s at the peak turns float's 1e-7 in v.r into 1e-3 relative"},
        {"shininess_1e6", 1e6, 0.1, 0.0,
         "s = 1e6 turns float's 1e-7 in v.r into 10% of the peak: float's limit, not a bug"},
    };
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        for (const S& s : cases) {
            engine::SceneParams p = sphere_scene(shading);
            p.material.shininess = s.value;
            ExtremeCase c = make(std::string(s.name) + suffix(shading),
                                 std::string("shininess ") + (s.name + 10), p, sphere_mesh(),
                                 s.tolerance, s.why);
            c.allowed_fraction = s.allowed;
            out.push_back(std::move(c));
        }
    }
}

void add_light_and_eye_cases(std::vector<ExtremeCase>& out) {
    const engine::Mesh sphere = sphere_mesh();
    // A vertex on the visible side, and the centroid of a triangle using it.
    const auto nearest_vertex = [&](const glm::dvec3& to) {
        size_t best = 0;
        for (size_t i = 0; i < sphere.vertices.size(); ++i) {
            if (glm::distance(glm::dvec3(sphere.vertices[i].position), to) <
                glm::distance(glm::dvec3(sphere.vertices[best].position), to)) {
                best = i;
            }
        }
        return best;
    };
    const size_t v = nearest_vertex({0.2, 0.25, 0.4});
    const glm::dvec3 vertex(sphere.vertices[v].position);
    size_t tri = 0;
    while (sphere.indices[3 * tri] != v && sphere.indices[3 * tri + 1] != v &&
           sphere.indices[3 * tri + 2] != v) {
        ++tri;
    }
    glm::dvec3 centroid(0.0);
    for (int k = 0; k < 3; ++k) {
        centroid += glm::dvec3(sphere.vertices[sphere.indices[3 * tri + size_t(k)]].position) / 3.0;
    }
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        engine::SceneParams p = sphere_scene(shading);
        p.light.position = vertex;
        p.light.lamp_size = 0.02;
        out.push_back(make(std::string("light_at_vertex") + suffix(shading),
                           "light exactly at a visible vertex", p, sphere, 1e-4,
                           "float rounding; within 1e-5 of the light both sides use l = n"));
        p.light.position = centroid;
        out.push_back(make(std::string("light_on_face") + suffix(shading),
                           "light exactly on a visible face", p, sphere, 1e-4,
                           "float rounding; within 1e-5 of the light both sides use l = n"));
    }
    // The eye on a torus vertex of the inner equator, looking across the hole at the far side.
    const engine::Mesh torus = engine::make_torus(48, 24, 0.35f, 0.15f);
    const glm::dvec3 eye(torus.vertices[24 * 24 + 12].position);
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        engine::SceneParams p = sphere_scene(shading);
        p.camera.eye = eye;
        p.camera.target = {0.5, -0.05, 0.0};
        p.camera.near_plane = 1e-3;
        p.camera.fov_deg = 90.0;
        p.light.position = {0.0, 0.6, 0.3};
        out.push_back(make(std::string("eye_on_surface") + suffix(shading),
                           "eye exactly on a torus vertex (v = 0 there)", p, torus, 1e-4,
                           "float rounding only"));
    }
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        engine::SceneParams p = plane_scene(shading);
        p.light.position = {0.1, -0.3, 0.2};
        out.push_back(make(std::string("light_behind_face") + suffix(shading),
                           "light below the plane, eye above: ambient only, no specular leak", p,
                           engine::make_plane(4), 1e-6, "ambient only: exact up to float"));
    }
}

engine::Mesh zero_area_plane() {
    engine::Mesh m = engine::make_plane(2);  // vertices (i, k) at index 3i + k
    // A repeated index, three collinear vertices along a row, and a triangle with all three the
    // same vertex: none has area, none may be drawn or bend a normal.
    m.indices.insert(m.indices.end(), {4, 4, 5, 0, 1, 2, 7, 7, 7});
    m.patch_ids.resize(m.triangle_count(), 0);
    engine::compute_smooth_normals(m);
    return m;
}

engine::Mesh triangle_soup_welded(const engine::Mesh& source) {
    engine::Mesh soup;
    for (uint32_t index : source.indices) {
        soup.indices.push_back(static_cast<uint32_t>(soup.vertices.size()));
        soup.vertices.push_back(source.vertices[index]);
    }
    soup.patch_ids = source.patch_ids;
    engine::weld_vertices(soup);
    engine::compute_smooth_normals(soup);
    return soup;
}

engine::Mesh two_sided_plane() {
    engine::Mesh m = engine::make_plane(4);
    const size_t n = m.indices.size();
    for (size_t t = 0; t < n; t += 3) {  // the same triangles wound the other way
        m.indices.insert(m.indices.end(), {m.indices[t], m.indices[t + 2], m.indices[t + 1]});
    }
    m.patch_ids.assign(m.triangle_count(), 0);
    engine::compute_smooth_normals(m);  // every vertex's sum cancels: the fallback decides
    return m;
}

void add_mesh_cases(std::vector<ExtremeCase>& out) {
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        out.push_back(make(std::string("zero_area_faces") + suffix(shading),
                           "plane with a repeated-index, a collinear and a point triangle",
                           plane_scene(shading), zero_area_plane(), 1e-4, "float rounding only"));
        ExtremeCase dup = make(std::string("duplicate_vertices") + suffix(shading),
                               "triangle soup welded: equals the indexed sphere",
                               sphere_scene(shading), triangle_soup_welded(sphere_mesh()), 1e-6,
                               "the same vertices and normals: the same image");
        dup.baseline = sphere_scene(shading);
        out.push_back(std::move(dup));
        out.push_back(make(std::string("cancelling_sheet") + suffix(shading),
                           "two-sided plane whose vertex normals cancel", plane_scene(shading),
                           two_sided_plane(), 1e-4, "float rounding only"));
        engine::SceneParams pole = sphere_scene(shading);
        pole.camera.eye = {1.0, 1.1, 0.25};  // the north pole and the seam (+X, z = 0) in view
        pole.light.position = {1.0, 2.0, 0.5};
        out.push_back(make(std::string("seam_and_pole") + suffix(shading),
                           "sphere seen at its pole and seam", pole, sphere_mesh(), 1e-4,
                           "float rounding only"));
    }
}

void add_transform_cases(std::vector<ExtremeCase>& out) {
    // Everything scaled by k about the origin: the image must not change.
    for (double k : {1e-6, 1e6}) {
        engine::SceneParams p = sphere_scene();
        p.transform.scale = glm::dvec3(k);
        p.camera.eye *= k;
        p.camera.near_plane *= k;
        p.camera.far_plane *= k;
        p.light.position *= k;
        p.light.lamp_size *= k;
        ExtremeCase c = make(k < 1.0 ? "scale_1e-6_with_camera" : "scale_1e6_with_camera",
                             "model, camera and light scaled together: the unit image", p,
                             sphere_mesh(), 1e-5, "scale-free in exact arithmetic; float only");
        c.baseline = sphere_scene();
        out.push_back(std::move(c));
    }
    engine::SceneParams flat = sphere_scene();
    flat.transform.scale = {1.0, 0.0, 1.0};
    flat.camera.eye = {0.0, 1.0, 1.0};
    out.push_back(make("scale_zero_axis", "sphere scaled by 0 in y: a lit disc", flat,
                       sphere_mesh(), 1e-4, "float rounding only"));
    engine::SceneParams thin = flat;
    thin.transform.scale = {1.0, 1e-4, 1.0};
    out.push_back(make("scale_1e4_to_1", "sphere scaled 1 : 1e-4 : 1", thin, sphere_mesh(), 1e-4,
                       "float rounding only"));
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        engine::SceneParams m = sphere_scene(shading);
        m.camera.eye = {1.5, 1.8, 2.6};
        m.transform.scale = {-1.0, 1.0, 1.0};
        out.push_back(make(std::string("mirrored") + suffix(shading),
                           "cube mirrored in x (det < 0): outward normals, front faces kept", m,
                           engine::make_cube(), 1e-5, "flat faces: float rounding only"));
    }
    engine::SceneParams far = sphere_scene();
    const glm::dvec3 offset(1e6, -1e6, 1e6);
    far.transform.translate = offset;
    far.camera.eye += offset;
    far.camera.target += offset;
    far.light.position += offset;
    ExtremeCase moved =
        make("translated_1e6", "scene and camera moved by 1e6: the origin image", far,
             sphere_mesh(), 1e-5, "camera-relative positions in double: float only");
    moved.baseline = sphere_scene();
    out.push_back(std::move(moved));
}

void add_camera_and_output_cases(std::vector<ExtremeCase>& out, uint32_t max_side) {
    engine::SceneParams depth = sphere_scene();
    depth.camera.eye = {0.0, 0.5, 0.8};
    depth.camera.near_plane = 1e-4;
    depth.camera.far_plane = 1e6;
    out.push_back(make("near_1e-4_far_1e6", "torus (self-occluding) with near 1e-4, far 1e6", depth,
                       engine::make_torus(48, 24, 0.35f, 0.15f), 1e-4,
                       "float rounding only; D32 depth keeps the tube's occlusion"));
    engine::SceneParams hdr = sphere_scene();
    hdr.light.color = glm::dvec3(10.0);
    out.push_back(make("light_color_10", "HDR light colour 10 (float target keeps it)", hdr,
                       sphere_mesh(), 1e-3, "10x the light scales the float rounding 10x"));
    engine::SceneParams one = sphere_scene();
    one.width = 1;
    one.height = 1;
    out.push_back(
        make("image_1x1", "a 1x1 image", one, sphere_mesh(), 1e-4, "float rounding only"));
    engine::SceneParams wide = sphere_scene();
    wide.width = max_side;
    wide.height = 2;
    wide.camera.fov_deg = 0.02;  // the sphere is about as wide as the image at aspect max/2
    out.push_back(make("image_max_width", "the device's maximum width x 2", wide, sphere_mesh(),
                       1e-4, "float rounding only"));
}

}  // namespace

std::vector<ExtremeCase> extreme_cases(uint32_t max_image_side) {
    std::vector<ExtremeCase> out;
    add_shininess_cases(out);
    add_light_and_eye_cases(out);
    add_mesh_cases(out);
    add_transform_cases(out);
    add_camera_and_output_cases(out, max_image_side);
    return out;
}

ExtremeCase extreme_case(const std::string& name, uint32_t max_image_side) {
    for (ExtremeCase& c : extreme_cases(max_image_side)) {
        if (c.name == name) {
            return std::move(c);
        }
    }
    assert(false && "extreme_case: no case of that name");
    return {};
}

engine::Result<engine::ImageRgba32f> render_mesh(const engine::Context& context,
                                                 const engine::SceneParams& params,
                                                 const engine::Mesh& mesh) {
    engine::SceneParams p = params;
    p.mesh.kind = engine::MeshKind::kObj;
    p.mesh.obj_path = "vkshade-extreme-case";  // names the loader's mesh; never opened
    auto shared = std::make_shared<const engine::Mesh>(mesh);
    auto renderer = engine::OffscreenRenderer::create(
        context, engine::ColorFormat::kRgba32f, p.width, p.height, 1,
        [shared](const engine::MeshParams&) -> engine::Result<engine::Mesh> { return *shared; });
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    return renderer->render_rgba32f(p);
}

engine::Result<ExtremeResult> run_extreme_case(const engine::Context& context, const ExtremeCase& c,
                                               ExtremeImages* images) {
    auto actual = render_mesh(context, c.params, c.mesh);
    if (!actual) {
        return std::unexpected(actual.error());
    }
    engine::ImageRgba32f expected;
    engine::ReferenceImage ref;
    if (c.baseline) {
        auto base = render_mesh(context, *c.baseline, c.mesh);
        if (!base) {
            return std::unexpected(base.error());
        }
        expected = std::move(*base);
        ref = engine::render_reference(*c.baseline, c.mesh);
    } else {
        ref = engine::render_reference(c.params, c.mesh);
        expected = ref.color;
    }
    ExtremeResult r;
    r.name = c.name;
    r.what = c.what;
    r.tolerance = c.tolerance;
    r.allowed_fraction = c.allowed_fraction;
    r.against_baseline = c.baseline.has_value();
    r.non_finite = engine::count_non_finite(*actual);
    r.masked_fraction = ref.masked_fraction();
    const engine::ImageErrorStats stats = engine::compare_images(*actual, expected, ref.mask);
    r.max_error = stats.max_abs;
    uint64_t over = 0;
    for (size_t i = 0; i < actual->pixels.size(); ++i) {
        if (ref.mask[i] == 0) {
            const glm::vec4 d = glm::abs(actual->pixels[i] - expected.pixels[i]);
            over += double(std::max({d.r, d.g, d.b})) > c.tolerance ? 1u : 0u;
        }
    }
    r.frac_over_tolerance = stats.compared > 0 ? double(over) / double(stats.compared) : 0.0;
    r.pass = r.non_finite == 0 && r.frac_over_tolerance <= c.allowed_fraction;
    if (images != nullptr) {
        *images = {std::move(*actual), std::move(expected), std::move(ref.mask)};
    }
    return r;
}

std::vector<RefusedInput> refused_inputs() {
    std::vector<RefusedInput> out;
    // Strengths, colours, sizes, counts, distances: NaN, infinity and negative values.
    for (const char* flag :
         {"--ambient", "--diffuse", "--specular", "--shininess", "--fov", "--near", "--far",
          "--fps", "--lamp-size", "--sphere-rings", "--sphere-segments", "--torus-rings",
          "--torus-segments", "--frames", "--gpu"}) {
        for (const char* v : {"nan", "inf", "-1"}) {
            out.push_back({flag, v});
        }
    }
    for (const char* flag : {"--object-color", "--light-color", "--clear-color"}) {
        for (const char* v : {"nan,0,0", "0,inf,0", "0,0,-1"}) {
            out.push_back({flag, v});
        }
    }
    for (const char* v : {"nan,0.1", "0.3,inf", "-0.3,0.1"}) {
        out.push_back({"--torus-radii", v});
    }
    for (const char* v : {"nanx600", "800xinf", "-800x600"}) {
        out.push_back({"--size", v});
    }
    // Signed values: NaN and infinity only (a negative position or scale means something).
    for (const char* flag :
         {"--light-pos", "--camera-pos", "--camera-target", "--camera-up", "--translate"}) {
        for (const char* v : {"nan,0,0", "0,inf,0", "0,0,-inf"}) {
            out.push_back({flag, v});
        }
    }
    for (const char* v : {"nan", "inf", "1,nan,1"}) {
        out.push_back({"--scale", v});
    }
    for (const char* v : {"nan", "-inf"}) {
        out.push_back({"--light-speed", v});
    }
    for (const char* v : {"nan:0,1,0", "inf:0,1,0", "30:0,nan,0"}) {
        out.push_back({"--rotate", v});
    }
    return out;
}

RefusalResult check_refusal(const RefusedInput& input) {
    std::vector<const char*> argv{"vkshade", input.flag.c_str(), input.value.c_str()};
    if (input.flag != "--frames") {
        argv.insert(argv.end(), {"--frames", "1"});
    }
    const auto parsed = parse_options(static_cast<int>(argv.size()), argv.data());
    return RefusalResult{input, !parsed.has_value(), parsed ? "" : parsed.error().message};
}

std::vector<RefusedInput> accepted_negative_inputs() {
    return {{"--light-pos", "-1,-2,-3"}, {"--camera-pos", "-1,0.5,-3"}, {"--translate", "-1,-1,-1"},
            {"--scale", "-1,1,1"},       {"--rotate", "-30:0,1,0"},     {"--light-speed", "-2"},
            {"--camera-up", "0,-1,0"}};
}

}  // namespace app
