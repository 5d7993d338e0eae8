// tests/gpu/test_terms_reference.cpp — each lighting term alone (`--terms`, issue 23.1) on the
// GPU equals the C++ reference, the terms alone add up to the full image, and a left-out term is
// compiled out of the pipeline.
//
// Every non-empty subset of {ambient, diffuse, specular} (7) on the cube, the sphere and a
// rotated, non-uniformly scaled, mirrored sphere, shaded flat, Gouraud and Phong with the Phong
// and the Blinn-Phong model (lighting x shading x terms), in RGBA32F against
// the reference with the tolerances of tests/gpu/test_reference_match.cpp and
// test_transformed_reference.cpp: a term alone has at most the float error of the full model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "engine/rendering/offscreen.h"
#include "engine/rendering/pipelines.h"
#include "engine/scene/mesh.h"
#include "engine/scene/terms.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::Shading;
using engine::Terms;

enum class Shape { kCube, kSphere, kTransformedSphere };

struct TermsCase {
    Shape shape;
    Shading shading;
    engine::LightingModel lighting = engine::LightingModel::kPhong;
};

const char* shape_name(Shape shape) {
    switch (shape) {
        case Shape::kCube:
            return "cube";
        case Shape::kSphere:
            return "sphere";
        case Shape::kTransformedSphere:
            return "transformed_sphere";
    }
    return "?";
}

/// The tolerance of the full model for the case (the measured float error is in the two files
/// the header names): the cube's flat faces 1e-5, the sphere's highlight 1e-4, the transformed
/// sphere 2e-5 (1e-4 with Blinn-Phong, whose Gouraud highlight differs by up to 3.6e-5,
/// tests/gpu/test_shading_axes.cpp).
double tolerance(const TermsCase& c) {
    if (c.shape == Shape::kCube) {
        return 1e-5;
    }
    return c.shape == Shape::kSphere || c.lighting == engine::LightingModel::kBlinnPhong ? 1e-4
                                                                                         : 2e-5;
}

/// Three faces of the cube, the sphere's highlight; no lamp, so every lit pixel is the object's.
engine::SceneParams scene(const TermsCase& c) {
    engine::SceneParams p;
    p.shading = c.shading;
    p.lighting = c.lighting;
    p.mesh.kind = c.shape == Shape::kCube ? engine::MeshKind::kCube : engine::MeshKind::kSphere;
    p.mesh.sphere_rings = 16;
    p.mesh.sphere_segments = 32;
    if (c.shape == Shape::kTransformedSphere) {
        p.transform.translate = {0.1, -0.05, 0.2};
        p.transform.rotate_deg = 35.0;
        p.transform.rotate_axis = {1.0, 2.0, 3.0};
        p.transform.scale = {1.4, -0.7, 0.9};
    }
    p.camera.eye = {1.5, 1.8, 2.6};
    p.light.position = {0.6, 0.5, 1.5};
    p.light.draw_lamp = false;
    p.width = 200;
    p.height = 150;
    return p;
}

/// The 7 non-empty subsets of the three terms.
std::vector<Terms> every_subset() {
    std::vector<Terms> subsets;
    for (unsigned bits = 1; bits < 8; ++bits) {
        subsets.push_back(Terms{(bits & 1u) != 0, (bits & 2u) != 0, (bits & 4u) != 0});
    }
    return subsets;
}

/// The reference's mask with the background added: there the clear colour is not a term.
std::vector<uint8_t> object_mask(const engine::ReferenceImage& ref) {
    std::vector<uint8_t> mask = ref.mask;
    for (size_t i = 0; i < mask.size(); ++i) {
        if (ref.patch[i] < 0) {
            mask[i] = 1;
        }
    }
    return mask;
}

engine::ImageRgba32f sum(const std::vector<engine::ImageRgba32f>& images) {
    engine::ImageRgba32f total = images.front();
    for (size_t k = 1; k < images.size(); ++k) {
        for (size_t i = 0; i < total.pixels.size(); ++i) {
            total.pixels[i] += images[k].pixels[i];
        }
    }
    for (glm::vec4& p : total.pixels) {
        p.a = 1.0f;
    }
    return total;
}

