// tests/accuracy/test_extreme_cases.cpp — stiff and extreme inputs: the float output stays finite
// and matches the C++ reference within each case's stated tolerance, or the input is refused.
//
// The cases themselves (scene, mesh, tolerance and why) live in app/report/report_extreme.cpp, so
// the report's table and these tests cannot disagree; the tests below them check the properties a
// reference comparison alone does not show.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "app/cli/options.h"
#include "app/report/report_extreme.h"
#include "engine/reference/reference_renderer.h"
#include "tests/support/gpu_fixture.h"

namespace app {
// Test names and failure messages show the flag and value instead of the struct's bytes.
void PrintTo(const RefusedInput& input, std::ostream* os) {
    *os << input.flag << " " << input.value;
}
}  // namespace app

namespace vkshade_test {
namespace {

class ExtremeCase : public GpuTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(ExtremeCase, StaysFiniteAndMatchesWithinItsTolerance) {
    const app::ExtremeCase c =
        app::extreme_case(GetParam(), context().device_info().max_image_dimension_2d);
    app::ExtremeImages images;
    auto result = app::run_extreme_case(context(), c, &images);
    ASSERT_TRUE(result.has_value()) << result.error().message;
    std::printf("[ %s ] max error %.3e (tolerance %.0e: %s), %.3f%% above, masked %.3f\n",
                c.name.c_str(), result->max_error, c.tolerance, c.why.c_str(),
                100.0 * result->frac_over_tolerance, result->masked_fraction);
    EXPECT_EQ(result->non_finite, 0u) << "NaN or infinity in the float output";
    EXPECT_LE(result->frac_over_tolerance, c.allowed_fraction)
        << "max error " << result->max_error << " against tolerance " << c.tolerance;
    EXPECT_LT(result->masked_fraction, 0.2) << "the silhouette band may not hide the image";
    if (!result->pass) {
        ADD_FAILURE() << "images written to "
                      << save_failure_images(images.actual, images.expected, images.mask);
    }
}

std::vector<std::string> case_names() {
    std::vector<std::string> names;
    for (const app::ExtremeCase& c : app::extreme_cases()) {
        names.push_back(c.name);
    }
    return names;
}

INSTANTIATE_TEST_SUITE_P(Cases, ExtremeCase, ::testing::ValuesIn(case_names()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                             std::string name = param_info.param;
                             std::replace(name.begin(), name.end(), '-', 'm');
                             return name;
                         });

class ExtremeProperty : public GpuTest {};

TEST_F(ExtremeProperty, LightBehindAFaceLeavesExactlyTheAmbientTerm) {
    for (const char* name : {"light_behind_face_phong", "light_behind_face_gouraud"}) {
        const app::ExtremeCase c = app::extreme_case(name);
        auto image = app::render_mesh(context(), c.params, c.mesh);
        ASSERT_TRUE(image.has_value());
        const engine::ReferenceImage ref = engine::render_reference(c.params, c.mesh);
        const glm::dvec3 ambient =
            c.params.material.ambient * c.params.light.color * c.params.object_color;
        uint64_t plane_pixels = 0;
        for (size_t i = 0; i < image->pixels.size(); ++i) {
            if (ref.patch[i] != 0 || ref.mask[i] != 0) {
                continue;  // background, lamp or their edge
            }
            ++plane_pixels;
            for (int ch = 0; ch < 3; ++ch) {  // float rounding of ka · colour only
                ASSERT_NEAR(double(image->pixels[i][ch]), ambient[ch], 1e-6) << name;
            }
        }
        EXPECT_GT(plane_pixels, 1000u) << name << ": the plane must fill much of the image";
    }
}

/// Sum over the image of R+G+B minus that of the same scene without specular: the highlight's
/// energy.
double highlight_energy(const engine::ImageRgba32f& with, const engine::ImageRgba32f& without) {
    return total_brightness(with) - total_brightness(without);
}

TEST_F(ExtremeProperty, SubPixelHighlightAtShininess1e6IsPresentWithTheReferencesEnergy) {
    // The light at the eye on the view axis, an odd image size: the highlight's peak lies on the
    // centre pixel, on the sphere's vertex at (0, 0, 0.5). Its half-width (~1e-3 rad) is far
    // below one pixel (~1e-2 rad of normal here), so point sampling sees it at that pixel only.
    engine::SceneParams p;
    p.camera.eye = {0.0, 0.0, 1.5};
    p.light.position = p.camera.eye;
    p.light.draw_lamp = false;
    p.material.shininess = 1e6;
    p.width = 101;
    p.height = 101;
    const engine::Mesh mesh = engine::make_sphere(24, 48, 0.5f);
    auto gpu = app::render_mesh(context(), p, mesh);
    engine::SceneParams no_spec = p;
    no_spec.material.specular = 0.0;
    auto gpu_no_spec = app::render_mesh(context(), no_spec, mesh);
    ASSERT_TRUE(gpu.has_value() && gpu_no_spec.has_value());
    const engine::ReferenceImage ref = engine::render_reference(p, mesh);
    const engine::ReferenceImage ref_no_spec = engine::render_reference(no_spec, mesh);

    EXPECT_EQ(engine::count_non_finite(*gpu), 0u);
    const double peak = double(gpu->at(50, 50).r - gpu_no_spec->at(50, 50).r);
    const double ref_peak = double(ref.color.at(50, 50).r - ref_no_spec.color.at(50, 50).r);
    EXPECT_GT(ref_peak, 0.45) << "the reference sees the peak (ks · object red = 0.5)";
    // Float's 1e-7 in v·r is e^(−1e6·1e-7) ≈ 0.9 of the peak: 20% covers it.
    EXPECT_NEAR(peak, ref_peak, 0.2 * ref_peak) << "the highlight is present on the GPU";
    const double energy = highlight_energy(*gpu, *gpu_no_spec);
    const double ref_energy = highlight_energy(ref.color, ref_no_spec.color);
    EXPECT_NEAR(energy, ref_energy, 0.2 * ref_energy) << "and carries the reference's energy";
}

TEST_F(ExtremeProperty, HdrLightColourIsKeptInFloatAndClampedIn8Bit) {
    const app::ExtremeCase c = app::extreme_case("light_color_10");
    auto image = app::render_mesh(context(), c.params, c.mesh);
    ASSERT_TRUE(image.has_value());
    float brightest = 0.0f;
    for (const glm::vec4& px : image->pixels) {
        brightest = std::max(brightest, px.r);
    }
    EXPECT_GT(brightest, 5.0f) << "the float target keeps HDR values";
    // The 8-bit target clamps: the reference quantised with to_rgba8 (clamp, round) ±1 LSB.
    engine::SceneParams p = c.params;
    p.mesh.kind = engine::MeshKind::kSphere;
    p.mesh.sphere_rings = 24;
    p.mesh.sphere_segments = 48;
    const engine::ImageRgba8 eight = render_8bit(p);
    auto mesh = engine::make_mesh(p.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ReferenceImage ref = engine::render_reference(p, *mesh);
    const engine::ImageRgba8 expected = engine::to_rgba8(ref.color);
    ASSERT_EQ(eight.bytes.size(), expected.bytes.size());
    uint64_t saturated = 0;
    for (size_t i = 0; i < eight.bytes.size(); ++i) {
        if (ref.mask[i / 4] == 0) {
            ASSERT_LE(std::abs(int(eight.bytes[i]) - int(expected.bytes[i])), 1) << "byte " << i;
            saturated += (i % 4 == 0 && eight.bytes[i] == 255) ? 1u : 0u;
        }
    }
    EXPECT_GT(saturated, 1000u) << "most of the lit sphere clamps to 255";
}

TEST_F(ExtremeProperty, MirroredCubeShadesLikeTheCubeItMirrors) {
    // The cube is symmetric under x → −x, so with outward normals and the right winding the
    // mirrored model's Phong image is the unmirrored one (flat faces: the split does not matter).
    const app::ExtremeCase c = app::extreme_case("mirrored_phong");
    engine::SceneParams plain = c.params;
    plain.transform.scale = {1.0, 1.0, 1.0};
    auto mirrored = app::render_mesh(context(), c.params, c.mesh);
    auto unmirrored = app::render_mesh(context(), plain, c.mesh);
    ASSERT_TRUE(mirrored.has_value() && unmirrored.has_value());
    const engine::ReferenceImage ref = engine::render_reference(plain, c.mesh);
    expect_images_near(*mirrored, *unmirrored, ref.mask, 1e-5, "mirrored and plain cube");
    EXPECT_GT(total_brightness(*mirrored), 0.9 * total_brightness(*unmirrored));
}

TEST_F(ExtremeProperty, AHighlightCaseFailsWhenItsHighlightIsNotOnScreen) {
    // The sharp-lobe cases look at their highlight; aimed beside it, the same case must fail
    // rather than pass on an image with no highlight in it (as shininess 1e6 used to).
    for (const char* name : {"shininess_1e4_phong", "shininess_1e6_gouraud"}) {
        app::ExtremeCase c = app::extreme_case(name);
        auto on = app::run_extreme_case(context(), c);
        ASSERT_TRUE(on.has_value());
        EXPECT_TRUE(on->pass) << name;
        EXPECT_GE(on->peak, c.min_peak) << name;
        c.params.camera.target = {0.2, 0.0, 0.0};  // looks 7.6 degrees aside
        auto aside = app::run_extreme_case(context(), c);
        ASSERT_TRUE(aside.has_value());
        EXPECT_LT(aside->peak, c.min_peak) << name;
        EXPECT_FALSE(aside->pass) << name;
    }
}

TEST_F(ExtremeProperty, ImageWiderThanTheDeviceAllowsIsRefused) {
    const uint32_t max = context().device_info().max_image_dimension_2d;
    auto renderer =
        engine::OffscreenRenderer::create(context(), engine::ColorFormat::kRgba32f, max + 1, 1);
    ASSERT_FALSE(renderer.has_value());
    EXPECT_EQ(renderer.error().kind, engine::Error::Kind::kInvalidInput);
}

class RefusedFlag : public ::testing::TestWithParam<app::RefusedInput> {};

TEST_P(RefusedFlag, IsRefusedWithOneLineNamingTheFlag) {
    const app::RefusalResult r = app::check_refusal(GetParam());
    EXPECT_TRUE(r.refused) << GetParam().flag << " " << GetParam().value << " was accepted";
    EXPECT_NE(r.message.find(GetParam().flag), std::string::npos) << r.message;
    EXPECT_EQ(r.message.find('\n'), std::string::npos) << r.message;
}

INSTANTIATE_TEST_SUITE_P(NanInfNegative, RefusedFlag, ::testing::ValuesIn(app::refused_inputs()),
                         [](const ::testing::TestParamInfo<app::RefusedInput>& param_info) {
                             std::string name = std::to_string(param_info.index) + "_";
                             for (char ch : param_info.param.flag + "_" + param_info.param.value) {
                                 name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                             }
                             return name;
                         });

TEST(SignedFlag, NegativePositionsScalesAndAnglesAreAccepted) {
    for (const app::RefusedInput& input : app::accepted_negative_inputs()) {
        const app::RefusalResult r = app::check_refusal(input);
        EXPECT_FALSE(r.refused) << input.flag << " " << input.value << ": " << r.message;
    }
}

TEST(SceneValidation, NanAndInfinityInEveryNumericSceneFieldAreRefused) {
    // Scene files, flags and the GUI all pass engine::validate: poison each field in turn.
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity()};
    using Setter = void (*)(engine::SceneParams&, double);
    const Setter setters[] = {
        [](engine::SceneParams& p, double v) { p.material.ambient = v; },
        [](engine::SceneParams& p, double v) { p.material.diffuse = v; },
        [](engine::SceneParams& p, double v) { p.material.specular = v; },
        [](engine::SceneParams& p, double v) { p.material.shininess = v; },
        [](engine::SceneParams& p, double v) { p.object_color.g = v; },
        [](engine::SceneParams& p, double v) { p.light.position.x = v; },
        [](engine::SceneParams& p, double v) { p.light.color.b = v; },
        [](engine::SceneParams& p, double v) { p.light.speed = v; },
        [](engine::SceneParams& p, double v) { p.light.lamp_size = v; },
        [](engine::SceneParams& p, double v) { p.camera.eye.z = v; },
        [](engine::SceneParams& p, double v) { p.camera.target.y = v; },
        [](engine::SceneParams& p, double v) { p.camera.up.x = v; },
        [](engine::SceneParams& p, double v) { p.camera.fov_deg = v; },
        [](engine::SceneParams& p, double v) { p.camera.near_plane = v; },
        [](engine::SceneParams& p, double v) { p.camera.far_plane = v; },
        [](engine::SceneParams& p, double v) { p.transform.translate.y = v; },
        [](engine::SceneParams& p, double v) { p.transform.rotate_deg = v; },
        [](engine::SceneParams& p, double v) { p.transform.rotate_axis.z = v; },
        [](engine::SceneParams& p, double v) { p.transform.scale.x = v; },
        [](engine::SceneParams& p, double v) { p.mesh.torus_major = v; },
        [](engine::SceneParams& p, double v) { p.mesh.torus_minor = v; },
        [](engine::SceneParams& p, double v) { p.clear_color.r = v; },
        [](engine::SceneParams& p, double v) { p.fps = v; },
    };
    for (size_t i = 0; i < std::size(setters); ++i) {
        for (double v : bad) {
            engine::SceneParams p;
            setters[i](p, v);
            const auto valid = engine::validate(p);
            EXPECT_FALSE(valid.has_value()) << "field " << i << " = " << v << " accepted";
        }
    }
}

}  // namespace
}  // namespace vkshade_test
