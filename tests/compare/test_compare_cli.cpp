// tests/compare/test_compare_cli.cpp — `vkshade compare` as a user runs it, against renderings
// made without the GPU path: the C++ reference written to PNG (tests/compare/compare_run.h).
//
// Exit codes and figures on a matching image, on one made one level off, shifted, and of a
// different scene; the PNG formats it takes; the files of --out. Every run has the validation
// layer on and must report nothing.
#include "tests/compare/compare_run.h"

namespace vkshade_test {
namespace {

// --- matching images -----------------------------------------------------------------------

TEST(CompareMatch, TheCpuReferenceOfTheDefaultSceneMatches) {
    const fs::path image = save(reference_png({}), "reference.png");
    const Outcome o = compare(image, {});
    ASSERT_EQ(o.exit_code, 0) << o.line << o.err;
    EXPECT_EQ(o.line.rfind("vkshade compare: match | mean |diff| ", 0), 0u) << o.line;
    EXPECT_EQ(std::count(o.line.begin(), o.line.end(), '\n'), 1) << "one line: " << o.line;
    EXPECT_EQ(o.record["result"], "match");
    // The GPU rounds float arithmetic the reference does in double: a level here and there.
    EXPECT_LT(figure(o, "mean_abs"), 0.05);
    EXPECT_LE(figure(o, "max_abs"), 1.0);
    EXPECT_EQ(figure(o, "within_percent"), 100.0);
    EXPECT_EQ(o.record["image"]["width"], 800);
    EXPECT_LT(figure(o, "masked_fraction"), 0.01);
}

TEST(CompareMatch, TheCpuReferenceWithTheLampAndThreeFacesMatchesInBothModes) {
    for (const char* shading : {"phong", "gouraud"}) {
        const std::vector<std::string> flags =
            kLampScene + std::vector<std::string>{"--shading", shading, "--size", "400x300"};
        const fs::path image = save(reference_png(flags), std::string(shading) + ".png");
        const Outcome o = compare(image, flags);
        EXPECT_EQ(o.exit_code, 0) << shading << ": " << o.line << o.err;
        EXPECT_LT(figure(o, "mean_abs"), 0.05) << shading;
        EXPECT_LE(figure(o, "max_abs"), 1.0) << shading;
    }
}

TEST(CompareMatch, OneLevelOffOnEveryChannelMatchesAndTwoLevelsDoNot) {
    const std::vector<std::string> flags =
        kLampScene + std::vector<std::string>{"--size", "400x300"};
    const Outcome exact = compare(save(reference_png(flags), "reference.png"), flags, "exact");
    ASSERT_EQ(exact.exit_code, 0) << exact.line;
    // vkshade's own image, one level up (and down) on every channel: the mean is 1/255 at most.
    const ImageRgba8 expected = decode_file(test_dir() / "exact" / "expected.png");
    for (const int levels : {1, -1}) {
        const Outcome o = compare(save(offset_levels(expected, levels), "off.png"), flags);
        EXPECT_EQ(o.exit_code, 0) << levels << ": " << o.line;
        EXPECT_LE(figure(o, "mean_abs"), 1.0);
        EXPECT_GT(figure(o, "mean_abs"), 0.9) << "the lamp's white cannot go up";
        EXPECT_EQ(figure(o, "within_percent"), 100.0);
    }
    const Outcome two = compare(save(offset_levels(expected, 2), "off2.png"), flags);
    EXPECT_EQ(two.exit_code, 3) << two.line;
    EXPECT_EQ(two.record["mean_ok"], false);
    EXPECT_EQ(two.record["shift_ok"], false);
    EXPECT_EQ(two.record["within_ok"], true) << "2 levels are within the tolerance of 2";
    EXPECT_NE(two.line.find("mismatch | mean |diff| "), std::string::npos) << two.line;
    EXPECT_NE(two.line.find("> 1/255"), std::string::npos) << two.line;
}

// --- mismatches ----------------------------------------------------------------------------

TEST(CompareMismatch, AShiftOfTwoPixelsOrMoreIsAMismatch) {
    // The default scene at 800x600: a flat face on a flat background. The band hides a shift by
    // one pixel entirely. From 2 pixels the face's edges differ in lines of pixels outside the
    // band, each a connected region far larger than the rule allows.
    const ImageRgba8 reference = reference_png({});
    const Outcome one = compare(save(shifted(reference, 1), "shift1.png"), {});
    EXPECT_EQ(one.exit_code, 0) << one.line;
    EXPECT_LE(figure(one, "max_abs"), 2.0);
    for (const uint32_t dx : {2u, 3u, 4u, 6u}) {
        const Outcome o = compare(save(shifted(reference, dx), "shift.png"), {});
        EXPECT_EQ(o.exit_code, 3) << dx << ": " << o.line;
        EXPECT_EQ(o.record["region_ok"], false) << dx;
        EXPECT_GT(o.record["figures"]["largest_region"]["pixels"].get<int>(), 100) << dx;
    }
}

TEST(CompareMismatch, ADifferentSceneIsAMismatch) {
    const std::vector<std::string> size{"--size", "400x300"};
    const struct {
        const char* what;
        std::vector<std::string> flags;
    } others[] = {{"light moved", {"--light-pos", "0,1,2"}},
                  {"shininess 8", {"--shininess", "8"}},
                  {"gouraud", {"--shading", "gouraud"}},
                  {"no specular", {"--specular", "0"}}};
    for (const auto& other : others) {
        const fs::path image = save(reference_png(other.flags + size), "other.png");
        const Outcome o = compare(image, size);
        EXPECT_EQ(o.exit_code, 3) << other.what << ": " << o.line << o.err;
        EXPECT_EQ(o.record["result"], "mismatch") << other.what;
        EXPECT_FALSE(o.record["failed"].empty()) << other.what;
        EXPECT_GE(figure(o, "max_abs"), 20.0) << other.what;
    }
}

TEST(CompareMismatch, AnImageOfAnotherSizeThanSizeIsAMismatch) {
    const fs::path image = save(reference_png({"--size", "400x300"}), "small.png");
    const Outcome o = compare(image, {"--size", "800x600"});
    EXPECT_EQ(o.exit_code, 3) << o.line << o.err;
    EXPECT_NE(o.line.find("is 400x300, the scene is rendered at 800x600 (--size)"),
              std::string::npos)
        << o.line;
    EXPECT_EQ(o.record["same_size"], false);
    EXPECT_TRUE(fs::exists(test_dir() / "out" / "expected.png"));
    EXPECT_FALSE(fs::exists(test_dir() / "out" / "difference.png"));
    // Without --size the image's size is the scene's, whatever the scene file says.
    EXPECT_EQ(compare(image, {}).exit_code, 0);
}

// --- PNG formats ---------------------------------------------------------------------------

TEST(CompareFormats, SixteenBitGreyAndPaletteImagesOfTheSceneMatch) {
    const std::vector<std::string> size{"--size", "400x300"};
    const ImageRgba8 reference = reference_png(size);
    EXPECT_EQ(compare(save_raw(png_16bit(reference), "rgb16.png"), size).exit_code, 0);
    EXPECT_EQ(compare(save_raw(png_16bit(reference, true), "rgba16.png"), size).exit_code, 0);

    // A grey scene: white object, white light, grey background.
    const std::vector<std::string> grey =
        size + std::vector<std::string>{"--object-color", "1,1,1"};
    const ImageRgba8 grey_reference = reference_png(grey);
    EXPECT_EQ(compare(save_raw(png_grey(grey_reference), "grey.png"), grey).exit_code, 0);
    EXPECT_EQ(compare(save_raw(png_grey(grey_reference, true), "grey_alpha.png"), grey).exit_code,
              0);
    // A grey image of the coral scene is read as grey, not refused: a mismatch.
    EXPECT_EQ(compare(save_raw(png_grey(reference), "grey_of_coral.png"), size).exit_code, 3);

    // Unlit flat colours: the object, the lamp and the background, three palette entries.
    const std::vector<std::string> flat =
        kLampScene + size +
        std::vector<std::string>{"--ambient", "1", "--diffuse", "0", "--specular", "0"};
    const RawPng palette = png_palette(reference_png(flat));
    ASSERT_EQ(palette.palette.size(), 9u);
    const Outcome o = compare(save_raw(palette, "palette.png"), flat);
    EXPECT_EQ(o.exit_code, 0) << o.line;
    EXPECT_EQ(o.record["image"]["format"], "8-bit palette");
}

// --- what it writes ----------------------------------------------------------------------------

TEST(CompareOutput, OutHoldsTheCapturesImageTheHeatMapWithItsLegendAndTheRecord) {
    const fs::path frames = fresh_dir("frames");
    const std::vector<std::string> flags =
        kLampScene + std::vector<std::string>{"--size", "320x240"};
    ASSERT_EQ(
        run_child(
            VKSHADE_BINARY,
            std::vector<std::string>{"--frames", "1", "--quiet", "--out", frames.string()} + flags,
            test_dir("logs"))
            .exit_code,
        0);
    ImageRgba8 candidate = reference_png(flags);
    candidate.bytes[(100 * 320 + 200) * 4] ^= 0x80;  // one pixel far off: a mismatch
    const Outcome o = compare(save(candidate, "candidate.png"), flags);
    ASSERT_EQ(o.exit_code, 3) << o.line;
    EXPECT_EQ(o.record["failed"], (nlohmann::json{"max"}));
    const fs::path out = test_dir() / "out";
    EXPECT_EQ(decode_file(out / "expected.png").bytes, decode_file(frames / frame_name(0)).bytes)
        << "expected.png is the image a capture of the scene writes";

    const ImageRgba8 difference = decode_file(out / "difference.png");
    ASSERT_EQ(difference.width, 360u) << "widened to the legend's 360 pixels";
    ASSERT_GT(difference.height, 240u) << "the legend is drawn below the map";
    const uint8_t* far = &difference.bytes[(100 * size_t{difference.width} + 200) * 4];
    EXPECT_EQ(far[0], 255);
    EXPECT_EQ(far[1], 255) << "128 levels off is past the scale: white";
    EXPECT_EQ(figure(o, "max_abs"), 128.0);
    EXPECT_EQ(o.record["figures"]["worst_pixel"], (nlohmann::json{200, 100}));

    EXPECT_EQ(o.record["rule"], "raster");
    EXPECT_EQ(o.record["thresholds"]["max_mean"], 1.0);
    EXPECT_EQ(o.record["thresholds"]["tolerance"], 2.0);
    EXPECT_EQ(o.record["thresholds"]["min_within_percent"], 99.5);
    EXPECT_EQ(o.record["thresholds"]["max_abs"], 12.0);
    EXPECT_EQ(o.record["thresholds"]["max_region"], 3.0);
    EXPECT_EQ(o.record["thresholds"]["max_shift"], 1.5);
    EXPECT_TRUE(o.record["thresholds"]["min_ssim"].is_null());
    EXPECT_EQ(o.record["scene"]["camera"]["eye"], (nlohmann::json{1.5, 1.8, 2.6}));
    EXPECT_EQ(o.record["scene"]["width"], 320);
    EXPECT_FALSE(o.record["device"]["name"].get<std::string>().empty());
    EXPECT_EQ(o.record["image"]["format"], "8-bit RGBA");
}

TEST(CompareOutput, AFrameOfAMovingLightCaptureMatchesItsFrameOnly) {
    const fs::path frames = fresh_dir("frames");
    const std::vector<std::string> flags{"--move-light", "--size", "200x150", "--fps", "2"};
    ASSERT_EQ(
        run_child(
            VKSHADE_BINARY,
            std::vector<std::string>{"--frames", "3", "--quiet", "--out", frames.string()} + flags,
            test_dir("logs"))
            .exit_code,
        0);
    const fs::path frame2 = frames / frame_name(2);
    EXPECT_EQ(compare(frame2, flags + std::vector<std::string>{"--frame", "2"}).exit_code, 0);
    EXPECT_EQ(compare(frame2, flags + std::vector<std::string>{"--frame", "0"}).exit_code, 3);
    // The capture's record replays the scene, fps included.
    const Outcome replay = compare(
        frame2, {"--scene", (frames / "capture.json").string(), "--move-light", "--frame", "2"});
    EXPECT_EQ(replay.exit_code, 0) << replay.line << replay.err;
    EXPECT_EQ(figure(replay, "max_abs"), 0.0) << "the same renderer, the same pixels";
}

TEST(CompareOutput, SrgbCapturesAreComparedInTheirEncoding) {
    const fs::path frames = fresh_dir("frames");
    ASSERT_EQ(run_child(VKSHADE_BINARY,
                        {"--frames", "1", "--quiet", "--srgb", "--size", "200x150", "--out",
                         frames.string()},
                        test_dir("logs"))
                  .exit_code,
              0);
    const fs::path frame = frames / frame_name(0);
    EXPECT_EQ(compare(frame, {"--srgb"}).exit_code, 0);
    EXPECT_EQ(compare(frame, {}).exit_code, 3) << "linear values are darker than sRGB-encoded";
    EXPECT_EQ(compare(save(reference_png({"--srgb", "--size", "200x150"}), "srgb.png"), {"--srgb"})
                  .exit_code,
              0);
}

TEST(CompareOutput, ACaptureRecordsItsMistakeAndItsSceneReproducesIt) {
    const fs::path frames = fresh_dir("frames");
    const std::vector<std::string> flags{"--mesh", "sphere",    "--size",
                                         "120x90", "--mistake", "gamma-twice"};
    ASSERT_EQ(
        run_child(
            VKSHADE_BINARY,
            std::vector<std::string>{"--frames", "1", "--quiet", "--out", frames.string()} + flags,
            test_dir("logs"))
            .exit_code,
        0);
    const nlohmann::json record =
        nlohmann::json::parse(read_file(frames / "capture.json"))["scene"];
    EXPECT_EQ(record["mistake"], "gamma-twice");
    EXPECT_EQ(record["srgb"], false) << "the mistake turns the sRGB target on, not --srgb";
    const fs::path frame = frames / frame_name(0);
    const Outcome replay = compare(frame, {"--scene", (frames / "capture.json").string()});
    EXPECT_EQ(replay.exit_code, 0) << replay.line << replay.err;
    EXPECT_EQ(figure(replay, "max_abs"), 0.0) << "the same renderer, the same pixels";
    EXPECT_EQ(compare(frame, {"--mesh", "sphere", "--size", "120x90"}).exit_code, 3)
        << "the correct scene is a mismatch";
    EXPECT_EQ(compare(frame, {"--mesh", "sphere", "--size", "120x90", "--srgb"}).exit_code, 3)
        << "encoded twice is not encoded once";
}

TEST(CompareOutput, HelpListsEveryFlagAndTheExitCodes) {
    const RunOutput r = run_child(VKSHADE_BINARY, {"compare", "--help"}, test_dir("logs"));
    EXPECT_EQ(r.exit_code, 0);
    for (const char* text :
         {"Usage: vkshade compare [OPTIONS] IMAGE", "--rule RULE=raster",
          "--max-mean L=1, perceptual off", "--tolerance L=2, strict 1",
          "--min-within P=99.5, strict 100, perceptual off", "--max-abs L=12, strict 1",
          "--max-region N=3, strict 0", "--max-shift L=1.5", "--min-ssim S=off, perceptual 0.98",
          "--diff-scale L=12", "--frame K=0", "--diagnose", "--out DIR", "--size WxH=IMAGE's size",
          "--shading", "--scene", "--light-pos", "Exit codes: 0 match, 3 mismatch, 2 bad input"}) {
        EXPECT_NE(r.out.find(text), std::string::npos) << text;
    }
    EXPECT_EQ(r.out.find("--frames"), std::string::npos) << "capture flags are not compare's";
}

}  // namespace
}  // namespace vkshade_test
