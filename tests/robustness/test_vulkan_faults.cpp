// tests/robustness/test_vulkan_faults.cpp — Vulkan faults in a real run (issue 7, item 5). The
// binary runs as a user runs it, with VK_LAYER_VKSHADE_fault (tests/fault_layer/) between it and
// the validation layer, and one chosen call fails the way a driver may fail it:
// VK_ERROR_DEVICE_LOST for the calls that hand work to the device or wait on it, out-of-memory for
// the rest.
//
// The sweep makes every VkResult call that a headless capture makes fail, at its first and its
// second call, and checks what a user gets: exit 1, one line naming the call and the error, no
// hang, no crash, no validation message, and a --out folder with only whole frames and a
// capture.json that counts them. kCaptureCalls must list exactly the calls a capture makes, so a
// new Vulkan call in the engine fails TheSweepCoversEveryCallACaptureMakes until it is swept too.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/capture/capture.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;
using vkshade_test::frame_name;
using vkshade_test::is_complete_png;
using vkshade_test::leftover_temporaries;
using vkshade_test::read_file;
using vkshade_test::read_json;

/// What a user should see when the call fails.
enum class Outcome {
    kFails,     ///< exit 1 with one "vkshade: error:" line naming the call and the VkResult
    kWarns,     ///< a cache call: one warning naming it, and the capture completes (exit 0)
    kTeardown,  ///< the last wait before exit: every frame is already on disk (exit 0)
};

struct CallCase {
    const char* function;
    const char* result;
    Outcome outcome = Outcome::kFails;
};

constexpr const char* kLost = "VK_ERROR_DEVICE_LOST";
constexpr const char* kHost = "VK_ERROR_OUT_OF_HOST_MEMORY";
constexpr const char* kDevice = "VK_ERROR_OUT_OF_DEVICE_MEMORY";

/// Every VkResult call `vkshade --frames 3 --validation` makes on lavapipe, and the error a driver
/// could return from it.
const std::vector<CallCase> kCaptureCalls = {
    {"vkCreateInstance", kHost},
    {"vkCreateDebugUtilsMessengerEXT", kHost},
    {"vkEnumeratePhysicalDevices", kHost},
    {"vkCreateDevice", kHost},
    {"vkCreateCommandPool", kHost},
    {"vkCreatePipelineCache", kHost, Outcome::kWarns},
    {"vkCreateBuffer", kHost},
    {"vkAllocateMemory", kDevice},
    {"vkBindBufferMemory", kDevice},
    {"vkMapMemory", kHost},
    {"vkCreateImage", kHost},
    {"vkBindImageMemory", kDevice},
    {"vkCreateImageView", kHost},
    {"vkCreateRenderPass", kHost},
    {"vkCreateFramebuffer", kHost},
    {"vkCreateDescriptorSetLayout", kHost},
    {"vkCreatePipelineLayout", kHost},
    {"vkCreateDescriptorPool", kHost},
    {"vkAllocateDescriptorSets", kHost},
    {"vkAllocateCommandBuffers", kHost},
    {"vkCreateFence", kHost},
    {"vkCreateQueryPool", kHost},
    {"vkBeginCommandBuffer", kHost},
    {"vkEndCommandBuffer", kHost},
    {"vkQueueSubmit", kLost},
    {"vkQueueWaitIdle", kLost},
    {"vkCreateShaderModule", kHost},
    {"vkCreateGraphicsPipelines", kHost},
    {"vkResetCommandBuffer", kHost},
    {"vkResetFences", kDevice},
    {"vkWaitForFences", kLost},
    {"vkGetPipelineCacheData", kHost, Outcome::kWarns},
    {"vkDeviceWaitIdle", kLost, Outcome::kTeardown},
};

constexpr int kFrames = 3;

using vkshade_test::test_dir;

struct FaultRun {
    int exit_code = -1;
    std::string err;
    std::map<std::string, uint64_t> calls;  ///< what the layer counted, at vkDestroyInstance
};

/// Runs vkshade with the fault layer; `fault` is "FUNCTION@CALL=RESULT", or "" for none. Each run
/// has its own pipeline-cache folder, so every run starts from the same (empty) cache.
FaultRun run_with_layer(const std::vector<std::string>& args, const std::string& fault,
                        const std::string& name) {
    const fs::path dir = test_dir() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    vkshade_test::ChildOptions options;
    options.extra_env = {"XDG_DATA_HOME=" VKSHADE_FAULT_LAYER_HOME, "VKSHADE_FAULT_LAYER=1",
                         "VKSHADE_FAULT=" + fault,
                         "VKSHADE_FAULT_CALLS=" + (dir / "calls.txt").string(),
                         "XDG_CACHE_HOME=" + (dir / "cache").string()};
    const auto r = vkshade_test::run_child(VKSHADE_BINARY, args, dir / "log", options);
    FaultRun run{r.exit_code, r.err, {}};
    std::istringstream calls(read_file(dir / "calls.txt"));
    std::string function;
    uint64_t count = 0;
    while (calls >> function >> count) {
        run.calls[function] = count;
    }
    return run;
}

