// tests/compare/compare_run.h — running `vkshade compare` as a user does, on images made by the
// CPU reference (double, ray-cast at pixel centres) and written to PNG: the helpers of the
// compare tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"
#include "engine/image/image_compare.h"
#include "engine/image/png.h"
#include "engine/reference/reference_renderer.h"
#include "engine/scene/mesh.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/png_writer.h"
#include "tests/support/scene_flags.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {

namespace fs = std::filesystem;
using engine::ImageRgba8;

// Three faces of the cube and the lamp in view (the default scene shows one face, no lamp).
inline const std::vector<std::string> kLampScene = {"--camera-pos", "1.5,1.8,2.6", "--light-pos",
                                                    "0.6,0.5,1.5"};

inline std::vector<std::string> operator+(std::vector<std::string> a,
                                          const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

/// The CPU reference of the scene as a capture would store it (8 bits, sRGB-encoded with --srgb).
inline ImageRgba8 reference_png(const std::vector<std::string>& flags, double t = 0.0) {
    const engine::SceneParams params = scene_of(flags);
    auto mesh = engine::make_mesh(params.mesh);
    EXPECT_TRUE(mesh.has_value());
    return engine::to_rgba8(engine::render_reference(params, *mesh, t).color,
                            engine::srgb_output(params));
}

inline fs::path save(const ImageRgba8& image, const std::string& name) {
    const fs::path path = test_dir() / name;
    EXPECT_TRUE(engine::write_png(path, image).has_value());
    return path;
}

inline fs::path save_raw(const RawPng& png, const std::string& name) {
    const fs::path path = test_dir() / name;
    write_bytes(path, encode_raw_png(png));
    return path;
}

inline ImageRgba8 decode_file(const fs::path& path) {
    auto png = engine::decode_png(read_bytes(path), path.string());
    EXPECT_TRUE(png.has_value()) << png.error().message;
    return png ? png->image : ImageRgba8{};
}

struct Outcome {
    int exit_code = -1;
    std::string line;  ///< stdout
    std::string err;
    nlohmann::json record;  ///< compare.json, when --out was given
};

/// `vkshade compare IMAGE FLAGS... --validation --out DIR`.
inline Outcome compare(const fs::path& image, const std::vector<std::string>& flags,
                       const std::string& out_name = "out") {
    const fs::path out = fresh_dir(out_name);
    const RunOutput r =
        run_child(VKSHADE_BINARY,
                  std::vector<std::string>{"compare", image.string()} + flags +
                      std::vector<std::string>{"--validation", "--out", out.string()},
                  test_dir("logs"));
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    Outcome o{r.exit_code, r.out, r.err, read_json(out / "compare.json")};
    return o;
}

inline double figure(const Outcome& o, const char* name) {
    return o.record["figures"][name].get<double>();
}

inline ImageRgba8 offset_levels(ImageRgba8 image, int levels) {
    for (size_t i = 0; i < image.bytes.size(); ++i) {
        if (i % 4 != 3) {
            image.bytes[i] = static_cast<uint8_t>(std::clamp(image.bytes[i] + levels, 0, 255));
        }
    }
    return image;
}

/// The image moved `dx` pixels right, the uncovered column filled with the top-left pixel's
/// colour (the background).
inline ImageRgba8 shifted(const ImageRgba8& image, uint32_t dx) {
    ImageRgba8 out = image;
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            const size_t from = x >= dx ? (size_t{y} * image.width + x - dx) * 4 : 0;
            std::copy_n(&image.bytes[from], 4, &out.bytes[(size_t{y} * image.width + x) * 4]);
        }
    }
    return out;
}

}  // namespace vkshade_test
