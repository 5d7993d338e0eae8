// tests/capture/test_capture_resources.cpp — a steady capture allocates nothing, faults no pages
// and holds the same memory however many frames it renders.
//
// The capture runs in this process (app::run_capture) so the counters can be read between frames
// (CaptureTuning::after_frame): C++ allocations through the counting operator new
// (allocation_counter.h), the malloc heap through mallinfo2, minor page faults through getrusage,
// and the engine's own counters in capture.json. These run without the validation layer: the
// layer's own bookkeeping allocates on every Vulkan call by design, which would hide vkshade's.
// The same capture path runs under validation in tests/cli/test_cli.cpp and test_capture_files.cpp.
// Nothing here is timed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "app/capture/capture.h"
#include "engine/core/context.h"
#include "tests/capture/allocation_counter.h"
#include "tests/support/capture_folder.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;

/// What the process holds at one moment.
struct Snapshot {
    vkshade_test::AllocationCounts cpp;
    size_t heap_in_use = 0;  ///< malloc'd bytes not yet freed (every arena, mmapped chunks too)
    long minor_faults = 0;
    long rss_kib = 0;
};

/// VmRSS in KiB, read without allocating (a stack buffer, not a stream), so taking a snapshot
/// does not show up in the allocation counts it takes.
long rss_kib() {
    char text[4096];
    const int fd = ::open("/proc/self/status", O_RDONLY | O_CLOEXEC);
    const ssize_t n = fd < 0 ? -1 : ::read(fd, text, sizeof(text) - 1);
    if (fd >= 0) {
        ::close(fd);
    }
    text[std::max<ssize_t>(n, 0)] = '\0';
    const char* line = std::strstr(text, "VmRSS:");
    return line != nullptr ? std::strtol(line + 6, nullptr, 10) : 0;
}

/// Reads the counters.
Snapshot snapshot() {
    Snapshot s;
    s.rss_kib = rss_kib();
    const struct mallinfo2 info = mallinfo2();
    s.heap_in_use = info.uordblks + info.hblkhd;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    s.minor_faults = usage.ru_minflt;
    s.cpp = vkshade_test::allocation_counts();
    return s;
}

engine::Context& context() {
    static engine::Context* shared = [] {
        auto created = engine::Context::create({});
        EXPECT_TRUE(created.has_value()) << created.error().message;
        return created ? new engine::Context(std::move(*created)) : nullptr;
    }();
    if (shared == nullptr) {
        throw std::runtime_error("no Vulkan device");  // a GPU test without a device fails
    }
    return *shared;
}

app::Options capture_options(const fs::path& out, int frames, uint32_t width, uint32_t height,
                             app::ImageFormat format) {
    app::Options o;
    o.mode = app::Mode::kCapture;
    o.frames = frames;
    o.out_dir = out;
    o.quiet = true;
    o.format = format;
    o.scene.width = width;
    o.scene.height = height;
    return o;
}

/// Runs `options` and snapshots the process after frames `a` and `b` were handed over.
std::pair<Snapshot, Snapshot> capture_between(const app::Options& options, int a, int b,
                                              app::CaptureTuning tuning = {}) {
    Snapshot at_a, at_b;
    tuning.after_frame = [&](int frames) {
        if (frames == a) {
            at_a = snapshot();
        } else if (frames == b) {
            at_b = snapshot();
        }
    };
    std::ostringstream summary;
    auto done = app::run_capture(options, context(), summary, tuning);
    EXPECT_TRUE(done.has_value()) << done.error().message;
    return {at_a, at_b};
}

// The case: 800x600 PNG, where glibc used to map and unmap the encoder's megabyte buffers
// for every frame (~720 minor faults a frame). 30 faults a frame leaves room for the driver's
// own bookkeeping and the files' page cache, not for a buffer of the frame's size.
TEST(SteadyCapture, AllocatesNothingAndFaultsFewPagesPerFrameOver200Frames) {
    const fs::path out = vkshade_test::fresh_dir("steady");
    const auto [a, b] =
        capture_between(capture_options(out, 260, 800, 600, app::ImageFormat::kPng), 50, 250);
    EXPECT_EQ(b.cpp.news - a.cpp.news, 0u) << "C++ allocations during frames 51..250";
    EXPECT_LE(b.heap_in_use, a.heap_in_use + 64 * 1024) << "the malloc heap grew";
    const double faults_per_frame = double(b.minor_faults - a.minor_faults) / 200.0;
    EXPECT_LE(faults_per_frame, 30.0);
    std::printf("frames 51..250: %llu C++ allocations, heap %+lld bytes, %.2f minor faults/frame\n",
                static_cast<unsigned long long>(b.cpp.news - a.cpp.news),
                static_cast<long long>(b.heap_in_use) - static_cast<long long>(a.heap_in_use),
                faults_per_frame);
}