std::vector<std::string> capture_args(const fs::path& out, int frames = kFrames) {
    return {"--frames",     std::to_string(frames), "--size",  "160x120",
            "--move-light", "--validation",         "--quiet", "--out",
            out.string()};
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    return lines;
}

/// The lines vkshade itself printed: the layer's own line ("call N of ... returns ...") and the
/// loader's account of a failed vkCreateDevice are not vkshade's.
std::vector<std::string> vkshade_lines(const std::string& err) {
    std::vector<std::string> mine;
    for (const std::string& line : lines_of(err)) {
        if (!line.starts_with("VK_LAYER_VKSHADE_fault:") &&
            !line.starts_with("vkshade: loader error: vkCreateDevice:")) {
            mine.push_back(line);
        }
    }
    return mine;
}

/// The --out folder holds only whole frames [0, n) and, when it exists, a capture.json that says
/// it is partial (or complete) with exactly those n frames.
void expect_consistent_folder(const fs::path& out, bool complete, const std::string& context) {
    if (!fs::exists(out)) {
        EXPECT_FALSE(complete) << context << ": no --out folder";
        return;  // it failed before anything was written: nothing to check
    }
    EXPECT_TRUE(leftover_temporaries(out).empty()) << context;
    int frames = 0;
    while (fs::exists(out / frame_name(frames))) {
        EXPECT_TRUE(is_complete_png(out / frame_name(frames))) << context << ": " << frames;
        ++frames;
    }
    EXPECT_FALSE(fs::exists(out / frame_name(frames + 1))) << context << ": a gap in the frames";
    const nlohmann::json doc = read_json(out / "capture.json");
    ASSERT_TRUE(doc.is_object()) << context << ": the folder has no capture.json";
    EXPECT_EQ(doc["partial"], !complete) << context;
    EXPECT_EQ(doc["frames_completed"], frames) << context;
    EXPECT_EQ(doc["frames"].size(), static_cast<size_t>(frames)) << context;
    if (complete) {
        EXPECT_EQ(frames, kFrames) << context;
    }
}

/// Test names print the function, not the struct's bytes.
void PrintTo(const CallCase& c, std::ostream* os) {
    *os << c.function << " -> " << c.result;
}

class EachCall : public ::testing::TestWithParam<CallCase> {};

