// tests/compare/test_png_read.cpp — engine::inspect_png / decode_png: every colour type and depth
// decodes to the pixels it holds, and a file that is not a whole, undamaged PNG is refused with a
// message naming it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/image/png.h"
#include "tests/support/png_writer.h"

namespace vkshade_test {
namespace {

using engine::ImageRgba8;

/// A 3x2 image with distinct colours, opaque.
ImageRgba8 small_image() {
    ImageRgba8 image{3, 2, {}};
    const uint8_t rgb[6][3] = {{0, 0, 0},      {255, 128, 1}, {10, 20, 30},
                               {200, 100, 50}, {1, 254, 127}, {255, 255, 255}};
    for (const auto& p : rgb) {
        image.bytes.insert(image.bytes.end(), {p[0], p[1], p[2], 255});
    }
    return image;
}

engine::Result<engine::DecodedPng> decode(const std::vector<uint8_t>& bytes) {
    return engine::decode_png(bytes, "t.png");
}

TEST(PngRead, EightBitRgbaFromTheEnginesEncoderDecodesExactly) {
    const ImageRgba8 image = small_image();
    auto png = decode(engine::encode_png(image));
    ASSERT_TRUE(png.has_value()) << png.error().message;
    EXPECT_EQ(png->image.bytes, image.bytes);
    EXPECT_EQ(png->info.describe(), "8-bit RGBA");
    EXPECT_LT(png->transparent_x, 0);
}

TEST(PngRead, SixteenBitSamplesRoundToTheNearestEightBitLevel) {
    const ImageRgba8 image = small_image();
    auto exact = decode(encode_raw_png(png_16bit(image)));
    ASSERT_TRUE(exact.has_value()) << exact.error().message;
    EXPECT_EQ(exact->image.bytes, image.bytes) << "v8 * 257 reads back as v8";
    EXPECT_EQ(exact->info.describe(), "16-bit RGB");

    // 1 pixel of 16-bit grey per value: 128 (0.49 of a level, to 0), 129 (0.502, to 1), 65407
    // (254.5 levels: ties round up), 65535.
    const RawPng grey = raw_png(4, 1, 16, 0, {0, 128, 0, 129, 0xff, 0x7f, 0xff, 0xff});
    auto rounded = decode(encode_raw_png(grey));
    ASSERT_TRUE(rounded.has_value()) << rounded.error().message;
    const std::vector<uint8_t> expected{0,   0,   0,   255, 1,   1,   1,   255,
                                        255, 255, 255, 255, 255, 255, 255, 255};
    EXPECT_EQ(rounded->image.bytes, expected);
}

TEST(PngRead, GreyIsRedGreenAndBlueAlike) {
    const ImageRgba8 image = small_image();
    auto png = decode(encode_raw_png(png_grey(image)));
    ASSERT_TRUE(png.has_value()) << png.error().message;
    EXPECT_EQ(png->info.describe(), "8-bit grey");
    for (size_t i = 0; i < image.bytes.size(); i += 4) {
        for (size_t c = 0; c < 3; ++c) {
            EXPECT_EQ(png->image.bytes[i + c], image.bytes[i]);
        }
        EXPECT_EQ(png->image.bytes[i + 3], 255);
    }
    // One-bit grey: 0 and 1 are black and white.
    auto bits = decode(encode_raw_png(raw_png(8, 1, 1, 0, {0b10100000})));
    ASSERT_TRUE(bits.has_value()) << bits.error().message;
    EXPECT_EQ(bits->image.bytes[0], 255);
    EXPECT_EQ(bits->image.bytes[4], 0);
    EXPECT_EQ(bits->image.bytes[8], 255);
}

TEST(PngRead, PalettesAreLookedUp) {
    const ImageRgba8 image = small_image();
    const RawPng palette = png_palette(image);
    ASSERT_EQ(palette.palette.size(), 18u);
    auto png = decode(encode_raw_png(palette));
    ASSERT_TRUE(png.has_value()) << png.error().message;
    EXPECT_EQ(png->info.describe(), "8-bit palette");
    EXPECT_EQ(png->image.bytes, image.bytes);
}

TEST(PngRead, TransparencyIsFoundInTheFilesOwnDepth) {
    ImageRgba8 image = small_image();
    image.bytes[4 * 4 + 3] = 254;  // pixel (1, 1)
    auto rgba = decode(encode_raw_png(png_rgba(image)));
    ASSERT_TRUE(rgba.has_value());
    EXPECT_EQ(rgba->transparent_x, 1);
    EXPECT_EQ(rgba->transparent_y, 1);
    EXPECT_NEAR(rgba->transparent_alpha, 254.0 / 255.0, 1e-12);

    // 16 bits: alpha 65534 rounds to 255 in 8 bits, but the file is not opaque.
    RawPng sixteen = png_16bit(small_image(), true);
    sixteen.samples[7] = 0xfe;  // pixel (0, 0): alpha 0xfffe
    auto deep = decode(encode_raw_png(sixteen));
    ASSERT_TRUE(deep.has_value()) << deep.error().message;
    EXPECT_EQ(deep->image.bytes[3], 255);
    EXPECT_EQ(deep->transparent_x, 0);

    // An opaque alpha channel is fine: grey+alpha at 255 everywhere.
    auto grey_alpha = decode(encode_raw_png(png_grey(small_image(), true)));
    ASSERT_TRUE(grey_alpha.has_value());
    EXPECT_EQ(grey_alpha->info.describe(), "8-bit grey+alpha");
    EXPECT_LT(grey_alpha->transparent_x, 0);

    // A palette's tRNS entry counts only where a pixel uses it.
    RawPng palette = png_palette(small_image());
    palette.trns = {255, 255, 255, 255, 255, 0};  // entry 5: pixel (2, 1)
    auto used = decode(encode_raw_png(palette));
    ASSERT_TRUE(used.has_value());
    EXPECT_EQ(used->transparent_x, 2);
    EXPECT_EQ(used->transparent_y, 1);
    EXPECT_EQ(used->transparent_alpha, 0.0);
    palette.samples[5] = 0;  // pixel (2, 1) now uses entry 0
    auto unused = decode(encode_raw_png(palette));
    ASSERT_TRUE(unused.has_value());
    EXPECT_LT(unused->transparent_x, 0);
}

/// The error message for `bytes`, or "" when they decode.
std::string refusal(const std::vector<uint8_t>& bytes) {
    auto png = decode(bytes);
    if (png) {
        return "";
    }
    EXPECT_EQ(png.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_EQ(png.error().message.rfind("t.png: ", 0), 0u) << png.error().message;
    return png.error().message;
}

TEST(PngRead, WhatIsNotAPngIsRefused) {
    EXPECT_NE(refusal({}).find("the file is empty"), std::string::npos);
    const std::string text = "P6\n3 2\n255\n";
    EXPECT_NE(refusal({text.begin(), text.end()}).find("no PNG signature"), std::string::npos);
    EXPECT_NE(refusal({0x89, 'P', 'N', 'G'}).find("no PNG signature"), std::string::npos);
}

TEST(PngRead, EveryTruncationIsRefused) {
    const std::vector<uint8_t> whole = engine::encode_png(small_image());
    for (size_t length = 8; length < whole.size(); ++length) {
        const std::string why = refusal({whole.begin(), whole.begin() + static_cast<long>(length)});
        EXPECT_NE(why.find("truncated"), std::string::npos) << length << ": " << why;
    }
}

TEST(PngRead, DamageIsRefusedByTheChunkChecks) {
    const std::vector<uint8_t> whole = engine::encode_png(small_image());
    // Every byte after the signature belongs to a chunk: flipping it breaks its CRC, its length
    // (truncated or damaged) or its type.
    for (size_t i = 8; i < whole.size(); ++i) {
        std::vector<uint8_t> damaged = whole;
        damaged[i] ^= 0x10;
        EXPECT_FALSE(refusal(damaged).empty()) << "byte " << i << " flipped";
    }
    std::vector<uint8_t> crc = whole;
    crc[45] ^= 1;  // IDAT data (the signature and IHDR take 33 bytes, IDAT data starts at 41)
    EXPECT_NE(refusal(crc).find("IDAT chunk at byte 33 fails its CRC check"), std::string::npos)
        << refusal(crc);
}

TEST(PngRead, HeadersThatNoPngHasAreRefused) {
    const RawPng bad_depth = raw_png(2, 1, 16, 3, {0, 0, 0, 0}, {0, 0, 0});  // 16-bit palette
    EXPECT_NE(refusal(encode_raw_png(bad_depth)).find("colour type 3 with bit depth 16"),
              std::string::npos);
    const RawPng no_palette = raw_png(2, 1, 8, 3, {0, 0});
    EXPECT_NE(refusal(encode_raw_png(no_palette)).find("without a PLTE"), std::string::npos);
    const RawPng zero_width = raw_png(0, 1, 8, 0, {});
    EXPECT_NE(refusal(encode_raw_png(zero_width)).find("size of 0x1"), std::string::npos);
}

TEST(PngRead, ImageDataSplitOverChunksIsJoinedAndOnlyKnownCriticalChunksPass) {
    const ImageRgba8 image = small_image();
    RawPng split = png_rgba(image);
    split.idat_pieces = 4;
    split.empty_idats = 1;  // legal, and stb_image would copy into a null buffer for it
    split.extra_chunks = {{"tEXt", {'a', 0, 'b'}}};
    auto joined = decode(encode_raw_png(split));
    ASSERT_TRUE(joined.has_value()) << joined.error().message;
    EXPECT_EQ(joined->image.bytes, image.bytes);

    RawPng empty = png_rgba(image);
    empty.idat_pieces = 0;
    empty.empty_idats = 2;
    EXPECT_NE(refusal(encode_raw_png(empty)).find("no image data"), std::string::npos);

    // Apple's CgBI (stb_image would swap channels for it) and any unknown critical chunk.
    for (const char* critical : {"CgBI", "ABCD"}) {
        RawPng odd = png_rgba(image);
        odd.extra_chunks = {{critical, {0, 0, 0, 0}}};
        EXPECT_NE(refusal(encode_raw_png(odd)).find(std::string("the critical chunk ") + critical),
                  std::string::npos)
            << critical;
    }
    RawPng twice = png_rgba(image);
    std::vector<uint8_t> header(13, 0);
    twice.extra_chunks = {{"IHDR", header}};
    EXPECT_NE(refusal(encode_raw_png(twice)).find("a second IHDR"), std::string::npos);
    RawPng bad_type = png_rgba(image);
    bad_type.extra_chunks = {{std::string("ID\nT"), {}}};
    EXPECT_NE(refusal(encode_raw_png(bad_type)).find("not four letters"), std::string::npos);
}

TEST(PngRead, RawBytesAreTheRowsWithTheirFilterBytesPerAdam7Pass) {
    engine::PngInfo rgb{64, 64, 8, 2, false, false};
    EXPECT_EQ(engine::png_raw_bytes(rgb), 64u * (1 + 192));
    engine::PngInfo bits{9, 2, 1, 0, false, false};
    EXPECT_EQ(engine::png_raw_bytes(bits), 2u * (1 + 2)) << "9 one-bit samples need 2 bytes";
    // 8x8 grey, interlaced: passes of 1x1, 1x1, 2x1, 2x2, 4x2, 4x4 and 8x4 pixels.
    engine::PngInfo interlaced{8, 8, 8, 0, true, false};
    EXPECT_EQ(engine::png_raw_bytes(interlaced), 2u + 2 + 3 + 6 + 10 + 20 + 36);
    engine::PngInfo one{1, 1, 16, 6, true, false};
    EXPECT_EQ(engine::png_raw_bytes(one), 1u + 8) << "only the first pass has a pixel";
}

}  // namespace
}  // namespace vkshade_test
