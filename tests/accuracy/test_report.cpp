// tests/accuracy/test_report.cpp — `vkshade report`: the exact-sphere truth, the sweep's data
// against what theory says it must show, and the files the report writes.
//
// The sweep tests run the --quick sweep (rings 8..256, shininess 32 and 512, 320×240) once per
// test process on the validating lavapipe context; it takes a few seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/report/report_sweep.h"
#include "app/report/report_writer.h"
#include "engine/reference/sphere_truth.h"
#include "engine/scene/lighting.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;
using engine::Shading;

// The specular peak of the sweep's scene in red: ks · light · object = 0.5 · 1 · 1.
constexpr double kSpecularPeak = 0.5;

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(SphereTruth, CentrePixelIsTheAnalyticSphereShadedByTheLightingModel) {
    engine::SceneParams p = app::sweep_scene(8, 32.0, Shading::kPhong, 101, 101);
    const engine::SphereTruthImage truth = engine::render_sphere_truth(p, engine::Sphere{});
    // Odd size: the centre pixel's ray is the view axis and meets the sphere at (0, 0, 1).
    const glm::dvec3 expected = engine::phong_reflection({{0.0, 0.0, 1.0},
                                                          {0.0, 0.0, 1.0},
                                                          p.light.position,
                                                          p.camera.eye,
                                                          p.light.color,
                                                          p.object_color,
                                                          p.material});
    const glm::vec4 centre = truth.color.at(50, 50);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(double(centre[c]), expected[c], 1e-6) << "channel " << c;  // float storage
    }
    EXPECT_EQ(truth.color.at(0, 0), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)) << "background";
}

TEST(SphereTruth, CoversTheDiscTheSphereProjectsTo) {
    const engine::SceneParams p = app::sweep_scene(8, 32.0, Shading::kPhong, 201, 201);
    const engine::SphereTruthImage truth = engine::render_sphere_truth(p, engine::Sphere{});
    // Radius 1 at distance 3: the silhouette cone's half-angle is asin(1/3); in pixels its radius
    // is tan(asin(1/3)) / tan(fov/2) · height/2.
    const double half_fov = 22.5 * std::numbers::pi / 180.0;
    const double radius_px = std::tan(std::asin(1.0 / 3.0)) / std::tan(half_fov) * 100.5;
    const double area = std::numbers::pi * radius_px * radius_px;
    // Pixel-centre sampling of a disc is off by at most about half the perimeter in pixels.
    EXPECT_NEAR(double(truth.covered_count), area, std::numbers::pi * radius_px);
}

TEST(SphereTruth, BothCoveredMaskLeavesOutAOnePixelBandAtEitherSilhouette) {
    // 5×1 images: a covers pixels 0..3, b covers 1..4; both cover 1..3; only 2 has both
    // neighbours covered by both.
    const std::vector<uint8_t> a{1, 1, 1, 1, 0}, b{0, 1, 1, 1, 1};
    EXPECT_EQ(engine::both_covered_mask(a, b, 5, 1), (std::vector<uint8_t>{1, 1, 0, 1, 1}));
}

class ReportSweep : public GpuTest {
  protected:
    const app::SweepResult& quick() {
        static std::optional<app::SweepResult> result;
        if (!result) {
            auto r = app::run_sweep(context(), app::quick_sweep());
            EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
            result = r ? std::move(*r) : app::SweepResult{};
        }
        return *result;
    }
};

TEST_F(ReportSweep, PhongErrorFallsAsHSquaredOverTheAsymptoticRange) {
    for (double s : app::quick_sweep().shininess) {
        const int min_rings = app::asymptotic_min_rings(s);
        const auto slope = app::loglog_slope(quick(), s, Shading::kPhong, min_rings);
        ASSERT_TRUE(slope.has_value()) << "shininess " << s;
        // Interpolated normals and the chord both err by O(h²); h = π / rings.
        EXPECT_GE(*slope, 1.5) << "shininess " << s << ", rings >= " << min_rings;
        EXPECT_LE(*slope, 2.5) << "shininess " << s << ", rings >= " << min_rings;
    }
}

TEST_F(ReportSweep, GouraudAtShininess512MissesTheHighlightUntilTheMeshIsFine) {
    double coarse_max = 0.0, fine_max = 0.0;
    for (const app::CaseResult& c : quick().cases) {
        if (c.shading != Shading::kGouraud || c.shininess != 512.0) {
            continue;
        }
        // The highlight's half-width is ~1/√512 = 0.044 rad of reflection (0.02 of normal), far
        // below the ring spacing π/rings up to 64 rings: vertices miss the peak, the whole of it
        // is error.
        if (c.rings <= 64) {
            EXPECT_GE(c.error.max_abs, 0.8 * kSpecularPeak) << c.rings << " rings";
            coarse_max = std::max(coarse_max, c.error.max_abs);
        }
        if (c.rings == 256) {  // spacing 0.012 rad: the vertices sample the highlight
            fine_max = c.error.max_abs;
        }
    }
    EXPECT_GT(fine_max, 0.0);
    EXPECT_LT(fine_max, 0.25 * kSpecularPeak) << "the error falls once the mesh is fine";
    EXPECT_LT(fine_max, coarse_max / 4.0);
}