TEST_P(EachCall, FailsWithOneLineNamingItAndLeavesOnlyWholeFiles) {
    const CallCase c = GetParam();
    for (const int call : {1, 2}) {
        const std::string fault =
            std::string(c.function) + "@" + std::to_string(call) + "=" + c.result;
        const fs::path out = test_dir() / ("out" + std::to_string(call));
        fs::remove_all(out);
        const FaultRun run = run_with_layer(capture_args(out), fault, "run" + std::to_string(call));
        const auto counted = run.calls.find(c.function);
        const bool fired = counted != run.calls.end() && counted->second >= uint64_t(call);
        if (call == 1) {
            // A run whose first call fails may stop before vkDestroyInstance writes the counts;
            // the layer's own line says it fired.
            ASSERT_NE(run.err.find("VK_LAYER_VKSHADE_fault: call 1 of " + std::string(c.function)),
                      std::string::npos)
                << fault << ": the capture never called " << c.function << "\n"
                << run.err;
        } else if (!fired && run.err.find("VK_LAYER_VKSHADE_fault: call") == std::string::npos) {
            EXPECT_EQ(run.exit_code, 0) << fault << " (called once only)\n" << run.err;
            continue;
        }
        const std::vector<std::string> lines = vkshade_lines(run.err);
        switch (c.outcome) {
            case Outcome::kFails: {
                EXPECT_EQ(run.exit_code, 1) << fault << "\n" << run.err;
                ASSERT_EQ(lines.size(), 1u) << fault << ": one line\n" << run.err;
                EXPECT_TRUE(lines[0].starts_with("vkshade: error: " + std::string(c.function)))
                    << fault << "\n"
                    << run.err;
                EXPECT_NE(lines[0].find(c.result), std::string::npos) << fault << "\n" << run.err;
                expect_consistent_folder(out, false, fault);
                break;
            }
            case Outcome::kWarns:
                EXPECT_EQ(run.exit_code, 0) << fault << "\n" << run.err;
                ASSERT_EQ(lines.size(), 1u) << fault << ": one line\n" << run.err;
                EXPECT_TRUE(lines[0].starts_with("vkshade: warning: " + std::string(c.function)))
                    << fault << "\n"
                    << run.err;
                expect_consistent_folder(out, true, fault);
                break;
            case Outcome::kTeardown:
                EXPECT_EQ(run.exit_code, 0) << fault << "\n" << run.err;
                EXPECT_TRUE(lines.empty()) << fault << "\n" << run.err;
                expect_consistent_folder(out, true, fault);
                break;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Sweep, EachCall, ::testing::ValuesIn(kCaptureCalls),
                         [](const ::testing::TestParamInfo<CallCase>& param) {
                             return std::string(param.param.function);
                         });

TEST(VulkanFaults, TheSweepCoversEveryCallACaptureMakes) {
    const fs::path out = test_dir() / "out";
    fs::remove_all(out);
    const FaultRun run = run_with_layer(capture_args(out), "", "baseline");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    expect_consistent_folder(out, true, "no fault");
    std::set<std::string> swept;
    for (const CallCase& c : kCaptureCalls) {
        swept.insert(c.function);
    }
    std::set<std::string> called;
    for (const auto& [function, count] : run.calls) {
        called.insert(function);
    }
    for (const std::string& f : called) {
        EXPECT_TRUE(swept.contains(f)) << "vkshade now calls " << f
                                       << ": add it to kCaptureCalls (and, if the layer does "
                                          "not hook it yet, to tests/fault_layer)";
    }
    for (const std::string& f : swept) {
        EXPECT_TRUE(called.contains(f)) << f << " is swept but the capture no longer calls it";
    }
}

TEST(VulkanFaults, ADeviceLostMidCaptureKeepsTheFramesBeforeItAndResumeCompletesThem) {
    constexpr int kLong = 12;
    const fs::path clean = test_dir() / "clean";
    const fs::path out = test_dir() / "out";
    fs::remove_all(clean);
    fs::remove_all(out);
    const FaultRun reference = run_with_layer(capture_args(clean, kLong), "", "clean");
    ASSERT_EQ(reference.exit_code, 0) << reference.err;
    // One submit per frame after the mesh uploads: the device is lost submitting frame 6.
    const uint64_t uploads = reference.calls.at("vkQueueSubmit") - uint64_t{kLong};
    const std::string fault = "vkQueueSubmit@" + std::to_string(uploads + 7) + "=" + kLost;
    const FaultRun lost = run_with_layer(capture_args(out, kLong), fault, "lost");
    EXPECT_EQ(lost.exit_code, 1) << lost.err;
    const std::vector<std::string> lines = vkshade_lines(lost.err);
    ASSERT_EQ(lines.size(), 1u) << lost.err;
    EXPECT_TRUE(
        lines[0].starts_with("vkshade: error: vkQueueSubmit (frame) failed: "
                             "VK_ERROR_DEVICE_LOST (after "))
        << lines[0];
    EXPECT_NE(lines[0].find("--resume continues it"), std::string::npos) << lines[0];
    const nlohmann::json doc = read_json(out / "capture.json");
    ASSERT_TRUE(doc.is_object());
    EXPECT_EQ(doc["partial"], true);
    EXPECT_EQ(doc["stopped_by"], "vkQueueSubmit (frame) failed: VK_ERROR_DEVICE_LOST");
    const int kept = doc["frames_completed"].get<int>();
    EXPECT_GE(kept, 3);
    EXPECT_LT(kept, kLong);
    for (int k = 0; k < kept; ++k) {
        EXPECT_EQ(read_file(out / frame_name(k)), read_file(clean / frame_name(k))) << k;
    }
    EXPECT_FALSE(fs::exists(out / frame_name(kept))) << "a frame of the lost device was kept";
    EXPECT_TRUE(leftover_temporaries(out).empty());

    // The device is back (a new process): --resume renders the rest, the same images.
    std::vector<std::string> resume = capture_args(out, kLong);
    resume.push_back("--resume");
    const FaultRun resumed = run_with_layer(resume, "", "resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    for (int k = 0; k < kLong; ++k) {
        EXPECT_EQ(read_file(out / frame_name(k)), read_file(clean / frame_name(k))) << k;
    }
    const nlohmann::json done = read_json(out / "capture.json");
    EXPECT_EQ(done["partial"], false);
    EXPECT_EQ(done["resumed_from"], kept);
}

/// Runs a capture that must be refused: one error line, containing each of `parts`; the exit code.
int expect_refused(const std::vector<std::string>& args, const std::string& fault,
                   const std::vector<std::string>& parts, const std::string& heap_mb = "") {
    std::vector<std::string> env_args = args;
    const fs::path dir = test_dir() / "run";
    fs::remove_all(dir);
    fs::create_directories(dir);
    vkshade_test::ChildOptions options;
    options.extra_env = {"XDG_DATA_HOME=" VKSHADE_FAULT_LAYER_HOME, "VKSHADE_FAULT_LAYER=1",
                         "VKSHADE_FAULT=" + fault, "VKSHADE_FAULT_HEAP_MB=" + heap_mb,
                         "XDG_CACHE_HOME=" + (dir / "cache").string()};
    const auto r = vkshade_test::run_child(VKSHADE_BINARY, env_args, dir / "log", options);
    const std::vector<std::string> lines = vkshade_lines(r.err);
    EXPECT_EQ(lines.size(), 1u) << r.err;
    for (const std::string& part : parts) {
        EXPECT_NE(r.err.find(part), std::string::npos) << "missing '" << part << "' in\n" << r.err;
    }
    return r.exit_code;
}

/// A PNG capture's frame slots, each with a read-back buffer.
unsigned capture_slots() {
    return app::capture_frame_slots();
}

TEST(DeviceMemory, ASizeBeyondTheDeviceHeapIsBadInputAndWritesNothing) {
    // 16384 x 16384 RGBA8 + depth + a read-back per slot: over 4 GiB, against a 1 GiB heap.
    const fs::path out = test_dir() / "out";
    fs::remove_all(out);
    const std::string readback = std::to_string(1024 * capture_slots()) + ".0 MiB for " +
                                 std::to_string(capture_slots()) + " read-back buffers";
    const int code =
        expect_refused({"--frames", "1", "--size", "16384x16384", "--out", out.string()}, "",
                       {"vkshade: error: --size: 16384x16384 needs 2048.0 MiB of device memory",
                        readback, "the device's largest heap has 1024.0 MiB"},
                       "1024");
    EXPECT_EQ(code, 2);
    EXPECT_FALSE(fs::exists(out)) << "nothing is written for a size that cannot fit";
}

TEST(DeviceMemory, RunningOutOfMemoryForTheRenderTargetNamesTheSize) {
    const fs::path out = test_dir() / "out";
    fs::remove_all(out);
    const int code = expect_refused(
        {"--frames", "1", "--size", "4096x4096", "--out", out.string()},
        "vkAllocateMemory@1=VK_ERROR_OUT_OF_DEVICE_MEMORY",
        {"vkshade: error: vkAllocateMemory (image) failed: VK_ERROR_OUT_OF_DEVICE_MEMORY",
         "(the image size 4096x4096 needs " + std::to_string(128 + 64 * capture_slots()) +
             ".0 MiB for its images and read-back buffers)"});
    EXPECT_EQ(code, 1);
    EXPECT_FALSE(fs::exists(out));
}

TEST(DeviceMemory, AMeshBeyondTheDeviceHeapIsRefusedFromItsParametersBeforeItIsMade) {
    // A 1024 x 1024 sphere: 48 MiB of vertices and indices, against a 16 MiB heap. The size is
    // known from the parameters, so it is bad input before the mesh is made or anything written.
    const fs::path out = test_dir() / "out";
    fs::remove_all(out);
    const int code =
        expect_refused({"--frames", "1", "--size", "160x120", "--mesh", "sphere", "--sphere-rings",
                        "1024", "--sphere-segments", "1024", "--out", out.string()},
                       "",
                       {"vkshade: error: --sphere-rings: 1024 rings x 1024 segments make a sphere "
                        "of 2095104 triangles, about 48.0 MiB of vertices and indices: more than "
                        "the device's largest heap (16.0 MiB)"},
                       "16");
    EXPECT_EQ(code, 2);
    EXPECT_FALSE(fs::exists(out)) << "refused before anything is written";
    // The teapot at its largest documented tessellation: 67M triangles, refused at once where it
    // would otherwise take minutes and gigabytes of host memory to make.
    const auto start = std::chrono::steady_clock::now();
    const int teapot =
        expect_refused({"--frames", "1", "--size", "160x120", "--mesh", "teapot",
                        "--teapot-segments", "1024", "--out", out.string()},
                       "",
                       {"vkshade: error: --teapot-segments: 1024 segments a patch side make a "
                        "teapot of 67108864 triangles, about ",
                        "the device's largest heap (1024.0 MiB)"},
                       "1024");
    EXPECT_EQ(teapot, 2);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 30.0)
        << "refused from the parameters, not after making the mesh";
}

}  // namespace
