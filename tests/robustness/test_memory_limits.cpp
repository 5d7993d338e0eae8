// tests/robustness/test_memory_limits.cpp — a capture under a memory limit it cannot fit (ulimit
// -v, a cgroup's memory.max or memory.limit_in_bytes) is refused before the device is opened: one
// line naming the limit and the estimate, exit 2, nothing written; never std::bad_alloc thrown in
// lavapipe's compiler thread (app/capture/memory_limit.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/capture/memory_limit.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;
constexpr uint64_t kMiB = uint64_t{1} << 20;

app::Options small_capture() {
    app::Options options;
    options.scene.width = 64;
    options.scene.height = 48;
    options.frames = 1;
    return options;
}

TEST(MemoryLimits, AnAddressSpaceLimitBelowTheEstimateIsRefusedNamingBoth) {
    const app::Options options = small_capture();
    const app::MemoryLimit limit{300000 * uint64_t{1024}, "ulimit -v"};
    const auto r = app::check_memory_limits(options, limit, std::nullopt, 2);
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().kind, engine::Error::Kind::kInvalidInput);
    const std::string& m = r.error().message;
    EXPECT_NE(m.find("ulimit -v: the address-space limit is 293 MiB"), std::string::npos) << m;
    const uint64_t need = app::address_space_needed(options, 2);
    EXPECT_NE(m.find("needs about " + std::to_string((need + kMiB / 2) / kMiB) + " MiB"),
              std::string::npos)
        << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(MemoryLimits, TheEstimateGrowsWithLavapipeThreadsAndFrameSize) {
    app::Options options = small_capture();
    EXPECT_GT(app::address_space_needed(options, 16), app::address_space_needed(options, 2));
    const uint64_t small = app::resident_needed(options);
    options.scene.width = 3840;
    options.scene.height = 2160;
    EXPECT_GT(app::resident_needed(options), small + 3840 * 2160 * 4);
    // Generous limits, or none, pass.
    const app::MemoryLimit plenty{uint64_t{64} << 30, "ulimit -v"};
    EXPECT_TRUE(app::check_memory_limits(options, plenty, plenty, 32).has_value());
    EXPECT_TRUE(app::check_memory_limits(options, std::nullopt, std::nullopt, 32).has_value());
}

// A copy of this process's cgroup tree under a test folder, with a memory limit in its own
// cgroup's file (v2 memory.max, or v1 memory.limit_in_bytes where the memory controller is v1).
TEST(MemoryLimits, TheCgroupMemoryLimitIsReadFromTheProcesssOwnCgroup) {
    const fs::path root = vkshade_test::fresh_dir("cgroup");
    std::ifstream cgroups("/proc/self/cgroup");
    std::string line;
    fs::path limit_file;
    while (std::getline(cgroups, line)) {
        const size_t first = line.find(':');
        const size_t second = line.find(':', first + 1);
        const std::string controllers = "," + line.substr(first + 1, second - first - 1) + ",";
        const std::string path = line.substr(second + 1);
        if (controllers.find(",memory,") != std::string::npos) {
            limit_file = root.string() + "/memory" + path + "/memory.limit_in_bytes";
        } else if (controllers == ",," && limit_file.empty()) {
            limit_file = root.string() + path + "/memory.max";
        }
    }
    ASSERT_FALSE(limit_file.empty()) << "/proc/self/cgroup names no cgroup";
    fs::create_directories(limit_file.parent_path());
    std::ofstream(limit_file) << (64 * kMiB) << "\n";
    const auto found = app::cgroup_memory_limit(root.string());
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(found->bytes, 64 * kMiB);
    EXPECT_EQ(fs::path(found->source).lexically_normal(), limit_file.lexically_normal());
    const auto r = app::check_memory_limits(small_capture(), std::nullopt, found, 2);
    ASSERT_FALSE(r.has_value());
    EXPECT_NE(r.error().message.find("the cgroup's memory limit is 64 MiB"), std::string::npos)
        << r.error().message;
    // "max" (v2) is no limit.
    std::ofstream(limit_file) << "max\n";
    EXPECT_FALSE(app::cgroup_memory_limit(root.string()).has_value());
}

// AddressSanitizer maps terabytes of shadow memory at start: an ASan build cannot run under
// `ulimit -v` at all, so this test of the binary exists only in the other builds (the tests above
// check the same refusal in every build).
#if !defined(__SANITIZE_ADDRESS__)
TEST(MemoryLimits, UlimitV300000IsRefusedInOneLineNotAnAbort) {
    const fs::path out = vkshade_test::fresh_dir("out");
    const auto r = vkshade_test::run_child(
        "/bin/sh",
        {"-c", "ulimit -v 300000 && exec \"$0\" \"$@\"", VKSHADE_BINARY, "--frames", "1", "--size",
         "64x48", "--quiet", "--out", out.string()},
        vkshade_test::test_dir() / "log_ulimit");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("vkshade: error: ulimit -v: the address-space limit is 293 MiB; a "
                         "capture of 64x48 frames needs about "),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
    EXPECT_FALSE(fs::exists(out));
}

// The estimate is not a refusal of every limit: under 1.5 GB a small capture with 2 lavapipe
// threads runs.
TEST(MemoryLimits, ACaptureRunsUnderALimitAboveTheEstimate) {
    const fs::path out = vkshade_test::fresh_dir("out");
    const auto r = vkshade_test::run_child(
        "/bin/sh",
        {"-c", "ulimit -v 1500000 && export LP_NUM_THREADS=2 && exec \"$0\" \"$@\"", VKSHADE_BINARY,
         "--frames", "1", "--size", "64x48", "--quiet", "--out", out.string()},
        vkshade_test::test_dir() / "log_ulimit");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "frame_0000.png"));
}
#endif

}  // namespace
