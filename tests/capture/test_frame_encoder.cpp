// tests/capture/test_frame_encoder.cpp — the streaming PNG/PPM writer, frame names and the
// summary's sampled statistics.
#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <vector>

#include "app/capture/encoder_pool.h"
#include "app/capture/frame_encoder.h"
#include "app/capture/frame_log.h"
#include "app/capture/frame_name.h"
#include "app/common/stats.h"
#include "tests/support/capture_folder.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;

/// The encoder vkshade used before it streamed: the whole filtered image deflated in one call
/// into one buffer. The streaming writer must produce the same bytes (so the images a capture
/// wrote before and after are byte-identical).
std::vector<uint8_t> one_shot_png(const engine::ImageRgba8& image) {
    const size_t row_bytes = 1 + size_t{image.width} * 3;
    std::vector<uint8_t> rows(row_bytes * image.height);
    for (uint32_t y = 0; y < image.height; ++y) {
        uint8_t* dst = rows.data() + row_bytes * y;
        const uint8_t* src = image.bytes.data() + size_t{y} * image.width * 4;
        dst[0] = 1;
        std::array<uint8_t, 3> left{};
        for (uint32_t x = 0; x < image.width; ++x) {
            for (size_t c = 0; c < 3; ++c) {
                dst[1 + size_t{x} * 3 + c] = static_cast<uint8_t>(src[x * 4 + c] - left[c]);
                left[c] = src[x * 4 + c];
            }
        }
    }
    z_stream z{};
    EXPECT_EQ(deflateInit2(&z, 1, Z_DEFLATED, 15, 8, Z_RLE), Z_OK);
    std::vector<uint8_t> idat(deflateBound(&z, static_cast<uLong>(rows.size())));
    z.next_in = rows.data();
    z.avail_in = static_cast<uInt>(rows.size());
    z.next_out = idat.data();
    z.avail_out = static_cast<uInt>(idat.size());
    EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
    idat.resize(z.total_out);
    deflateEnd(&z);
    std::vector<uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    auto u32 = [&](uint32_t v) {
        for (int s = 24; s >= 0; s -= 8) {
            out.push_back(static_cast<uint8_t>(v >> s));
        }
    };
    auto chunk = [&](const char* type, const std::vector<uint8_t>& data) {
        u32(static_cast<uint32_t>(data.size()));
        const size_t at = out.size();
        out.insert(out.end(), type, type + 4);
        out.insert(out.end(), data.begin(), data.end());
        u32(static_cast<uint32_t>(crc32(0L, out.data() + at, static_cast<uInt>(data.size() + 4))));
    };
    std::vector<uint8_t> ihdr;
    std::swap(out, ihdr);
    u32(image.width);
    u32(image.height);
    out.insert(out.end(), {8, 2, 0, 0, 0});
    std::swap(out, ihdr);
    chunk("IHDR", ihdr);
    chunk("IDAT", idat);
    chunk("IEND", {});
    return out;
}

/// A flat background with a smooth blob and a band of noise: runs, gradients and incompressible
/// bytes, larger than the writer's 64 KiB output chunk.
engine::ImageRgba8 test_image(uint32_t width, uint32_t height) {
    engine::ImageRgba8 image{width, height, std::vector<uint8_t>(size_t{width} * height * 4, 25)};
    uint32_t noise = 12345;
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            uint8_t* p = &image.bytes[(size_t{y} * width + x) * 4];
            if (y > height / 2 && y < height / 2 + 20) {
                noise = noise * 1103515245u + 12345u;
                p[0] = static_cast<uint8_t>(noise >> 16);
                p[1] = static_cast<uint8_t>(noise >> 8);
            } else if ((x - width / 3) * (x - width / 3) + (y - height / 3) * (y - height / 3) <
                       (width / 4) * (width / 4)) {
                p[0] = static_cast<uint8_t>(x);
                p[1] = static_cast<uint8_t>(y);
                p[2] = static_cast<uint8_t>(x + y);
            }
            p[3] = 255;
        }
    }
    return image;
}

TEST(FrameWriter, StreamsThePngBytesTheOneShotEncoderWrote) {
    for (const auto& [w, h] : {std::pair{1u, 1u}, {37u, 11u}, {800u, 600u}, {1021u, 383u}}) {
        const engine::ImageRgba8 image = test_image(w, h);
        EXPECT_EQ(app::encode_png_fast(image), one_shot_png(image)) << w << "x" << h;
    }
}

TEST(FrameWriter, WritesTheSameBytesToAFileAsToMemoryAndLeavesNoTemporary) {
    const fs::path dir = vkshade_test::fresh_dir("files");
    fs::create_directories(dir);
    const engine::ImageRgba8 image = test_image(800, 600);
    for (app::ImageFormat format : {app::ImageFormat::kPng, app::ImageFormat::kPpm}) {
        app::FrameWriter writer(format);
        const std::string path = (dir / app::frame_file_name(3, 4, format)).string();
        for (int repeat = 0; repeat < 2; ++repeat) {  // the second write reuses every buffer
            ASSERT_TRUE(writer.write_file(app::pixels_of(image), path).has_value());
        }
        std::vector<uint8_t> memory;
        ASSERT_TRUE(writer.encode(app::pixels_of(image), memory));
        const std::string file = vkshade_test::read_file(path);
        EXPECT_EQ(std::vector<uint8_t>(file.begin(), file.end()), memory);
    }
    const std::string ppm = vkshade_test::read_file(dir / "frame_0003.ppm");
    EXPECT_EQ(ppm.substr(0, 15), "P6\n800 600\n255\n");
    EXPECT_EQ(ppm.size(), 15u + 800 * 600 * 3);
    EXPECT_TRUE(vkshade_test::leftover_temporaries(dir).empty());
}