class TermsReference : public GpuTest, public ::testing::WithParamInterface<TermsCase> {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        params_ = scene(GetParam());
        auto mesh = engine::make_mesh(params_.mesh);
        ASSERT_TRUE(mesh.has_value());
        mesh_ = std::move(*mesh);
    }
    engine::SceneParams with(Terms terms) const {
        engine::SceneParams p = params_;
        p.terms = terms;
        return p;
    }

    engine::SceneParams params_;
    engine::Mesh mesh_;
};

TEST_P(TermsReference, EverySubsetOfTermsOnTheGpuEqualsTheReference) {
    const double tol = tolerance(GetParam());
    // Flat shading masks a band along every triangle's edge, where its colour steps.
    const double masked = GetParam().shading == Shading::kFlat ? 0.15 : 0.05;
    for (const Terms& terms : every_subset()) {
        const engine::SceneParams p = with(terms);
        const engine::ReferenceImage expected = engine::render_reference(p, mesh_);
        const engine::ImageRgba32f actual = render_float(p);
        EXPECT_LT(expected.masked_fraction(), masked);
        expect_images_near(actual, expected.color, expected.mask, tol, engine::to_string(terms));
    }
}

/// The mask of the sums: the reference's. Flat shading's reference masks a band along every
/// triangle edge, which leaves few pixels of a small sphere: its sums are masked like the same
/// scene's Gouraud image (silhouettes), and the GPU's sum is compared with the GPU's own full
/// image, whose triangles cover the same pixels.
std::vector<uint8_t> sum_mask(engine::SceneParams p, const engine::Mesh& mesh) {
    if (p.shading == Shading::kFlat) {
        p.shading = Shading::kGouraud;
    }
    return object_mask(engine::render_reference(p, mesh));
}

TEST_P(TermsReference, TheTermsAloneAddUpToTheFullImage) {
    const engine::ReferenceImage full = engine::render_reference(params_, mesh_);
    const std::vector<uint8_t> mask = sum_mask(params_, mesh_);
    const bool flat = params_.shading == Shading::kFlat;
    std::vector<engine::ImageRgba32f> reference_terms, gpu_terms;
    for (const Terms& alone :
         {Terms{true, false, false}, Terms{false, true, false}, Terms{false, false, true}}) {
        reference_terms.push_back(engine::render_reference(with(alone), mesh_).color);
        gpu_terms.push_back(render_float(with(alone)));
    }
    // In the reference the sum is exact up to the float storage of each image (~1e-7 of values
    // up to ~1.5); the GPU's three images carry the float error of three renders.
    expect_images_near(sum(reference_terms), full.color, mask, 1e-6, "reference sum");
    expect_images_near(sum(gpu_terms), flat ? render_float(params_) : full.color, mask,
                       3 * tolerance(GetParam()), "gpu sum");
    const size_t lit = static_cast<size_t>(std::count(mask.begin(), mask.end(), uint8_t{0}));
    EXPECT_GT(lit, size_t{1000}) << "the object covers a good part of the view";
}

TEST_P(TermsReference, InEightBitsTheTermsAddUpWhereNothingSaturates) {
    // Each 8-bit term is rounded once (±0.5 LSB), the full image once: the sum is within 2 LSB
    // wherever the full image is below 255 in that channel (a saturated channel clips the sum).
    const engine::ImageRgba8 full = render_8bit(params_);
    std::vector<engine::ImageRgba8> alone;
    for (const Terms& t :
         {Terms{true, false, false}, Terms{false, true, false}, Terms{false, false, true}}) {
        alone.push_back(render_8bit(with(t)));
    }
    const std::vector<uint8_t> mask = sum_mask(params_, mesh_);
    int worst = 0;
    size_t compared = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
        for (size_t c = 0; c < 3; ++c) {
            const size_t b = 4 * i + c;
            if (mask[i] != 0 || full.bytes[b] == 255) {
                continue;
            }
            const int total = alone[0].bytes[b] + alone[1].bytes[b] + alone[2].bytes[b];
            worst = std::max(worst, std::abs(total - int{full.bytes[b]}));
            ++compared;
        }
    }
    std::printf("[ 8-bit sum ] %zu channels compared, worst %d LSB\n", compared, worst);
    EXPECT_GT(compared, mask.size() / 10);
    EXPECT_LE(worst, 2);
}