TEST_F(ReportSweep, EveryCaseIsFiniteTimedAndCountsItsTriangles) {
    const app::SweepConfig cfg = app::quick_sweep();
    // Both modes at every shininess, and flat and Blinn-Phong at one.
    ASSERT_EQ(quick().cases.size(), cfg.rings.size() * (cfg.shininess.size() * 2 + 2));
    for (const app::CaseResult& c : quick().cases) {
        SCOPED_TRACE(std::string(engine::to_string(c.shading)) + " rings " +
                     std::to_string(c.rings) + " shininess " + std::to_string(c.shininess));
        EXPECT_EQ(c.non_finite, 0u);
        EXPECT_EQ(c.segments, 2 * c.rings);
        // A UV sphere: two triangles per quad except one at each pole, 2·seg·(rings − 1).
        EXPECT_EQ(c.triangles, uint64_t(2 * c.segments * (c.rings - 1)));
        EXPECT_GE(c.frames, 10);
        EXPECT_GT(c.gpu_ms, 0.0);
        EXPECT_GT(c.cpu_ms, 0.0);
        EXPECT_TRUE(std::isfinite(c.error.rmse));
        EXPECT_GT(c.error.compared, 0u);
        // The band is about 3 pixels wide around a ~100-pixel-radius disc (more while the
        // polygon's corners cut inside the circle at 8 rings).
        EXPECT_LT(c.band_fraction, 0.08);
    }
}

TEST_F(ReportSweep, PhongReachesOneLsbOnACoarserMeshThanGouraudAtHighShininess) {
    const auto phong = app::coarsest_reaching(quick(), 512.0, Shading::kPhong, app::kTargetRmse);
    const auto gouraud =
        app::coarsest_reaching(quick(), 512.0, Shading::kGouraud, app::kTargetRmse);
    ASSERT_TRUE(phong.has_value());
    ASSERT_TRUE(gouraud.has_value());
    EXPECT_LE(phong->error.rmse, app::kTargetRmse);
    EXPECT_LT(phong->rings, gouraud->rings);
    for (const app::CaseResult& c : quick().cases) {  // it is the coarsest that qualifies
        if (c.shading == Shading::kPhong && c.shininess == 512.0 &&
            c.error.rmse <= app::kTargetRmse) {
            EXPECT_GE(c.triangles, phong->triangles);
        }
    }
}

// The extra series: flat shading (one normal per triangle) converges as h, an order slower than
// Phong shading; Blinn-Phong per fragment, measured against the exact sphere lit by Blinn-Phong,
// converges as Phong's does (h²).
TEST_F(ReportSweep, FlatConvergesAsHAndBlinnPhongAsHSquared) {
    const double s = app::extra_series_shininess(app::quick_sweep());
    ASSERT_EQ(s, 32.0);
    const int min_rings = app::asymptotic_min_rings(s);
    const auto flat = app::loglog_slope(quick(), s, Shading::kFlat, min_rings);
    const auto blinn = app::loglog_slope(quick(), s, Shading::kPhong, min_rings,
                                         engine::LightingModel::kBlinnPhong);
    ASSERT_TRUE(flat.has_value());
    ASSERT_TRUE(blinn.has_value());
    std::printf("slopes at shininess %g, rings >= %d: flat %.2f, blinn-phong %.2f\n", s, min_rings,
                *flat, *blinn);
    EXPECT_GE(*flat, 0.6);
    EXPECT_LE(*flat, 1.4);
    EXPECT_GE(*blinn, 1.5);
    EXPECT_LE(*blinn, 2.5);
    for (const app::CaseResult& c : quick().cases) {
        if (c.shading == Shading::kFlat) {
            const auto phong =
                std::find_if(quick().cases.begin(), quick().cases.end(), [&](auto& p) {
                    return p.shading == Shading::kPhong && p.shininess == s && p.rings == c.rings &&
                           p.lighting == engine::LightingModel::kPhong;
                });
            ASSERT_NE(phong, quick().cases.end());
            EXPECT_GT(c.error.rmse, phong->error.rmse) << c.rings << " rings: flat is coarser";
        }
    }
}

TEST(NormalWeighting, EveryWeightingConvergesToTheAnalyticNormal) {
    const auto rows = app::normal_errors({8, 64});
    ASSERT_EQ(rows.size(), 6u);
    for (size_t w = 0; w < 3; ++w) {
        const app::NormalErrorRow& coarse = rows[w];
        const app::NormalErrorRow& fine = rows[3 + w];
        SCOPED_TRACE(app::to_string(coarse.weighting));
        EXPECT_TRUE(std::isfinite(coarse.max_deg) && std::isfinite(fine.max_deg));
        EXPECT_LE(coarse.mean_deg, coarse.max_deg);
        // Float vertex positions bound how close a fine mesh can get; 8× the rings is far above.
        EXPECT_LT(fine.max_deg, coarse.max_deg);
        EXPECT_LT(fine.max_deg, 1.0);
    }
}

