// tests/gpu/test_float_extremes.cpp — nothing that passes validation becomes infinite as float
// (issue 13.1): every numeric flag and scene key at its largest and smallest accepted values, and
// the light, eye and scale extremes combined, give finite draw constants and frame uniforms and an
// RGBA32F render without a NaN or infinite pixel.
//
// The values come from engine::limits, so a bound that is raised past what float can carry fails
// here. Where no bound exists the value is carried (shininess up to DBL_MAX, a rotation axis or
// camera up of any magnitude), and the sweep takes DBL_MAX and the smallest denormal for them.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "engine/rendering/draw_constants.h"
#include "engine/rendering/offscreen.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::SceneParams;
namespace L = engine::limits;

constexpr double kDblMax = std::numeric_limits<double>::max();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();  // smallest positive double

struct Extreme {
    std::string name;
    std::function<void(SceneParams&)> edit;
    double t = 0.0;  ///< the time it is rendered at (the moving light's)
};

/// A small scene looking at the object with the lamp in view, so most extremes draw something.
SceneParams base() {
    SceneParams p;
    p.width = 16;
    p.height = 12;
    p.camera.eye = {0.0, 0.5, 3.0};
    p.light.position = {0.5, 0.5, 1.0};
    return p;
}

void add(std::vector<Extreme>& out, std::string name, std::function<void(SceneParams&)> edit,
         double t = 0.0) {
    out.push_back({std::move(name), std::move(edit), t});
}

/// Every numeric parameter alone at its smallest and largest accepted value.
std::vector<Extreme> single_extremes() {
    std::vector<Extreme> out;
    for (const double k : {0.0, L::kMaxStrength}) {
        add(out, "strengths_" + engine::format_number(k), [k](SceneParams& p) {
            p.material = {k, k, k, 32.0};
        });
    }
    for (const double s : {0.0, kTiny, 1e300, kDblMax}) {
        add(out, "shininess_" + engine::format_number(s),
            [s](SceneParams& p) { p.material.shininess = s; });
    }
    for (const double c : {0.0, L::kMaxColor}) {
        add(out, "object_color_" + engine::format_number(c),
            [c](SceneParams& p) { p.object_color = glm::dvec3(c); });
        add(out, "light_color_" + engine::format_number(c),
            [c](SceneParams& p) { p.light.color = glm::dvec3(c); });
        add(out, "clear_color_" + engine::format_number(c),
            [c](SceneParams& p) { p.clear_color = glm::dvec3(c); });
    }
    const double x = L::kMaxCoordinate;
    for (const double v : {-x, x}) {
        const std::string n = engine::format_number(v);
        add(out, "light_pos_" + n, [v](SceneParams& p) { p.light.position = glm::dvec3(v); });
        add(out, "translate_" + n, [v](SceneParams& p) { p.transform.translate = glm::dvec3(v); });
        add(out, "camera_pos_" + n, [v](SceneParams& p) { p.camera.eye = {v, v, v}; });
        add(out, "camera_target_" + n, [v](SceneParams& p) { p.camera.target = {v, v, -v}; });
    }
    for (const double s : {-L::kMaxScale, L::kMaxScale, 0.0, kTiny}) {
        add(out, "scale_" + engine::format_number(s),
            [s](SceneParams& p) { p.transform.scale = glm::dvec3(s); });
    }
    for (const double a : {kTiny, kDblMax}) {
        add(out, "rotate_axis_" + engine::format_number(a), [a](SceneParams& p) {
            p.transform.rotate_deg = 30.0;
            p.transform.rotate_axis = {a, a, 0.0};
        });
        add(out, "camera_up_" + engine::format_number(a), [a](SceneParams& p) {
            p.camera.up = {0.0, a, 0.0};
        });
    }
    for (const double d : {-kDblMax, kDblMax}) {
        add(out, "rotate_deg_" + engine::format_number(d), [d](SceneParams& p) {
            p.transform.rotate_deg = d;
            p.transform.rotate_axis = {1.0, 1.0, 0.0};
        });
    }
    add(out, "fov_min", [](SceneParams& p) { p.camera.fov_deg = L::kMinFovDeg; });
    add(out, "fov_max", [](SceneParams& p) { p.camera.fov_deg = std::nextafter(180.0, 0.0); });
    add(out, "near_tiny", [](SceneParams& p) { p.camera.near_plane = kTiny; });
    add(out, "near_and_far_max", [](SceneParams& p) {
        p.camera.far_plane = L::kMaxCoordinate;
        p.camera.near_plane = std::nextafter(L::kMaxCoordinate, 0.0);
    });
    add(out, "far_just_beyond_near",
        [](SceneParams& p) { p.camera.far_plane = std::nextafter(p.camera.near_plane, 1.0); });
    add(out, "far_max", [](SceneParams& p) { p.camera.far_plane = L::kMaxCoordinate; });
    for (const double s : {kTiny, L::kMaxCoordinate}) {
        add(out, "lamp_size_" + engine::format_number(s),
            [s](SceneParams& p) { p.light.lamp_size = s; });
    }
    // The moving light at the latest time a capture reaches (frame 2^31 - 1) and the slowest fps.
    const double t_max = double(std::numeric_limits<int>::max()) / L::kMinFps;
    for (const double speed : {-L::kMaxLightSpeed, L::kMaxLightSpeed}) {
        add(
            out, "moving_light_speed_" + engine::format_number(speed),
            [speed](SceneParams& p) {
                p.light.moving = true;
                p.light.speed = speed;
                p.fps = L::kMinFps;
            },
            t_max);
    }
    add(out, "fps_max", [](SceneParams& p) {
        p.light.moving = true;
        p.fps = kDblMax;
    });
    for (const double r : {kTiny, L::kMaxTorusRadius}) {
        add(out, "torus_radii_" + engine::format_number(r), [r](SceneParams& p) {
            p.mesh.kind = engine::MeshKind::kTorus;
            p.mesh.torus_major = r;
            p.mesh.torus_minor = r;
        });
    }
    // Tessellation counts change how finely the same unit shapes are cut, not their range; the
    // maxima are swept anyway where that is cheap. The teapot's 1024 (2^26 triangles, ~3 GB) is
    // not: its vertices are convex combinations of Newell's control points for every count.
    for (const int n : {2, L::kMaxTessellation}) {
        add(out, "sphere_rings_" + std::to_string(n), [n](SceneParams& p) {
            p.mesh.kind = engine::MeshKind::kSphere;
            p.mesh.sphere_rings = n;
        });
    }
    for (const int n : {3, L::kMaxTessellation}) {
        add(out, "torus_segments_" + std::to_string(n), [n](SceneParams& p) {
            p.mesh.kind = engine::MeshKind::kTorus;
            p.mesh.torus_segments = n;
            p.mesh.torus_rings = n == 3 ? 3 : 48;
        });
    }
    add(out, "teapot_segments_1", [](SceneParams& p) {
        p.mesh.kind = engine::MeshKind::kTeapot;
        p.mesh.teapot_segments = 1;
    });
    for (const double c : {0.0, 180.0}) {
        add(out, "crease_angle_" + engine::format_number(c),
            [c](SceneParams& p) { p.mesh.crease_angle_deg = c; });
    }
    return out;
}

