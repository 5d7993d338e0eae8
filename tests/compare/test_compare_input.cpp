// tests/compare/test_compare_input.cpp — what `vkshade compare` refuses: every kind of bad image,
// flag and --out, each with exit code 2, one line naming it and nothing written; and the failures
// that are exit code 1.
#include "tests/compare/compare_run.h"

namespace vkshade_test {
namespace {

// --- bad input: exit 2, one line naming it, nothing written ---------------------------------

struct Refused {
    int exit_code;
    std::string err;
    bool wrote;
};

Refused refused(const std::vector<std::string>& args) {
    const fs::path out = fresh_dir("refused_out");
    const RunOutput r = run_child(VKSHADE_BINARY,
                                  std::vector<std::string>{"compare"} + args +
                                      std::vector<std::string>{"--out", out.string()},
                                  test_dir("logs"));
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("vkshade: error: ", 0), 0u) << r.err;
    return {r.exit_code, r.err, fs::exists(out)};
}

void expect_refused(const std::vector<std::string>& args, const std::string& says) {
    const Refused r = refused(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << "expected '" << says << "' in " << r.err;
    EXPECT_FALSE(r.wrote) << "--out was created for " << r.err;
}

TEST(CompareBadInput, UnreadableAndNonPngImagesAreRefused) {
    const fs::path dir = test_dir();
    expect_refused({(dir / "missing.png").string()}, "missing.png: cannot open the image");
    expect_refused({dir.string()}, "not a regular file");
    write_bytes(dir / "text.png", {'h', 'e', 'l', 'l', 'o'});
    expect_refused({(dir / "text.png").string()}, "text.png: not a PNG file (no PNG signature)");
    write_bytes(dir / "empty.png", {});
    expect_refused({(dir / "empty.png").string()}, "the file is empty");
    expect_refused({""}, "IMAGE: the file name is empty");
    expect_refused({}, "IMAGE is required");
}

TEST(CompareBadInput, TruncatedAndDamagedImagesAreRefused) {
    const std::vector<uint8_t> whole = engine::encode_png(reference_png({"--size", "80x60"}));
    const fs::path dir = test_dir();
    write_bytes(dir / "half.png",
                {whole.begin(), whole.begin() + static_cast<long>(whole.size() / 2)});
    expect_refused({(dir / "half.png").string()}, "half.png: truncated");
    write_bytes(dir / "no_end.png", {whole.begin(), whole.end() - 12});
    expect_refused({(dir / "no_end.png").string()}, "before its IEND chunk");
    std::vector<uint8_t> damaged = whole;
    damaged[whole.size() / 2] ^= 0x40;
    write_bytes(dir / "damaged.png", damaged);
    expect_refused({(dir / "damaged.png").string()}, "fails its CRC check");
}

TEST(CompareBadInput, ImagesThatAreNotOpaqueAreRefused) {
    ImageRgba8 image = reference_png({"--size", "80x60"});
    image.bytes[(10 * 80 + 20) * 4 + 3] = 128;
    expect_refused({save(image, "alpha.png").string()},
                   "not opaque: pixel (20, 10) has alpha 0.502");
    RawPng deep = png_16bit(reference_png({"--size", "80x60"}), true);
    deep.samples[7] = 0;  // pixel (0, 0): alpha 0xff00
    expect_refused({save_raw(deep, "alpha16.png").string()}, "not opaque: pixel (0, 0)");
}

TEST(CompareBadInput, AnImageLargerThanVkshadeRendersIsRefused) {
    // One-bit grey keeps the file small. (lavapipe's device limit is the same 16384, so the
    // device's own check, for smaller limits, cannot be reached here.)
    const RawPng wide = raw_png(20000, 2, 1, 0, std::vector<uint8_t>(2 * 2500, 0));
    expect_refused({save_raw(wide, "wide.png").string()},
                   "wide.png: 20000x2 is larger than the largest image vkshade renders, 16384");
    expect_refused(
        {save(reference_png({"--size", "80x60"}), "small.png").string(), "--size", "20000x60"},
        "--size: width must be an integer in 1..16384, got 20000");
}

TEST(CompareBadInput, AnOutFolderThatCannotBeCreatedIsRefused) {
    const std::string image = save(reference_png({"--size", "80x60"}), "small.png").string();
    write_bytes(test_dir() / "a_file", {'x'});
    const RunOutput r = run_child(
        VKSHADE_BINARY, {"compare", image, "--out", (test_dir() / "a_file" / "sub").string()},
        test_dir("logs"));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("cannot create the folder"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(CompareFailure, NoDeviceAndAFailedWriteAreExitCodeOne) {
    const std::string image = save(reference_png({"--size", "80x60"}), "small.png").string();
    ChildOptions no_device;
    no_device.extra_env = {"VK_ICD_FILENAMES=/nonexistent/icd.json",
                           "VK_DRIVER_FILES=/nonexistent/icd.json"};
    const RunOutput none =
        run_child(VKSHADE_BINARY, {"compare", image}, test_dir("logs"), no_device);
    EXPECT_EQ(none.exit_code, 1) << none.err;
    EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;
    // A file-size limit makes the write of expected.png (400x300: over 4 KB) fail as a full disk
    // would; the limit leaves room for the error line in the stderr log.
    const fs::path larger = save(reference_png({"--size", "400x300"}), "larger.png");
    ASSERT_GT(fs::file_size(larger), 4096u);
    ChildOptions full_disk;
    full_disk.file_size_limit = 2048;
    const RunOutput full =
        run_child(VKSHADE_BINARY, {"compare", larger.string(), "--out", fresh_dir("full").string()},
                  test_dir("logs"), full_disk);
    EXPECT_EQ(full.exit_code, 1) << full.err;
    EXPECT_NE(full.err.find("expected.png"), std::string::npos) << full.err;
    // A lost device at the first submission (the fault layer, tests/fault_layer/).
    ChildOptions lost;
    lost.extra_env = {"XDG_DATA_HOME=" VKSHADE_FAULT_LAYER_HOME, "VKSHADE_FAULT_LAYER=1",
                      "VKSHADE_FAULT=vkQueueSubmit@1=VK_ERROR_DEVICE_LOST"};
    const RunOutput device_lost =
        run_child(VKSHADE_BINARY, {"compare", image, "--out", fresh_dir("lost").string()},
                  test_dir("logs"), lost);
    EXPECT_EQ(device_lost.exit_code, 1) << device_lost.err;
    EXPECT_NE(device_lost.err.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << device_lost.err;
    EXPECT_FALSE(fs::exists(test_dir() / "lost")) << "nothing is written after a failure";
}

TEST(CompareBadInput, AnImageEntirelyInTheBandIsRefused) {
    // 2x1 pixels, the cube moved right so that it covers the right pixel's centre only: both
    // pixels lie next to the silhouette.
    const std::vector<std::string> flags{"--translate", "1.0,0,0", "--size", "2x1"};
    const engine::SceneParams params = scene_of(flags);
    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ReferenceImage ref = engine::render_reference(params, *mesh);
    ASSERT_EQ(ref.masked_fraction(), 1.0) << "the scene must put both pixels in the band";
    const fs::path image = save(engine::to_rgba8(ref.color), "tiny.png");
    expect_refused(std::vector<std::string>{image.string()} + flags,
                   "every pixel lies in the band left out at silhouettes and edges");
}

TEST(CompareBadInput, BadFlagsAreRefused) {
    const std::string image = save(reference_png({"--size", "80x60"}), "small.png").string();
    expect_refused({image, "--max-mean", "-1"}, "--max-mean: must be >= 0, got -1");
    expect_refused({image, "--min-within", "101"}, "--min-within: must be >= 0 and <= 100");
    expect_refused({image, "--tolerance", "nan"}, "--tolerance: 'nan' is not a finite number");
    expect_refused({image, "--diff-scale", "0"}, "--diff-scale: must be > 0");
    expect_refused({image, "--max-abs", "x"}, "--max-abs: 'x' is not a number");
    expect_refused({image, "--frame", "-1"}, "--frame");
    expect_refused({image, "--frames", "3"}, "unknown option '--frames'");
    expect_refused({image, "--rule", "loose"}, "--rule: must be strict, raster or perceptual");
    expect_refused({image, "--max-region", "-1"}, "--max-region: must be >= 0, got -1");
    expect_refused({image, "--max-shift", "inf"}, "--max-shift");
    expect_refused({image, "--min-ssim", "2"}, "--min-ssim: must be >= -1 and <= 1, got 2");
    expect_refused({image, "--shininess", "-2"}, "--shininess");
    expect_refused({image, "other.png"}, "unexpected argument 'other.png'");
    expect_refused({image, "--scene", (test_dir() / "none.json").string()}, "none.json");
}

}  // namespace
}  // namespace vkshade_test