TEST(FrameWriter, AFailedOpenNamesTheFile) {
    app::FrameWriter writer(app::ImageFormat::kPng);
    const engine::ImageRgba8 image = test_image(4, 4);
    const auto r = writer.write_file(app::pixels_of(image), "/nonexistent-dir/frame_0000.png");
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().message, "/nonexistent-dir/frame_0000.png: No such file or directory");
}

/// A 64x48 image that differs for every frame number.
engine::ImageRgba8 frame_image(int frame) {
    engine::ImageRgba8 image{64, 48, std::vector<uint8_t>(64 * 48 * 4, 255)};
    for (size_t i = 0; i < image.bytes.size(); i += 4) {
        image.bytes[i] = static_cast<uint8_t>(frame);
        image.bytes[i + 1] = static_cast<uint8_t>(i * 7 + static_cast<size_t>(frame));
        image.bytes[i + 2] = static_cast<uint8_t>(frame >> 8);
    }
    return image;
}

// The capture's protocol: wait for a slot's release, refill it, hand it over. A slot released
// while a frame still reads it (or twice, ending the next frame's hold) shows as a file holding
// another frame's pixels, or as a frame written twice and another never.
TEST(EncoderPool, NeverHandsASlotBackWhileAFrameStillReadsIt) {
    for (app::ImageFormat format : {app::ImageFormat::kPng, app::ImageFormat::kPpm}) {
        const fs::path dir =
            vkshade_test::fresh_dir(format == app::ImageFormat::kPng ? "png" : "ppm");
        fs::create_directories(dir);
        constexpr int kFrames = 300;
        std::array<engine::ImageRgba8, 2> slots;
        {
            app::EncoderPool pool(2, 2, format, dir, 4);
            for (int frame = 0; frame < kFrames; ++frame) {
                const auto slot = static_cast<uint32_t>(frame % 2);
                pool.wait_until_released(slot);
                slots[slot] = frame_image(frame);
                pool.push(frame, slot, app::pixels_of(slots[slot]));
            }
            ASSERT_TRUE(pool.finish().has_value());
        }
        for (int frame = 0; frame < kFrames; ++frame) {
            const engine::ImageRgba8 expected = frame_image(frame);
            const std::vector<uint8_t> bytes = format == app::ImageFormat::kPng
                                                   ? app::encode_png_fast(expected)
                                                   : app::encode_ppm(expected);
            const std::string file =
                vkshade_test::read_file(dir / app::frame_file_name(frame, 4, format));
            ASSERT_EQ(std::vector<uint8_t>(file.begin(), file.end()), bytes) << "frame " << frame;
        }
        EXPECT_TRUE(vkshade_test::leftover_temporaries(dir).empty());
    }
}

TEST(FrameNames, PadToTheLastFrameNumberAndAtLeastFourDigits) {
    EXPECT_EQ(app::frame_name_digits(1), 4);
    EXPECT_EQ(app::frame_name_digits(10000), 4);  // frames 0 … 9999
    EXPECT_EQ(app::frame_name_digits(10001), 5);
    EXPECT_EQ(app::frame_name_digits(2147483647), 10);
    EXPECT_EQ(app::frame_file_name(7, 4, app::ImageFormat::kPng), "frame_0007.png");
    EXPECT_EQ(app::frame_file_name(12, 6, app::ImageFormat::kPpm), "frame_000012.ppm");
    EXPECT_EQ(app::frame_file_name(2147483646, 10, app::ImageFormat::kPng), "frame_2147483646.png");
    EXPECT_EQ(vkshade_test::frame_name(42, 123456), "frame_000042.png");
}

TEST(Reservoir, IsExactUpToItsCapacityAndAUniformSampleBeyond) {
    app::Reservoir small(100, 7);
    std::vector<double> all;
    for (int i = 0; i < 100; ++i) {
        small.add(double((i * 37) % 100));
        all.push_back(double((i * 37) % 100));
    }
    EXPECT_EQ(small.quantile(0.5), app::quantile(all, 0.5));
    EXPECT_EQ(small.quantile(0.95), app::quantile(all, 0.95));

    app::Reservoir big(1000, 7);
    for (int i = 0; i < 1000000; ++i) {
        big.add(double(i));
    }
    EXPECT_EQ(big.size(), 1000u);
    EXPECT_EQ(big.seen(), 1000000u);
    // A uniform sample of 1,000 from 0 … 999,999: its quantiles are within a few percent (the
    // seed is fixed, so this is one deterministic sample, not a flaky draw).
    EXPECT_NEAR(big.quantile(0.5), 500000.0, 40000.0);
    EXPECT_NEAR(big.quantile(0.95), 950000.0, 20000.0);
}

}  // namespace