/// The light, eye and scale extremes combined, with every strength and colour at its maximum and
/// the narrowest field of view.
std::vector<Extreme> combined_extremes() {
    std::vector<Extreme> out;
    const double x = L::kMaxCoordinate;
    const std::vector<std::pair<std::string, glm::dvec3>> eyes{
        {"eye_max", glm::dvec3(x)}, {"eye_min", glm::dvec3(-x)}, {"eye_near", {0.0, 0.5, 3.0}}};
    const std::vector<std::pair<std::string, glm::dvec3>> lights{
        {"light_max", glm::dvec3(x)}, {"light_min", glm::dvec3(-x, x, -x)}};
    const std::vector<std::pair<std::string, glm::dvec3>> scales{
        {"scale_max", glm::dvec3(L::kMaxScale)},
        {"scale_mirror", {-L::kMaxScale, L::kMaxScale, -L::kMaxScale}},
        {"scale_flat", {L::kMaxScale, 0.0, kTiny}},
        {"scale_tiny", glm::dvec3(kTiny)}};
    for (const auto& [eye_name, eye] : eyes) {
        for (const auto& [light_name, light] : lights) {
            for (const auto& [scale_name, scale] : scales) {
                add(out, eye_name + "_" + light_name + "_" + scale_name, [=](SceneParams& p) {
                    p.camera.eye = eye;
                    p.camera.target = eye == glm::dvec3(x) ? glm::dvec3(-x) : glm::dvec3(x * 0.5);
                    p.light.position = light;
                    p.transform.scale = scale;
                    p.transform.translate = glm::dvec3(x * 0.25);
                    p.transform.rotate_deg = 40.0;
                    p.transform.rotate_axis = {1.0, 2.0, 3.0};
                    p.material = {L::kMaxStrength, L::kMaxStrength, L::kMaxStrength, kDblMax};
                    p.light.color = glm::dvec3(L::kMaxColor);
                    p.object_color = glm::dvec3(L::kMaxColor);
                    p.light.lamp_size = x;
                    p.camera.fov_deg = L::kMinFovDeg;
                    p.camera.near_plane = kTiny;
                    p.camera.far_plane = x;
                    p.width = 64;  // aspect 64:1 with the narrowest fov: the largest projection
                    p.height = 1;
                });
            }
        }
    }
    return out;
}