TEST_F(ReportSweep, ReportWritesMarkdownCsvJsonAndReadablePlots) {
    app::SweepConfig tiny{{8, 16}, {32.0}, 64, 48, 10};
    auto sweep = app::run_sweep(context(), tiny);
    ASSERT_TRUE(sweep.has_value()) << sweep.error().message;
    app::ReportData data{std::move(*sweep), {}, {}, context().device_info(), "test", 1.0};
    data.extreme.push_back({"image_1x1", "a 1x1 image", 1e-4, 0.0, false, 1e-6, 0.0, 0, 0.0, true});
    const fs::path dir = fresh_dir("writes");
    ASSERT_TRUE(app::write_report(data, dir).has_value());

    const std::string csv = read_text(dir / "report.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 8)
        << "header + 2 rings × (2 modes + flat + Blinn-Phong)";
    const auto doc = nlohmann::json::parse(read_text(dir / "report.json"));
    EXPECT_EQ(doc["cases"].size(), 8u);
    EXPECT_EQ(doc["extreme"][0]["name"], "image_1x1");
    EXPECT_EQ(doc["maps"].size(), 2u) << "rings 16 at the highest shininess, both modes";
    const std::string md = read_text(dir / "report.md");
    EXPECT_NE(md.find("### Shininess 32"), std::string::npos);
    EXPECT_NE(md.find("image_1x1"), std::string::npos);
    for (const char* png :
         {"error_vs_gpu_time.png", "error_vs_rings.png", "heat_maps.png", "normals.png"}) {
        const std::string bytes = read_text(dir / png);
        ASSERT_GT(bytes.size(), 1000u) << png;
        EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
        EXPECT_NE(md.find(png), std::string::npos) << "report.md shows " << png;
    }
}

TEST(ReportExitCode, IsZeroOnlyWhenEveryExtremeCasePassesAndEveryBadInputIsRefused) {
    app::ReportData data;
    data.extreme.resize(3);
    for (size_t i = 0; i < data.extreme.size(); ++i) {
        data.extreme[i].name = "case_" + std::to_string(i);
        data.extreme[i].pass = true;
    }
    data.refused.push_back({{"--ambient", "nan"}, true, "--ambient: 'nan' is not a finite number"});
    std::string summary;
    EXPECT_EQ(app::report_exit_code(data, "out", summary), 0);
    EXPECT_EQ(summary, "");

    data.extreme[1].pass = false;
    EXPECT_EQ(app::report_exit_code(data, "out", summary), app::kChecksFailed);
    EXPECT_EQ(summary, "vkshade report: 1 of 3 extreme cases fail: case_1; see out/report.md");

    data.extreme[1].pass = true;
    data.refused.push_back({{"--fov", "inf"}, false, ""});
    EXPECT_EQ(app::report_exit_code(data, "out", summary), app::kChecksFailed);
    EXPECT_NE(summary.find("1 bad inputs were accepted: --fov inf"), std::string::npos) << summary;
}

struct BadReportArgs {
    std::vector<const char*> args;
    const char* must_mention;
};

class ReportCommandRefuses : public ::testing::TestWithParam<BadReportArgs> {};

TEST_P(ReportCommandRefuses, WithExitCode2AndOneLineBeforeWritingAnything) {
    const fs::path dir = fresh_dir(
        std::string("refused_") + std::to_string(GetParam().args.size()) + GetParam().must_mention);
    std::vector<const char*> argv{"report", "--out", dir.c_str()};
    argv.insert(argv.end(), GetParam().args.begin(), GetParam().args.end());
    ::testing::internal::CaptureStderr();
    const int code = app::run_report_command(static_cast<int>(argv.size()), argv.data());
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(code, 2);
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find(GetParam().must_mention), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir));
}

INSTANTIATE_TEST_SUITE_P(BadFlags, ReportCommandRefuses,
                         ::testing::Values(BadReportArgs{{"--size", "0x600"}, "--size"},
                                           BadReportArgs{{"--size", "nanxnan"}, "--size"},
                                           BadReportArgs{{"--size", "-800x600"}, "--size"},
                                           BadReportArgs{{"--size", "800x99999"}, "--size"},
                                           BadReportArgs{{"--size"}, "--size"},
                                           BadReportArgs{{"--out"}, "--out"},
                                           BadReportArgs{{"--bogus"}, "--bogus"},
                                           BadReportArgs{{"--quick", "extra"}, "extra"}));

}  // namespace
}  // namespace vkshade_test
