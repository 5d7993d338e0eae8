// tests/compare/test_compare_rule.cpp — the default rule (raster) pinned by a set of correct
// renderings that must match and of wrong ones that must not, each for its expected reason.
//
// Correct: the OpenGL peer's window at four sizes (tests/compare/peer/, made by capture.sh there),
// the CPU reference of several scenes at several sizes, vkshade's own capture. Wrong: painted
// blemishes, the classic parameter slips, a split-view screenshot, a shifted image.
#include <functional>

#include "tests/compare/compare_run.h"

namespace vkshade_test {
namespace {

const std::vector<std::string> kSize{"--size", "400x300"};
const std::vector<std::string> kSphere256{"--mesh",    "sphere", "--shininess", "256",
                                          "--no-lamp", "--size", "400x300"};

/// `flags` as vectors join; short to read in the tables below.
std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
    return a + b;
}

/// Adds `delta` to R, G and B (clamped) in the rectangle, or sets it to `rgb` when given.
ImageRgba8 painted(ImageRgba8 image, uint32_t x0, uint32_t y0, uint32_t w, uint32_t h, int delta,
                   const std::vector<int>& rgb = {}) {
    for (uint32_t y = y0; y < y0 + h; ++y) {
        for (uint32_t x = x0; x < x0 + w; ++x) {
            uint8_t* p = &image.bytes[(size_t{y} * image.width + x) * 4];
            for (size_t c = 0; c < 3; ++c) {
                const int v = rgb.empty() ? p[c] + delta : rgb[c];
                p[c] = static_cast<uint8_t>(std::clamp(v, 0, 255));
            }
        }
    }
    return image;
}

std::string failed_list(const Outcome& o) {
    std::string out;
    for (const auto& f : o.record["failed"]) {
        out += f.get<std::string>() + " ";
    }
    return out;
}

bool failed(const Outcome& o, const std::string& check) {
    const auto& list = o.record["failed"];
    return std::find(list.begin(), list.end(), check) != list.end();
}

// --- correct renderings: each matches ------------------------------------------------------

fs::path peer_image(const std::string& name) {
    return fs::path(VKSHADE_PEER_IMAGES) / name;
}

TEST(CompareRuleCorrect, TheOpenGlPeerMatchesAtFourSizesAndOnTheSphere) {
    const std::pair<const char*, std::vector<std::string>> shots[] = {
        {"peer_800x600.png", {}},
        {"peer_400x300.png", {}},
        {"peer_1024x768.png", {}},
        {"peer_333x250.png", {}},
        {"peer_sphere_800x600.png", {"--mesh", "sphere"}},
        {"peer_sphere_400x300.png", {"--mesh", "sphere"}}};
    for (const auto& [name, flags] : shots) {
        const Outcome o = compare(peer_image(name), flags);
        EXPECT_EQ(o.exit_code, 0) << name << ": " << o.line << o.err;
        EXPECT_EQ(o.record["rule"], "raster");
        EXPECT_TRUE(o.record["failed"].empty()) << name;
        EXPECT_LE(figure(o, "max_abs"), 1.0) << name;
        std::cout << name << ": " << o.line;
    }
}

TEST(CompareRuleWrong, ThePeersSphereIsNotTheSphereOfAnotherShininessOrWithoutSpecular) {
    // Shininess 32 where 64 was asked: 99.52% of the pixels are within the tolerance, which the
    // old rule's 99.5% let through; the highlight's ring is one region of 570 pixels.
    const Outcome shininess =
        compare(peer_image("peer_sphere_400x300.png"), {"--mesh", "sphere", "--shininess", "64"});
    EXPECT_EQ(shininess.exit_code, 3) << shininess.line;
    EXPECT_TRUE(failed(shininess, "region")) << failed_list(shininess);
    EXPECT_GT(figure(shininess, "within_percent"), 99.5);
    const Outcome specular =
        compare(peer_image("peer_sphere_400x300.png"), {"--mesh", "sphere", "--specular", "0"});
    EXPECT_EQ(specular.exit_code, 3) << specular.line;
    EXPECT_TRUE(failed(specular, "region")) << failed_list(specular);
}

TEST(CompareRuleCorrect, TheCpuReferenceOfManyScenesAndSizesMatches) {
    const std::vector<std::vector<std::string>> scenes = {
        {"--size", "640x480"},
        {"--size", "333x250"},
        {"--size", "1024x768"},
        kLampScene + kSize,
        kLampScene + with(kSize, {"--shading", "gouraud"}),
        kSphere256,
        with(kSphere256, {"--shininess", "128"}),
        {"--mesh", "sphere", "--shading", "gouraud", "--size", "400x300"},
        {"--mesh", "torus", "--size", "400x300"},
        kLampScene + with(kSize, {"--srgb"}),
        kLampScene + with(kSize, {"--light-color", "1,0.8,0.6", "--object-color", "0.3,0.6,1"}),
    };
    for (const auto& flags : scenes) {
        const Outcome o = compare(save(reference_png(flags), "reference.png"), flags);
        std::string what;
        for (const std::string& f : flags) {
            what += f + " ";
        }
        EXPECT_EQ(o.exit_code, 0) << what << ": " << o.line << o.err;
        std::cout << what << ": " << o.line;
    }
}

// --- wrong renderings: each is a mismatch, for its reason ----------------------------------

struct Wrong {
    const char* what;
    std::vector<std::string> scene;  ///< the scene compare is asked about
    std::function<ImageRgba8()> image;
    const char* reason;  ///< a check that must be among the failed ones
};

void expect_wrong(const Wrong& w) {
    const Outcome o = compare(save(w.image(), "wrong.png"), w.scene);
    EXPECT_EQ(o.exit_code, 3) << w.what << ": " << o.line << o.err;
    EXPECT_TRUE(failed(o, w.reason)) << w.what << ": expected to fail on " << w.reason
                                     << ", failed on " << failed_list(o) << "\n"
                                     << o.line;
    EXPECT_NE(o.line.find(std::string("failed: ")), std::string::npos) << o.line;
    std::cout << w.what << ": " << o.line;
}

TEST(CompareRuleWrong, PaintedBlemishesOfEverySizeAreMismatches) {
    const ImageRgba8 base = reference_png(kSize);  // the face spans about (128..272, 78..222)
    const Wrong wrongs[] = {
        {"6x6 green block", kSize,
         [&] {
             return painted(base, 190, 140, 6, 6, 0, {0, 255, 0});
         },
         "region"},
        {"1-px line 40 levels too bright", kSize,
         [&] { return painted(base, 140, 150, 120, 1, 40); }, "region"},
        {"30x30 patch 6 levels too bright", kSize,
         [&] { return painted(base, 160, 120, 30, 30, 6); }, "shift"},
        {"24x24 patch 2 levels too bright (within the tolerance)", kSize,
         [&] { return painted(base, 160, 120, 24, 24, 2); }, "shift"},
        {"2x2 cluster 10 levels off", kSize, [&] { return painted(base, 200, 150, 2, 2, 10); },
         "region"},
        {"a single pixel far off", kSize, [&] { return painted(base, 200, 150, 1, 1, 128); },
         "max"},
        {"three pixels in a row far off", kSize, [&] { return painted(base, 200, 150, 3, 1, -90); },
         "max"},
        {"a 4-pixel line 5 levels off", kSize, [&] { return painted(base, 180, 100, 4, 1, 5); },
         "region"},
        {"the whole image moved 2 pixels", kSize, [&] { return shifted(base, 2); }, "region"},
    };
    for (const Wrong& w : wrongs) {
        expect_wrong(w);
    }
}

TEST(CompareRuleWrong, ParameterSlipsAreMismatches) {
    const auto ref = [](std::vector<std::string> flags) {
        return [flags] { return reference_png(flags); };
    };
    const auto lamp = kLampScene + kSize;
    const Wrong wrongs[] = {
        {"specular missing on the sphere, shininess 256", kSphere256,
         ref(with(kSphere256, {"--specular", "0"})), "region"},
        {"shininess 128 for 256 on the sphere", kSphere256,
         ref(with(kSphere256, {"--shininess", "128"})), "region"},
        {"specular missing on the cube", kSize, ref(with(kSize, {"--specular", "0"})), "region"},
        {"specular missing on the torus",
         {"--mesh", "torus", "--size", "400x300"},
         ref({"--mesh", "torus", "--size", "400x300", "--specular", "0"}),
         "region"},
        {"ambient doubled", kSize, ref(with(kSize, {"--ambient", "0.2"})), "region"},
        {"ambient missing", kSize, ref(with(kSize, {"--ambient", "0"})), "region"},
        {"diffuse halved", kSize, ref(with(kSize, {"--diffuse", "0.5"})), "region"},
        {"specular doubled", kSize, ref(with(kSize, {"--specular", "1"})), "region"},
        {"shininess doubled on the cube", kSize, ref(with(kSize, {"--shininess", "64"})), "region"},
        {"Gouraud for Phong", lamp, ref(with(lamp, {"--shading", "gouraud"})), "region"},
        {"Phong for Gouraud", with(lamp, {"--shading", "gouraud"}), ref(lamp), "region"},
        {"light colour forgotten", with(lamp, {"--light-color", "1,0.8,0.6"}), ref(lamp), "region"},
        {"object colour forgotten", lamp, ref(with(lamp, {"--object-color", "1,1,1"})), "region"},
        {"lamp missing", lamp, ref(with(lamp, {"--no-lamp"})), "region"},
        {"light moved", lamp, ref(with(lamp, {"--light-pos", "0.6,0.6,1.5"})), "region"},
        {"sRGB-encoded for linear", lamp, ref(with(lamp, {"--srgb"})), "region"},
    };
    for (const Wrong& w : wrongs) {
        expect_wrong(w);
    }
}

TEST(CompareRuleWrong, ASplitViewScreenshotIsNotASinglePhongRender) {
    const fs::path frames = fresh_dir("split_frames");
    const RunOutput r = run_child(VKSHADE_BINARY,
                                  std::vector<std::string>{"--frames", "1", "--quiet", "--view",
                                                           "split", "--out", frames.string()} +
                                      kLampScene + kSize,
                                  test_dir("logs"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Outcome o = compare(frames / frame_name(0), kLampScene + kSize);
    EXPECT_EQ(o.exit_code, 3) << o.line << o.err;
    EXPECT_TRUE(failed(o, "region")) << failed_list(o);
}

// --- the other rules ---------------------------------------------------------------------------

TEST(CompareRules, StrictPassesOnlyImagesWithinOneLevel) {
    const std::vector<std::string> strict{"--rule", "strict"};
    const ImageRgba8 base = reference_png(kLampScene + kSize);
    const Outcome same = compare(save(base, "reference.png"), kLampScene + kSize + strict);
    EXPECT_EQ(same.exit_code, 0) << same.line;
    EXPECT_EQ(same.record["rule"], "strict");
    EXPECT_EQ(same.record["thresholds"]["max_abs"], 1.0);
    const Outcome two =
        compare(save(painted(base, 160, 120, 2, 1, 2), "two.png"), kLampScene + kSize + strict);
    EXPECT_EQ(two.exit_code, 3) << two.line;
    EXPECT_TRUE(failed(two, "max")) << failed_list(two);
    EXPECT_EQ(
        compare(save(painted(base, 160, 120, 2, 1, 2), "two.png"), kLampScene + kSize).exit_code, 0)
        << "two pixels 2 levels off are a raster match";
}

TEST(CompareRules, PerceptualAcceptsWhatLooksAlikeAndNotABlemish) {
    const std::vector<std::string> perceptual{"--rule", "perceptual"};
    const auto lamp = kLampScene + kSize;
    const ImageRgba8 base = reference_png(lamp);
    // 2 levels brighter everywhere but where the lamp's white is clamped.
    const Outcome brighter =
        compare(save(offset_levels(base, 2), "brighter.png"), lamp + perceptual);
    EXPECT_EQ(brighter.exit_code, 0) << brighter.line;
    EXPECT_EQ(brighter.record["rule"], "perceptual");
    EXPECT_TRUE(brighter.record["thresholds"]["max_abs"].is_null());
    EXPECT_EQ(compare(save(offset_levels(base, 2), "brighter.png"), lamp).exit_code, 3)
        << "a raster mismatch";
    const Outcome gouraud = compare(
        save(reference_png(lamp + std::vector<std::string>{"--shading", "gouraud"}), "gouraud.png"),
        lamp + perceptual);
    EXPECT_EQ(gouraud.exit_code, 0) << gouraud.line;
    EXPECT_GT(figure(gouraud, "ssim_min"), 0.98);
    const Outcome block = compare(save(painted(base, 190, 140, 6, 6, 0, {0, 255, 0}), "block.png"),
                                  lamp + perceptual);
    EXPECT_EQ(block.exit_code, 3) << block.line;
    EXPECT_EQ(block.record["failed"], (nlohmann::json{"ssim"}));
    const Outcome lost =
        compare(save(reference_png(with(kSphere256, {"--specular", "0"})), "lost.png"),
                kSphere256 + perceptual);
    EXPECT_EQ(lost.exit_code, 3) << lost.line;
}

}  // namespace
}  // namespace vkshade_test
