// tests/compare/test_compare_input.cpp — what `vkshade compare` refuses: every kind of bad image,
// flag and --out, each with exit code 2, one line naming it and nothing written; and the failures
// that are exit code 1.
#include <zlib.h>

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

// --- hostile images: refused from the header, or while inflating, before they cost memory ------

/// A well-formed PNG whose header says `width`x`height` and whose image data is `raw` deflated,
/// whatever its size: what a hostile file looks like to the chunk walk.
std::vector<uint8_t> png_claiming(uint32_t width, uint32_t height, int depth, int color_type,
                                  const std::vector<uint8_t>& raw) {
    std::vector<uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<uint8_t> ihdr;
    put_be32(ihdr, width);
    put_be32(ihdr, height);
    ihdr.insert(ihdr.end(),
                {static_cast<uint8_t>(depth), static_cast<uint8_t>(color_type), 0, 0, 0});
    put_png_chunk(out, "IHDR", ihdr);
    uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
    std::vector<uint8_t> packed(packed_size);
    EXPECT_EQ(compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 9),
              Z_OK);
    packed.resize(packed_size);
    put_png_chunk(out, "IDAT", packed);
    put_png_chunk(out, "IEND", {});
    return out;
}

TEST(CompareHostileImages, ImagesPastThePixelBudgetAreRefusedFromTheHeader) {
    // The crash of the issue (16-bit RGBA, 16384 a side), an 8192x8192 16-bit image and one pixel
    // row past 4096x4096: each refused before anything is decoded.
    const fs::path dir = test_dir();
    write_bytes(dir / "huge16.png", png_claiming(16384, 16384, 16, 6, std::vector<uint8_t>(64)));
    expect_refused({(dir / "huge16.png").string()},
                   "huge16.png: 16384x16384 is 268.4 million pixels; compare takes at most 16.8 "
                   "million (4096x4096)");
    write_bytes(dir / "big16.png", png_claiming(8192, 8192, 16, 2, std::vector<uint8_t>(64)));
    expect_refused({(dir / "big16.png").string()}, "big16.png: 8192x8192 is 67.1 million pixels");
    write_bytes(dir / "past.png", png_claiming(4096, 4097, 1, 0, std::vector<uint8_t>(64)));
    expect_refused({(dir / "past.png").string()}, "past.png: 4096x4097 is 16.8 million pixels");
    const std::string small = save(reference_png({"--size", "80x60"}), "small.png").string();
    expect_refused({small, "--size", "4097x4096"},
                   "--size 4097x4096: compare renders at most 4096x4096 pixels");
}

TEST(CompareHostileImages, ADecompressionBombIsRefusedWhileInflating) {
    // 64x64 8-bit RGB needs 64 x (1 + 192) = 12352 bytes; the data inflates to 64 MiB of zeros
    // (64 KiB in the file).
    write_bytes(test_dir() / "bomb.png",
                png_claiming(64, 64, 8, 2, std::vector<uint8_t>(size_t{64} << 20, 0)));
    ASSERT_LT(fs::file_size(test_dir() / "bomb.png"), 200000u);
    expect_refused({(test_dir() / "bomb.png").string()},
                   "bomb.png: the image data inflates to more than the 12352 bytes its header's "
                   "64x64 needs (a decompression bomb); refused");
    // Data that zlib cannot read is named as such.
    std::vector<uint8_t> garbage = png_claiming(8, 8, 8, 2, std::vector<uint8_t>(200, 7));
    std::vector<uint8_t> broken = garbage;
    const size_t idat = 8 + 25 + 8;  // the IDAT chunk's data: a zlib header, then deflate
    broken[idat + 2] = 0xff;         // an invalid block type
    // The CRC must still match, or the chunk walk refuses the file first.
    const uint32_t length = (uint32_t{broken[33]} << 24) | (uint32_t{broken[34]} << 16) |
                            (uint32_t{broken[35]} << 8) | broken[36];
    const uint32_t crc = static_cast<uint32_t>(crc32(0L, broken.data() + 37, length + 4));
    for (int i = 0; i < 4; ++i) {
        broken[37 + 4 + length + size_t(i)] = static_cast<uint8_t>(crc >> (24 - 8 * i));
    }
    write_bytes(test_dir() / "broken.png", broken);
    expect_refused({(test_dir() / "broken.png").string()},
                   "broken.png: cannot decode the image data (zlib: ");
}

TEST(CompareHostileImages, AFileLargerThanItsImageCanNeedIsRefusedFromItsSize) {
    // An 8x8 image with a 17 MiB text chunk: more than the 16 MiB of chunks a PNG may carry.
    RawPng padded = png_rgba(reference_png({"--size", "8x8"}));
    padded.extra_chunks.push_back({"tEXt", std::vector<uint8_t>(size_t{17} << 20, 'a')});
    const fs::path path = save_raw(padded, "padded.png");
    expect_refused({path.string()}, "padded.png: the file has ");
    expect_refused({path.string()}, "bytes, more than a 8x8 8-bit RGBA PNG can need");
    // A file past what the largest image can need is refused from its size, before it is read
    // (a sparse file: nothing is written to disk).
    const fs::path sparse = test_dir() / "sparse.png";
    write_bytes(sparse, engine::encode_png(reference_png({"--size", "8x8"})));
    fs::resize_file(sparse, uintmax_t{1} << 31);
    expect_refused({sparse.string()}, "sparse.png: the image is too large (2147483648 bytes");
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