class FloatExtremes : public GpuTest {
  protected:
    /// One renderer per image size: the pipelines are built once for the sweep.
    engine::OffscreenRenderer& renderer_for(const SceneParams& p) {
        const auto key = std::make_pair(p.width, p.height);
        auto it = renderers_.find(key);
        if (it == renderers_.end()) {
            auto created = engine::OffscreenRenderer::create(
                context(), engine::ColorFormat::kRgba32f, p.width, p.height, 1);
            EXPECT_TRUE(created.has_value()) << created.error().message;
            it = renderers_.emplace(key, std::move(*created)).first;
        }
        return it->second;
    }

    void check(const std::vector<Extreme>& cases, engine::Shading shading) {
        for (const Extreme& e : cases) {
            SCOPED_TRACE(e.name + (shading == engine::Shading::kPhong ? " phong" : " gouraud"));
            SceneParams p = base();
            p.shading = shading;
            e.edit(p);
            const auto valid = engine::validate(p);
            ASSERT_TRUE(valid.has_value())
                << "an extreme the sweep means to accept was refused: " << valid.error().message;
            const engine::FrameDesc frame = engine::describe_frame(p, {}, 0, e.t);
            EXPECT_TRUE(engine::is_finite(engine::object_constants(frame, frame.draws.front())));
            if (const engine::FrameDraw* lamp = frame.lamp()) {
                EXPECT_TRUE(engine::is_finite(engine::lamp_constants(*lamp)));
            }
            EXPECT_TRUE(engine::is_finite(engine::frame_uniforms(frame)));
            auto image = renderer_for(p).render_rgba32f(p, e.t);
            ASSERT_TRUE(image.has_value()) << image.error().message;
            EXPECT_EQ(engine::count_non_finite(*image), 0u);
            rendered_ += 1;
        }
    }

    std::map<std::pair<uint32_t, uint32_t>, engine::OffscreenRenderer> renderers_;
    int rendered_ = 0;
};

TEST_F(FloatExtremes, EveryParameterAtItsLargestAndSmallestAcceptedValueRendersFinite) {
    check(single_extremes(), engine::Shading::kPhong);
    check(single_extremes(), engine::Shading::kGouraud);
    EXPECT_EQ(rendered_, 100);
}

TEST_F(FloatExtremes, TheImageSizeExtremesRenderFinite) {
    const std::vector<Extreme> sizes{
        {"size_1x1", [](SceneParams& p) { p.width = p.height = 1; }},
        {"size_max_by_1", [](SceneParams& p) { p.width = L::kMaxImageSide, p.height = 1; }},
        {"size_1_by_max", [](SceneParams& p) { p.width = 1, p.height = L::kMaxImageSide; }}};
    check(sizes, engine::Shading::kPhong);
}

TEST_F(FloatExtremes, LightEyeAndScaleExtremesCombinedRenderFinite) {
    check(combined_extremes(), engine::Shading::kPhong);
    check(combined_extremes(), engine::Shading::kGouraud);
    EXPECT_EQ(rendered_, 48);
}

TEST_F(FloatExtremes, TheValuesThatUsedToBecomeInfiniteAreRefusedOrCarried) {
    // Issue 13.1's reports: --specular 1e300 (NaN pixels) and a scale of 1e20 (an infinite normal
    // matrix) are refused; a shininess above FLT_MAX is sent as FLT_MAX, a cofactor of 1e40 is
    // rescaled before the cast.
    SceneParams p = base();
    p.material.specular = 1e300;
    EXPECT_FALSE(engine::validate(p).has_value());
    p = base();
    p.transform.scale = glm::dvec3(1e20);
    EXPECT_FALSE(engine::validate(p).has_value());
    EXPECT_EQ(engine::to_gpu_exponent(1e300), std::numeric_limits<float>::max());
    EXPECT_FALSE(std::isfinite(static_cast<float>(1e300))) << "what a plain cast would send";
    const glm::mat3 n = engine::to_gpu_normal_matrix(glm::dmat3(1e40));
    EXPECT_TRUE(std::isfinite(n[0][0]) && n[0][0] >= 0.5f && n[0][0] < 1.0f) << n[0][0];
    const glm::mat3 tiny = engine::to_gpu_normal_matrix(glm::dmat3(1e-60));
    EXPECT_GE(tiny[1][1], 0.5f) << "not flushed to zero";
}

}  // namespace
}  // namespace vkshade_test
