// tests/probe/test_probe_cli.cpp — `vkshade probe X,Y` as a user runs it: the GPU's final colour
// is the captured frame's pixel, GPU and reference agree, the vectors are what the model says
// they are, a pixel off the object says so, and coordinates outside the frame are a one-line
// error. Every probe runs with the validation layer on, which makes any message exit 1.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/image/png.h"
#include "engine/reference/reference_renderer.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"
#include "tests/probe/probe_pixels.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/scene_flags.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

struct Probe {
    RunOutput run;
    json out;  ///< stdout parsed (discarded when it is not JSON)
};

Probe probe(const std::string& pixel, const std::vector<std::string>& flags) {
    const RunOutput r = run_child(
        VKSHADE_BINARY,
        std::vector<std::string>{"probe", pixel} + flags + std::vector<std::string>{"--validation"},
        test_dir("logs"));
    return {r, json::parse(r.out, nullptr, false)};
}

/// The frame `vkshade --frames 1` writes for `flags`, decoded.
engine::ImageRgba8 capture(const std::vector<std::string>& flags, const std::string& name) {
    const fs::path out = fresh_dir(name);
    const RunOutput r = run_child(
        VKSHADE_BINARY,
        std::vector<std::string>{"--frames", "1", "--quiet", "--out", out.string()} + flags,
        test_dir("logs"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::string bytes = read_file(out / frame_name(0));
    auto png = engine::decode_png(
        std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), name);
    EXPECT_TRUE(png.has_value()) << (png ? "" : png.error().message);
    return png ? png->image : engine::ImageRgba8{};
}

glm::dvec3 vec(const json& v) {
    return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

double largest(const json& v) {
    double m = 0.0;
    for (const json& x : v) {
        m = std::max(m, std::abs(x.get<double>()));
    }
    return m;
}

/// The side's vectors: N, L, V, R unit and R = reflect(−L, N) = 2 (N·L) N − L.
void expect_model_vectors(const json& side, const std::string& at) {
    const glm::dvec3 n = vec(side["normal"]), l = vec(side["L"]), v = vec(side["V"]),
                     r = vec(side["R"]);
    for (const auto& [name, u] : {std::pair{"N", n}, {"L", l}, {"V", v}, {"R", r}}) {
        EXPECT_NEAR(glm::length(u), 1.0, 1e-9) << name << " " << at;
    }
    EXPECT_LE(glm::length(r - (2.0 * glm::dot(n, l) * n - l)), 1e-9) << at;
    EXPECT_NEAR(side["n_dot_l"].get<double>(), glm::dot(n, l), 1e-9) << at;
    EXPECT_NEAR(side["r_dot_v"].get<double>(), glm::dot(r, v), 1e-9) << at;
    EXPECT_LE(glm::length(glm::normalize(vec(side["normal_interpolated"])) - n), 1e-9) << at;
    // Blinn-Phong's half vector: H = normalize(L + V).
    if (side.contains("H")) {
        const glm::dvec3 h = vec(side["H"]);
        EXPECT_LE(glm::length(h - glm::normalize(l + v)), 1e-9) << at;
        EXPECT_NEAR(side["n_dot_h"].get<double>(), glm::dot(n, h), 1e-9) << at;
    }
}

/// `count` object pixels of the frame `flags` describe: the probe's GPU 8-bit colour is the
/// captured frame's pixel, GPU and reference agree, the terms give the colour on each side and the
/// vectors are the model's.
void expect_probes_match_the_capture(const std::vector<std::string>& flags, const std::string& name,
                                     size_t count) {
    const engine::ImageRgba8 frame = capture(flags, name);
    ASSERT_FALSE(frame.bytes.empty());
    const engine::SceneParams params = scene_of(flags);
    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    const auto pixels = object_pixels(engine::render_reference(params, *mesh), count);
    ASSERT_EQ(pixels.size(), count) << name;
    for (const auto& [x, y] : pixels) {
        const std::string pixel = std::to_string(x) + "," + std::to_string(y);
        const std::string at = name + " " + pixel;
        const Probe p = probe(pixel, flags);
        ASSERT_EQ(p.run.exit_code, 0) << at << ": " << p.run.err;
        ASSERT_FALSE(p.out.is_discarded()) << at << ": " << p.run.out;
        EXPECT_EQ(p.out["pixel"], json::array({x, y})) << at;
        EXPECT_EQ(p.out["shading"], engine::to_string(params.shading)) << at;
        EXPECT_EQ(p.out["lighting"], engine::to_string(params.lighting)) << at;
        ASSERT_EQ(p.out["on_object"], true) << at;
        const json& gpu = p.out["gpu"];
        const json& ref = p.out["reference"];
        // The 8-bit colour is the captured frame's pixel, exactly.
        const size_t i = (size_t{y} * frame.width + x) * 4;
        EXPECT_EQ(gpu["color_8bit"],
                  json::array({frame.bytes[i], frame.bytes[i + 1], frame.bytes[i + 2]}))
            << at;
        // GPU against reference: today's tolerances (1e-4 linear, +-1 level in 8 bits).
        const json& d = p.out["difference"];
        EXPECT_LE(largest(d["color_linear"]), 1e-4) << at;
        EXPECT_LE(largest(d["color_8bit"]), 1.0) << at;
        for (const char* key : {"position", "normal", "L", "V", "R", "ambient", "diffuse",
                                "specular", "model_color_linear"}) {
            EXPECT_LE(largest(d[key]), 1e-4) << key << " " << at;
        }
        EXPECT_LE(std::abs(d["specular_factor"].get<double>()), 1e-4) << at;
        // The terms give the colour on each side.
        EXPECT_LE(glm::length(vec(gpu["model_color_linear"]) - vec(gpu["color_linear"])), 1e-4)
            << at;
        EXPECT_LE(glm::length(vec(ref["model_color_linear"]) - vec(ref["color_linear"])), 1e-12)
            << at;
        expect_model_vectors(gpu, "gpu " + at);
        expect_model_vectors(ref, "reference " + at);
    }
}

TEST(ProbeCli, GpuColourIsTheCapturedPixelAndAgreesWithTheReference) {
    for (const ProbeScene& scene : kProbeScenes) {
        for (const std::string shading : {"phong", "gouraud", "flat"}) {
            // Flat shading's colour steps at every triangle edge, where the reference masks a
            // band: a larger frame leaves pixels inside the sphere's small triangles.
            std::vector<std::string> flags =
                scene.flags + std::vector<std::string>{"--shading", shading};
            if (shading == "flat") {
                flags = flags + std::vector<std::string>{"--size", "480x360"};
            }
            expect_probes_match_the_capture(flags, scene.name + "_" + shading, 3);
        }
    }
}

// The other axes: the reflection model, the highlight's tint and the terms drawn reach both
// sides of the probe as they reach the capture.
TEST(ProbeCli, BlinnPhongTheLightTintAndTermsProbeAsTheyRender) {
    const ProbeScene& sphere = kProbeScenes[1];
    const std::vector<std::vector<std::string>> variants{
        {"--lighting", "blinn-phong", "--shininess", "64"},
        {"--specular-tint", "light", "--shading", "gouraud"},
        {"--terms", "diffuse,specular", "--lighting", "blinn-phong", "--shading", "flat", "--size",
         "480x360"}};
    for (size_t k = 0; k < variants.size(); ++k) {
        expect_probes_match_the_capture(sphere.flags + variants[k],
                                        "sphere_axes_" + std::to_string(k), 2);
    }
}

TEST(ProbeCli, FrameKOfAMovingLightIsTheCapturesFrameK) {
    // At t = 1.5 the orbit has brought the light in front of the cube's front face, which it
    // leaves unlit at t = 0.
    const std::vector<std::string> flags = {"--move-light", "--fps", "10", "--size", "160x120"};
    const fs::path out = fresh_dir("moving");
    const RunOutput r = run_child(
        VKSHADE_BINARY,
        std::vector<std::string>{"--frames", "16", "--quiet", "--out", out.string()} + flags,
        test_dir("logs"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string bytes = read_file(out / frame_name(15, 16));
    auto png = engine::decode_png(
        std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), "frame 15");
    ASSERT_TRUE(png.has_value()) << png.error().message;
    const engine::SceneParams params = scene_of(flags);
    const Probe p = probe("80,60", flags + std::vector<std::string>{"--frame", "15"});
    ASSERT_EQ(p.run.exit_code, 0) << p.run.err;
    EXPECT_EQ(p.out["t"], 1.5) << "t = K / fps, 15 / 10";
    const size_t i = (size_t{60} * 160 + 80) * 4;
    const engine::ImageRgba8& frame = png->image;
    EXPECT_EQ(p.out["gpu"]["color_8bit"],
              json::array({frame.bytes[i], frame.bytes[i + 1], frame.bytes[i + 2]}));
    // The light where the orbit has it at t = 1.5, relative to the eye.
    const glm::dvec3 light = engine::light_position_at(params.light, 1.5) - params.camera.eye;
    EXPECT_LE(glm::length(vec(p.out["light_position"]) - light), 1e-12);
    const Probe first = probe("80,60", flags);
    EXPECT_NE(first.out["light_position"], p.out["light_position"]);
    EXPECT_NE(first.out["gpu"]["color_8bit"], p.out["gpu"]["color_8bit"]) << "the light moved";
}

TEST(ProbeCli, APixelOffTheObjectSaysSo) {
    const Probe p = probe("0,0", {});
    ASSERT_EQ(p.run.exit_code, 0) << p.run.err;
    ASSERT_FALSE(p.out.is_discarded()) << p.run.out;
    EXPECT_EQ(p.out["on_object"], false);
    EXPECT_EQ(p.out["gpu"]["on_object"], false);
    EXPECT_EQ(p.out["reference"]["on_object"], false);
    EXPECT_EQ(p.out["reference"]["hit"], "background");
    // The seed's clear colour, 0.1 grey: 26 of 255 in both.
    EXPECT_EQ(p.out["gpu"]["color_8bit"], json::array({26, 26, 26}));
    EXPECT_EQ(p.out["reference"]["color_8bit"], json::array({26, 26, 26}));
    EXPECT_FALSE(p.out["gpu"].contains("normal"));
}

TEST(ProbeCli, CoordinatesOutsideTheFrameOrMalformedAreOneLineErrors) {
    for (const std::string pixel : {"800,0", "0,600", "-1,0", "1", "1,2,3", "a,1", "1.5,2", ""}) {
        const Probe p = probe(pixel, {});
        EXPECT_EQ(p.run.exit_code, 2) << "'" << pixel << "': " << p.run.err;
        EXPECT_TRUE(p.run.out.empty()) << pixel;
        EXPECT_EQ(p.run.err.rfind("vkshade: error: ", 0), 0u) << pixel << ": " << p.run.err;
        EXPECT_EQ(std::count(p.run.err.begin(), p.run.err.end(), '\n'), 1) << p.run.err;
    }
    // --size sets the frame the pixel must lie in.
    const Probe small = probe("200,10", {"--size", "200x100"});
    EXPECT_EQ(small.run.exit_code, 2) << small.run.err;
    EXPECT_NE(small.run.err.find("200x100"), std::string::npos) << small.run.err;
    EXPECT_EQ(probe("199,99", {"--size", "200x100"}).run.exit_code, 0);
}

}  // namespace
}  // namespace vkshade_test