TEST(SteadyCapture, RenderOnlyCaptureAllocatesNothingPerFrame) {
    const fs::path out = vkshade_test::fresh_dir("none");
    const auto [a, b] =
        capture_between(capture_options(out, 260, 320, 240, app::ImageFormat::kNone), 50, 250);
    EXPECT_EQ(b.cpp.news - a.cpp.news, 0u);
    EXPECT_LE(b.heap_in_use, a.heap_in_use + 64 * 1024);
    EXPECT_LE(double(b.minor_faults - a.minor_faults) / 200.0, 30.0);
}

// Long captures: the per-frame records stream to frames.jsonl once a capture asks for more than
// frames_in_json frames (shortened here from 10,000 so the streaming path is reached cheaply),
// and nothing the process holds grows with the frames rendered after that.
TEST(LongCapture, StreamsItsRecordsAndKeepsMemoryFlat) {
    const fs::path out = vkshade_test::fresh_dir("long");
    app::CaptureTuning tuning;
    tuning.log.frames_in_json = 100;
    tuning.log.sample_size = 500;
    const int frames = 4000;
    const auto [a, b] = capture_between(
        capture_options(out, frames, 16, 16, app::ImageFormat::kPng), 600, 3900, tuning);
    EXPECT_EQ(b.cpp.live(), a.cpp.live()) << "C++ objects alive";
    EXPECT_EQ(b.cpp.news - a.cpp.news, 0u);
    EXPECT_LE(b.heap_in_use, a.heap_in_use + 64 * 1024);
    EXPECT_LE(b.rss_kib, a.rss_kib + 512) << "resident memory grew over 3,300 frames";

    const nlohmann::json doc = vkshade_test::read_json(out / "capture.json");
    ASSERT_TRUE(doc.is_object());
    EXPECT_FALSE(doc.contains("frames")) << "records of a long capture are not in capture.json";
    EXPECT_EQ(doc["frames_file"], "frames.jsonl");
    const auto records = vkshade_test::frame_records(out);
    ASSERT_EQ(records.size(), size_t(frames));
    for (int k = 0; k < frames; ++k) {
        ASSERT_EQ(records[size_t(k)]["frame"], k);
    }
    EXPECT_EQ(records[7]["file"], "frame_0007.png");
    // The engine's counters: nothing was created or re-recorded after the first frames.
    const auto& engine = doc["engine"];
    // Each slot's timed and untimed recordings once, and slot 0's timed one again (the first frame
    // clears, the later ones keep the colour).
    EXPECT_EQ(engine["command_buffers_recorded"],
              vkshade_test::expected_recordings(uint64_t(frames),
                                                engine["frames_in_flight"].get<uint64_t>(),
                                                uint64_t(app::Options{}.gpu_time_every)));
    EXPECT_EQ(engine["pipelines_created"].size(), 1u);
    EXPECT_EQ(engine["mesh_uploads"], 1);
    EXPECT_EQ(engine["frames_submitted"], frames);
    // The statistics come from a sample of 500 of the 4,000 frames.
    EXPECT_EQ(doc["summary"]["statistics_frames"], 500);
}

// --resume of a streamed capture keeps the records of the frames on disk and appends the rest:
// every frame once, in order.
TEST(LongCapture, ResumeOfAStreamedCaptureKeepsEachFrameOnce) {
    const fs::path out = vkshade_test::fresh_dir("resume");
    app::CaptureTuning tuning;
    tuning.log.frames_in_json = 10;
    app::Options options = capture_options(out, 60, 16, 16, app::ImageFormat::kPng);
    std::ostringstream summary;
    ASSERT_TRUE(app::run_capture(options, context(), summary, tuning).has_value());
    for (int k = 40; k < 60; ++k) {
        fs::remove(out / vkshade_test::frame_name(k));
    }
    options.resume = true;
    ASSERT_TRUE(app::run_capture(options, context(), summary, tuning).has_value());
    const auto records = vkshade_test::frame_records(out);
    ASSERT_EQ(records.size(), 60u);
    for (int k = 0; k < 60; ++k) {
        EXPECT_EQ(records[size_t(k)]["frame"], k);
    }
    EXPECT_EQ(vkshade_test::read_json(out / "capture.json")["resumed_from"], 40);
}

}  // namespace
