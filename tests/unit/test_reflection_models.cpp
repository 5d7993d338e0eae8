// tests/unit/test_reflection_models.cpp — the reflection model (Phong, Blinn-Phong), the specular
// tint and flat shading in the C++ reference, and the flags and scene keys that choose them.
//
// The values are worked out by hand at points where the vectors are known; the exponent relation
// (Blinn-Phong's n ≈ 4 · Phong's for the same highlight size, docs/lighting.md) is measured on the
// reference's sphere.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "app/scene_io/scene_file.h"
#include "app/scene_io/scene_json.h"
#include "engine/reference/reference_renderer.h"
#include "engine/scene/lighting.h"
#include "engine/scene/mesh.h"

namespace engine {
namespace {

// A surface facing +z at the origin, lit from `light`, seen from `eye`, specular only.
LightingInputs specular_only(const glm::dvec3& light, const glm::dvec3& eye, LightingModel model) {
    LightingInputs in{};
    in.position = {0.0, 0.0, 0.0};
    in.normal = {0.0, 0.0, 1.0};
    in.light_pos = light;
    in.view_pos = eye;
    in.light_color = {1.0, 1.0, 1.0};
    in.object_color = {1.0, 0.5, 0.25};
    in.material = Material{0.0, 0.0, 1.0, 8.0};
    in.model = model;
    return in;
}

TEST(ReflectionModels, BlinnPhongUsesTheHalfVectorsAngleToTheNormal) {
    // Light 60° from the normal on one side, eye 20° on the other: r is 60° from n on the eye's
    // side, 40° from v; h bisects l and v, 20° from n.
    const double pi = std::acos(-1.0);
    const auto dir = [&](double deg) {
        return glm::dvec3(std::sin(deg * pi / 180.0), 0.0, std::cos(deg * pi / 180.0));
    };
    const LightingInputs phong =
        specular_only(10.0 * dir(-60.0), 10.0 * dir(20.0), LightingModel::kPhong);
    LightingInputs blinn = phong;
    blinn.model = LightingModel::kBlinnPhong;
    const Terms specular{.ambient = false, .diffuse = false, .specular = true};
    EXPECT_NEAR(phong_terms(phong, specular).x, std::pow(std::cos(40.0 * pi / 180.0), 8.0), 1e-12);
    EXPECT_NEAR(phong_terms(blinn, specular).x, std::pow(std::cos(20.0 * pi / 180.0), 8.0), 1e-12);
    const glm::dvec3 h = halfway_vector(dir(-60.0), dir(20.0));
    EXPECT_NEAR(glm::length(h), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(h, dir(-20.0)), 1.0, 1e-12);
}

TEST(ReflectionModels, TheHalfVectorOfOppositeDirectionsIsZeroNotNan) {
    const glm::dvec3 h = halfway_vector({0.0, 0.0, 1.0}, {0.0, 0.0, -1.0});
    EXPECT_EQ(h, glm::dvec3(0.0));
    EXPECT_EQ(specular_power(0.0, 32.0), 0.0);
}

TEST(ReflectionModels, BlinnPhongHasNoHighlightWhereTheLightIsBehindTheSurface) {
    LightingInputs in =
        specular_only({0.0, 1.0, -0.1}, {0.0, -1.0, 0.5}, LightingModel::kBlinnPhong);
    EXPECT_EQ(phong_reflection(in), glm::dvec3(0.0));  // n·l < 0, although n·h > 0
    in.light_pos = in.position;  // a light on the surface shines along the normal
    in.view_pos = {0.0, 0.0, 2.0};
    EXPECT_NEAR(phong_reflection(in).x, 1.0, 1e-12);
}

TEST(ReflectionModels, TheLightTintLeavesTheObjectColourOutOfTheHighlight) {
    LightingInputs in = specular_only({0.0, 0.0, 5.0}, {0.0, 0.0, 3.0}, LightingModel::kPhong);
    in.material = Material{0.1, 0.6, 0.5, 32.0};
    in.light_color = {0.9, 0.8, 1.0};
    // Head-on: n·l = 1, v·r = 1, so ambient 0.1, diffuse 0.6 and specular 0.5 in full.
    const glm::dvec3 object = phong_reflection(in);
    in.tint = SpecularTint::kLight;
    const glm::dvec3 light = phong_reflection(in);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(object[c], 1.2 * in.light_color[c] * in.object_color[c], 1e-12);
        EXPECT_NEAR(light[c],
                    0.7 * in.light_color[c] * in.object_color[c] + 0.5 * in.light_color[c], 1e-12);
    }
}

// Pixels of the reference sphere whose specular term is above half its peak: the highlight's
// size.
size_t highlight_pixels(LightingModel model, double shininess) {
    SceneParams p;
    p.mesh.kind = MeshKind::kSphere;
    p.mesh.sphere_rings = 64;
    p.mesh.sphere_segments = 128;
    p.light.draw_lamp = false;
    p.light.position = {1.2, 1.0, 2.0};
    p.material = Material{0.0, 0.0, 1.0, shininess};
    p.lighting = model;
    p.specular_tint = SpecularTint::kLight;  // the term itself, white
    p.clear_color = {0.0, 0.0, 0.0};
    p.width = 400;
    p.height = 300;
    auto mesh = make_mesh(p.mesh);
    EXPECT_TRUE(mesh.has_value());
    const ReferenceImage image = render_reference(p, *mesh);
    float peak = 0.0f;
    for (const glm::vec4& c : image.color.pixels) {
        peak = std::max(peak, c.r);
    }
    return static_cast<size_t>(
        std::count_if(image.color.pixels.begin(), image.color.pixels.end(),
                      [&](const glm::vec4& c) { return c.r > 0.5f * peak; }));
}

// The usual rule: Blinn-Phong needs about 4 times Phong's exponent for the same highlight (h is
// half as far from n as r is from v, and cos^4n(θ/2) ≈ cos^n(θ) for small θ).
TEST(ReflectionModels, BlinnPhongAtFourTimesTheExponentMatchesPhongsHighlightSize) {
    const size_t phong = highlight_pixels(LightingModel::kPhong, 32.0);
    const size_t blinn_same = highlight_pixels(LightingModel::kBlinnPhong, 32.0);
    const size_t blinn_four = highlight_pixels(LightingModel::kBlinnPhong, 128.0);
    std::printf(
        "highlight pixels above half peak: phong n=32 %zu, blinn n=32 %zu, blinn n=128 %zu\n",
        phong, blinn_same, blinn_four);
    ASSERT_GT(phong, 100u);
    EXPECT_GT(blinn_same, 3 * phong) << "the same exponent gives Blinn-Phong a far wider lobe";
    EXPECT_NEAR(static_cast<double>(blinn_four) / static_cast<double>(phong), 1.0, 0.25);
}

// Flat shading lights each triangle once, at its first vertex: on the default cube seen head-on
// the front face's two triangles are each one colour, that of their first vertex.
TEST(ReflectionModels, FlatShadingGivesEachTriangleItsFirstVertexsColour) {
    SceneParams p;
    p.shading = Shading::kFlat;
    p.light.draw_lamp = false;
    p.width = 201;
    p.height = 151;
    const Mesh cube = make_cube();
    const ReferenceImage flat = render_reference(p, cube);
    p.shading = Shading::kGouraud;
    const ReferenceImage gouraud = render_reference(p, cube);
    std::vector<glm::vec4> colours;
    for (size_t i = 0; i < flat.color.pixels.size(); ++i) {
        if (flat.patch[i] >= 0 && flat.mask[i] == 0 &&
            std::find(colours.begin(), colours.end(), flat.color.pixels[i]) == colours.end()) {
            colours.push_back(flat.color.pixels[i]);
        }
    }
    EXPECT_EQ(colours.size(), 2u) << "one colour per triangle of the front face";
    EXPECT_NE(flat.color.pixels, gouraud.color.pixels);
}

}  // namespace
}  // namespace engine