/// Every shape × shading frequency × reflection model.
std::vector<TermsCase> every_case() {
    std::vector<TermsCase> cases;
    for (const Shape shape : {Shape::kCube, Shape::kSphere, Shape::kTransformedSphere}) {
        for (const Shading shading : {Shading::kPhong, Shading::kGouraud, Shading::kFlat}) {
            for (const engine::LightingModel lighting :
                 {engine::LightingModel::kPhong, engine::LightingModel::kBlinnPhong}) {
                cases.push_back({shape, shading, lighting});
            }
        }
    }
    return cases;
}

INSTANTIATE_TEST_SUITE_P(Meshes, TermsReference, ::testing::ValuesIn(every_case()),
                         [](const ::testing::TestParamInfo<TermsCase>& param_info) {
                             std::string name = std::string(shape_name(param_info.param.shape)) +
                                                "_" + engine::to_string(param_info.param.shading) +
                                                "_" + engine::to_string(param_info.param.lighting);
                             std::ranges::replace(name, '-', '_');
                             return name;
                         });

class TermsAlone : public GpuTest {};

TEST_F(TermsAlone, AmbientOfTheDefaultCubeIsKaTimesLightTimesObjectColour) {
    engine::SceneParams p;  // the seed's scene
    p.width = 160;
    p.height = 120;
    p.terms = {true, false, false};
    const engine::ImageRgba32f image = render_float(p);
    auto mesh = engine::make_mesh(p.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ReferenceImage ref = engine::render_reference(p, *mesh);
    const glm::dvec3 expected = 0.1 * p.light.color * p.object_color;  // (0.1, 0.05, 0.031)
    size_t object_pixels = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        if (ref.patch[i] < 0 || ref.mask[i] != 0) {
            continue;
        }
        ++object_pixels;
        for (int c = 0; c < 3; ++c) {
            ASSERT_NEAR(image.pixels[i][c], expected[c], 1e-6) << "pixel " << i << " channel " << c;
        }
    }
    EXPECT_GT(object_pixels, image.pixels.size() / 10) << "the cube is in view";
    // 8 bits: 0.1·255 = 25.5, 0.05·255 = 12.75, 0.031·255 = 7.9; ±1 LSB for the rounding.
    const engine::ImageRgba8 bytes = render_8bit(p);
    const size_t centre = size_t{p.height / 2} * p.width + p.width / 2;
    ASSERT_GE(ref.patch[centre], 0) << "the cube covers the centre";
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(bytes.bytes[4 * centre + static_cast<size_t>(c)], expected[c] * 255.0, 1.0);
    }
}

TEST_F(TermsAlone, ALeftOutTermIsCompiledOutOfThePipeline) {
    auto renderer =
        engine::OffscreenRenderer::create(context(), engine::ColorFormat::kRgba8Unorm, 64, 48, 1);
    ASSERT_TRUE(renderer.has_value()) << renderer.error().message;
    engine::SceneParams p;
    p.width = 64;
    p.height = 48;
    for (const Terms& terms : every_subset()) {
        p.terms = terms;
        auto slot = renderer->submit(p, 0.0);
        ASSERT_TRUE(slot.has_value()) << slot.error().message;
        ASSERT_TRUE(renderer->wait(*slot).has_value());
        const uint32_t expected = (terms.ambient ? engine::kTermAmbient : 0u) |
                                  (terms.diffuse ? engine::kTermDiffuse : 0u) |
                                  (terms.specular ? engine::kTermSpecular : 0u);
        EXPECT_EQ(renderer->scene().object_key().terms, expected)
            << engine::describe(renderer->scene().object_key());
    }
    const auto& created = renderer->scene().pipelines().created();
    EXPECT_EQ(std::ranges::count_if(
                  created,
                  [](const engine::PipelineKey& k) { return k.program != engine::Program::kLamp; }),
              7)
        << "one object pipeline per subset";
}

}  // namespace
}  // namespace vkshade_test
