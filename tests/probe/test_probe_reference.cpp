// tests/probe/test_probe_reference.cpp — the CPU side of `vkshade probe`: the lighting model
// explained at a point (engine/scene/lighting_probe.h) gives the model's own values, and the
// reference at one pixel (reference_pixel) is the pixel of the full reference image.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <string>
#include <vector>

#include "engine/reference/reference_renderer.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/lighting.h"
#include "engine/scene/lighting_probe.h"
#include "engine/scene/mesh.h"
#include "tests/support/scene_flags.h"

namespace vkshade_test {
namespace {

using engine::ReferencePixel;

// Double arithmetic of the same values in a different order: far below anything a pixel shows.
constexpr double kSame = 1e-12;

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance,
                 const std::string& what) {
    EXPECT_LE(glm::length(a - b), tolerance)
        << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y
        << ", " << b.z << ")";
}

engine::LightingInputs inputs_at(const glm::dvec3& position, const glm::dvec3& normal) {
    engine::LightingInputs in;
    in.position = position;
    in.normal = normal;
    in.light_pos = glm::dvec3(1.2, 1.0, -1.0);  // the default light, the eye at the origin
    in.view_pos = glm::dvec3(0.0);
    in.light_color = glm::dvec3(1.0, 0.9, 0.8);
    in.object_color = glm::dvec3(1.0, 0.5, 0.31);
    in.material = engine::Material{0.1, 1.0, 0.5, 32.0};
    return in;
}

TEST(ExplainLighting, VectorsAreUnitAndFactorsGiveTheModelsTerms) {
    // Points on a lit face, near the highlight, grazing, and facing away (no diffuse, no
    // highlight), with normals that are not unit (as interpolated normals are).
    const std::vector<std::pair<glm::dvec3, glm::dvec3>> cases = {
        {{0.0, 0.0, -2.5}, {0.0, 0.0, 1.0}},
        {{0.3, 0.2, -2.5}, {0.1, 0.2, 0.8}},
        {{0.5, 0.1, -3.0}, {1.0, 0.0, 0.01}},
        {{-0.4, 0.0, -3.0}, {-2.0, 0.0, 0.0}},
        {{0.2, -0.5, -3.2}, {0.0, -0.5, 0.0}}};
    for (const auto& [p, n] : cases) {
        const engine::LightingInputs in = inputs_at(p, n);
        const engine::LightingExplained e = engine::explain_lighting(in);
        const std::string at = "at normal (" + std::to_string(n.x) + ", " + std::to_string(n.y) +
                               ", " + std::to_string(n.z) + ")";
        EXPECT_EQ(e.normal_interpolated, n) << at;
        EXPECT_NEAR(glm::length(e.normal), 1.0, kSame) << at;
        EXPECT_NEAR(glm::length(e.to_light), 1.0, kSame) << at;
        EXPECT_NEAR(glm::length(e.to_eye), 1.0, kSame) << at;
        EXPECT_NEAR(glm::length(e.reflected), 1.0, kSame) << at;
        expect_near(e.normal, n / glm::length(n), kSame, "N " + at);
        expect_near(e.to_light, glm::normalize(in.light_pos - p), kSame, "L " + at);
        expect_near(e.to_eye, glm::normalize(-p), kSame, "V " + at);
        // reflect(-L, N) written out: 2 (N·L) N − L.
        expect_near(e.reflected, 2.0 * glm::dot(e.normal, e.to_light) * e.normal - e.to_light,
                    kSame, "R " + at);
        EXPECT_NEAR(e.n_dot_l, glm::dot(e.normal, e.to_light), kSame) << at;
        EXPECT_NEAR(e.r_dot_v, glm::dot(e.reflected, e.to_eye), kSame) << at;
        const double factor = e.n_dot_l > 0.0 && e.r_dot_v > 0.0 ? std::pow(e.r_dot_v, 32.0) : 0.0;
        EXPECT_NEAR(e.specular_factor, factor, kSame) << at;
        expect_near(e.ambient, 0.1 * in.light_color, kSame, "ambient " + at);
        expect_near(e.diffuse, std::max(e.n_dot_l, 0.0) * in.light_color, kSame, "diffuse " + at);
        expect_near(e.specular, 0.5 * e.specular_factor * in.light_color, kSame, "specular " + at);
        expect_near(e.color, engine::phong_reflection(in), kSame, "colour " + at);
        expect_near(e.color, (e.ambient + e.diffuse + e.specular) * in.object_color, kSame,
                    "terms times object colour " + at);
    }
}

TEST(ExplainLighting, TheUnlitSideHasNoHighlightAndNoDiffuse) {
    const engine::LightingExplained e =
        engine::explain_lighting(inputs_at({-0.4, 0.0, -3.0}, {-1.0, 0.0, 0.0}));
    EXPECT_LT(e.n_dot_l, 0.0);
    EXPECT_EQ(e.specular_factor, 0.0);
    EXPECT_EQ(e.diffuse, glm::dvec3(0.0));
    EXPECT_EQ(e.specular, glm::dvec3(0.0));
    EXPECT_GT(e.ambient.x, 0.0);
}

// Three faces of the cube and the lamp in view; and the sphere, whose normals vary over a face.
const std::vector<std::vector<std::string>> kScenes = {
    {"--camera-pos", "1.5,1.8,2.6", "--light-pos", "0.6,0.5,1.5", "--size", "40x30"},
    {"--mesh", "sphere", "--camera-pos", "0.8,0.6,2.6", "--size", "40x30"}};

TEST(ReferencePixel, EveryPixelIsThePixelOfTheReferenceImageInBothModes) {
    for (const auto& scene : kScenes) {
        for (const char* shading : {"phong", "gouraud"}) {
            std::vector<std::string> flags = scene;
            flags.insert(flags.end(), {"--shading", shading});
            const engine::SceneParams params = scene_of(flags);
            auto mesh = engine::make_mesh(params.mesh);
            ASSERT_TRUE(mesh.has_value());
            const engine::FrameDesc frame = engine::describe_frame(params, *mesh, 0.0);
            const engine::ReferenceImage image = engine::render_reference(frame, *mesh);
            int object = 0, lamp = 0;
            for (uint32_t y = 0; y < params.height; ++y) {
                for (uint32_t x = 0; x < params.width; ++x) {
                    const ReferencePixel p = engine::reference_pixel(frame, *mesh, x, y);
                    const std::string at = flags.front() + " " + shading + " (" +
                                           std::to_string(x) + ", " + std::to_string(y) + ")";
                    EXPECT_EQ(glm::vec4(glm::dvec4(p.color, 1.0)), image.color.at(x, y)) << at;
                    const int32_t patch = image.patch[size_t{y} * params.width + x];
                    const ReferencePixel::Hit hit =
                        patch == engine::kBackgroundPatch ? ReferencePixel::Hit::kBackground
                        : patch == engine::kLampPatch     ? ReferencePixel::Hit::kLamp
                                                          : ReferencePixel::Hit::kObject;
                    EXPECT_EQ(p.hit, hit) << at;
                    if (p.hit != ReferencePixel::Hit::kObject) {
                        lamp += p.hit == ReferencePixel::Hit::kLamp ? 1 : 0;
                        continue;
                    }
                    ++object;
                    EXPECT_EQ(static_cast<int32_t>(mesh->patch_ids[p.triangle]), patch) << at;
                    // The terms add up to the pixel: Gouraud's interpolated ones too.
                    expect_near((p.ambient + p.diffuse + p.specular) * p.inputs.object_color,
                                p.color, 1e-12, "terms " + at);
                }
            }
            EXPECT_GT(object, 100) << flags.front();
            if (flags.front() == "--camera-pos") {
                EXPECT_GT(lamp, 0) << "the lamp is in view";
            }
        }
    }
}

TEST(ReferencePixel, GouraudTermsAreTheVerticesNotThePixels) {
    // The highlight centred inside a face, which Gouraud loses (README): at Phong's brightest
    // specular pixel, Gouraud's interpolated specular term is a fraction of it.
    const std::vector<std::string> flags = {"--scale",   "2",           "--camera-pos",
                                            "0.8,0.6,4", "--light-pos", "0,0,3",
                                            "--no-lamp", "--size",      "80x60"};
    const auto frame_of = [&](const char* shading, engine::Mesh& mesh) {
        std::vector<std::string> f = flags;
        f.insert(f.end(), {"--shading", shading});
        const engine::SceneParams params = scene_of(f);
        mesh = *engine::make_mesh(params.mesh);
        return engine::describe_frame(params, mesh, 0.0);
    };
    engine::Mesh mesh;
    const engine::FrameDesc phong = frame_of("phong", mesh);
    ReferencePixel brightest;
    uint32_t bx = 0, by = 0;
    for (uint32_t y = 0; y < phong.height; ++y) {
        for (uint32_t x = 0; x < phong.width; ++x) {
            const ReferencePixel p = engine::reference_pixel(phong, mesh, x, y);
            if (p.hit == ReferencePixel::Hit::kObject && p.specular.x > brightest.specular.x) {
                brightest = p;
                bx = x;
                by = y;
            }
        }
    }
    const engine::FrameDesc gouraud = frame_of("gouraud", mesh);
    const ReferencePixel g = engine::reference_pixel(gouraud, mesh, bx, by);
    ASSERT_EQ(g.hit, ReferencePixel::Hit::kObject);
    EXPECT_GT(brightest.specular.x, 0.45) << "Phong: ks = 0.5 at the highlight's centre";
    EXPECT_LT(g.specular.x, 0.5 * brightest.specular.x) << "Gouraud: lost between the vertices";
    expect_near(g.ambient, brightest.ambient, kSame, "ambient is the same everywhere");
}

}  // namespace
}  // namespace vkshade_test
