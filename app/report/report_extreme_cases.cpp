// app/report/report_extreme_cases.cpp — the stiff and extreme cases themselves: scenes at the
// edges of the input space, each with its tolerance and where that comes from.
//
// Tolerances: the GPU computes in float what the reference computes in double, ~1e-7 relative per
// operation; tests/gpu/test_reference_match.cpp measured 6e-6 on a smooth sphere and allows 1e-4.
// Cases that amplify float rounding (a huge exponent, a point next to the light) say by how much.
#include <glm/geometric.hpp>

#include <cassert>
#include <string>
#include <utility>
#include <vector>

#include "app/report/report_extreme.h"
#include "engine/scene/teapot.h"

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

/// The north pole of the sphere seen from straight above with the light at the eye: v = l = n
/// there, so the specular peak (ks) sits on the pole vertex, in view in both modes, and the field
/// of view `fov_deg` zooms in until the lobe covers tens of pixels.
engine::SceneParams pole_highlight_scene(Shading shading, double fov_deg) {
    engine::SceneParams p = sphere_scene(shading);
    p.camera.eye = {0.0, 1.5, 0.0};
    p.camera.target = {0.0, 0.0, 0.0};
    p.camera.up = {0.0, 0.0, -1.0};
    p.camera.fov_deg = fov_deg;
    p.light.position = p.camera.eye;
    p.light.draw_lamp = false;
    return p;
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

// A huge exponent amplifies float's ~6e-8 in v.r by s near the peak (d(x^s)/dx = s): these look
// at the highlight itself, zoomed so its lobe spans tens of pixels, and require it on screen
// (min_peak). Tolerances are 2 to 4 times the error measured on lavapipe.
void add_sharp_highlight_cases(std::vector<ExtremeCase>& out) {
    struct Sharp {
        const char* name;
        double value;
        double fov_deg;
        double tolerance[2];  // Phong, Gouraud
        const char* why;
    };
    const Sharp sharp[] = {
        {"shininess_1e4",
         1e4,
         2.0,
         {3e-3, 5e-6},
         "s = 1e4 turns float's 6e-8 in v.r into 6e-4 of the peak; measured 1.06e-3 (Phong) and "
         "1.7e-6 (Gouraud, whose peak is computed at the pole vertex itself)"},
        {"shininess_1e6",
         1e6,
         0.2,
         {0.2, 2e-6},
         "s = 1e6 turns float's 6e-8 in v.r into 6% of the peak per step: measured 0.090 (Phong, "
         "float's limit, not a bug) and 4.8e-7 (Gouraud)"},
    };
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        for (const Sharp& s : sharp) {
            engine::SceneParams p = pole_highlight_scene(shading, s.fov_deg);
            p.material.shininess = s.value;
            ExtremeCase c =
                make(std::string(s.name) + suffix(shading),
                     std::string("shininess ") + (s.name + 10) + ", on its highlight", p,
                     sphere_mesh(), s.tolerance[shading == Shading::kPhong ? 0 : 1], s.why);
            // ambient + diffuse + at least half the specular peak (ks = 0.5) at the brightest.
            c.min_peak = 0.1 + 1.0 + 0.25;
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
        // Smooth normals under a mirror: the teapot is not symmetric in x (spout and handle), so
        // inward normals or culled front faces cannot look like the unmirrored image.
        engine::SceneParams t = sphere_scene(shading);
        t.camera.eye = {1.2, 1.0, 1.6};
        t.transform.scale = {-1.0, 1.0, 1.0};
        t.transform.rotate_deg = 30.0;
        t.transform.rotate_axis = {0.0, 1.0, 0.0};
        t.light.draw_lamp = false;
        out.push_back(make(std::string("mirrored_smooth") + suffix(shading),
                           "teapot (smooth normals) mirrored in x and turned: outward normals", t,
                           engine::make_teapot(4), 1e-4, "smooth normals: float rounding only"));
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
    add_sharp_highlight_cases(out);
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

}  // namespace app