namespace {

engine::Result<app::Options> parse(std::initializer_list<const char*> args) {
    std::vector<const char*> argv = {"vkshade"};
    argv.insert(argv.end(), args.begin(), args.end());
    return app::parse_options(static_cast<int>(argv.size()), argv.data());
}

TEST(ReflectionModelFlags, TheFlagsSetBothAxesAndTheTint) {
    const auto o = parse({"--lighting", "blinn-phong", "--shading", "flat", "--specular-tint",
                          "light", "--frames", "1"});
    ASSERT_TRUE(o.has_value()) << o.error().message;
    EXPECT_EQ(o->scene.lighting, engine::LightingModel::kBlinnPhong);
    EXPECT_EQ(o->scene.shading, engine::Shading::kFlat);
    EXPECT_EQ(o->scene.specular_tint, engine::SpecularTint::kLight);
    const engine::SceneParams defaults;
    EXPECT_EQ(defaults.lighting, engine::LightingModel::kPhong);
    EXPECT_EQ(defaults.specular_tint, engine::SpecularTint::kObject);
}

TEST(ReflectionModelFlags, AnUnknownNameIsRefusedWithOneLineNamingTheFlag) {
    for (const auto& [flag, names] : {std::pair{"--lighting", "phong or blinn-phong"},
                                      std::pair{"--specular-tint", "object or light"},
                                      std::pair{"--shading", "phong, gouraud or flat"}}) {
        const auto o = parse({flag, "blinn"});
        ASSERT_FALSE(o.has_value()) << flag;
        const std::string& message = o.error().message;
        EXPECT_EQ(o.error().kind, engine::Error::Kind::kInvalidInput);
        EXPECT_NE(message.find(flag), std::string::npos) << message;
        EXPECT_NE(message.find(names), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(ReflectionModelFlags, TheSceneFileKeysRoundTrip) {
    engine::SceneParams p;
    p.lighting = engine::LightingModel::kBlinnPhong;
    p.shading = engine::Shading::kFlat;
    p.specular_tint = engine::SpecularTint::kLight;
    const nlohmann::json doc = app::scene_to_json(p);
    EXPECT_EQ(doc["lighting"], "blinn-phong");
    EXPECT_EQ(doc["shading"], "flat");
    EXPECT_EQ(doc["specular_tint"], "light");
    const auto read = app::parse_scene_json(doc.dump(), "scene.json", "/scenes", {});
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(read->lighting, p.lighting);
    EXPECT_EQ(read->shading, p.shading);
    EXPECT_EQ(read->specular_tint, p.specular_tint);
    const auto bad =
        app::parse_scene_json(R"({"lighting": "lambert"})", "scene.json", "/scenes", {});
    ASSERT_FALSE(bad.has_value());
    EXPECT_NE(bad.error().message.find("lighting"), std::string::npos) << bad.error().message;
}

}  // namespace
