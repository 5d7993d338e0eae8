// tests/viewer/test_viewer_faults.cpp — Vulkan faults in the desktop viewer (issue 7, item 5): the
// real viewer under Xvfb with VK_LAYER_VKSHADE_fault (tests/fault_layer/), one call failing as a
// driver may fail it. The viewer must end within seconds with exit 1 and one line naming the
// operation, never hang on a dead device or crash, and say nothing from the validation layer.
//
// The sweep fails the first call of each VkResult function the viewer makes (kViewerCalls, kept
// equal to what a session calls by TheSweepCoversEveryCallTheViewerMakes), and the first call of
// ImGui's backend drawing the panel; a device lost in the middle of a session is its own test.
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/viewer_session.h"

namespace {

using namespace vkshade_viewer_test;

struct ViewerCase {
    const char* function;
    int call = 1;
    const char* result = "VK_ERROR_OUT_OF_HOST_MEMORY";
    /// What the error line names, when not the function: ImGui's backend calls Vulkan itself.
    const char* operation = nullptr;
    /// Run with `--present shm --vsync off` (the MIT-SHM path, app/viewer/shm_present.h).
    bool shm = false;
};

void PrintTo(const ViewerCase& c, std::ostream* os) {
    *os << c.function << "@" << c.call << " -> " << c.result << (c.shm ? " (MIT-SHM)" : "");
}

constexpr const char* kLost = "VK_ERROR_DEVICE_LOST";
constexpr const char* kFonts = "ImGui_ImplVulkan_CreateFontsTexture";

/// Every VkResult function `vkshade --validation` (the viewer) calls on lavapipe.
const std::vector<ViewerCase> kViewerCalls = {
    {"vkCreateInstance"},
    {"vkCreateDebugUtilsMessengerEXT"},
    {"vkEnumeratePhysicalDevices"},
    {"vkCreateDevice"},
    {"vkCreateCommandPool"},
    {"vkGetPhysicalDeviceSurfaceSupportKHR", 1, "VK_ERROR_SURFACE_LOST_KHR"},
    {"vkGetPhysicalDeviceSurfaceCapabilitiesKHR", 1, "VK_ERROR_SURFACE_LOST_KHR"},
    {"vkGetPhysicalDeviceSurfaceFormatsKHR", 1, "VK_ERROR_SURFACE_LOST_KHR"},
    {"vkCreateSwapchainKHR", 1, "VK_ERROR_SURFACE_LOST_KHR"},
    {"vkGetSwapchainImagesKHR"},
    {"vkCreateRenderPass"},
    {"vkCreateImageView"},
    {"vkCreateFramebuffer"},
    {"vkCreateSemaphore"},
    {"vkCreateFence"},
    {"vkAllocateCommandBuffers"},
    {"vkCreateQueryPool"},
    {"vkCreateDescriptorPool"},
    {"vkCreateDescriptorSetLayout"},
    {"vkAllocateDescriptorSets"},
    {"vkCreatePipelineLayout"},
    {"vkCreateShaderModule"},
    {"vkCreateGraphicsPipelines"},
    {"vkCreateSampler", 1, "VK_ERROR_OUT_OF_HOST_MEMORY", "ImGui_ImplVulkan_Init"},
    {"vkCreateImage"},  // the window's depth image
    {"vkAllocateMemory", 1, "VK_ERROR_OUT_OF_DEVICE_MEMORY"},
    {"vkBindImageMemory", 1, "VK_ERROR_OUT_OF_DEVICE_MEMORY"},
    {"vkCreateBuffer"},
    {"vkBindBufferMemory", 1, "VK_ERROR_OUT_OF_DEVICE_MEMORY"},
    {"vkMapMemory", 1, "VK_ERROR_MEMORY_MAP_FAILED"},
    {"vkFlushMappedMemoryRanges", 1, "VK_ERROR_OUT_OF_HOST_MEMORY", kFonts},
    {"vkBeginCommandBuffer"},
    {"vkEndCommandBuffer"},
    {"vkQueueSubmit", 1, kLost},
    {"vkQueueWaitIdle", 1, kLost},
    {"vkWaitForFences", 1, kLost},
    {"vkResetFences"},
    {"vkResetCommandBuffer"},
    {"vkAcquireNextImageKHR", 1, kLost},
    {"vkQueuePresentKHR", 1, kLost},
};

/// Called in a session but not swept: the context's destructor waits for the device once, after
/// the viewer's own (bounded) waits, with nothing left that a failure could change. The viewer
/// itself calls vkDeviceWaitIdle only after a lost device, where the spec bounds it.
const std::set<std::string> kTeardownOnly = {"vkDeviceWaitIdle"};

/// The fault layer's environment for one run; `fault` "" fails nothing.
std::vector<std::string> fault_env(const std::string& fault, const fs::path& calls = {}) {
    std::vector<std::string> e = {"XDG_DATA_HOME=" VKSHADE_FAULT_LAYER_HOME,
                                  "VKSHADE_FAULT_LAYER=1", "VKSHADE_FAULT=" + fault};
    if (!calls.empty()) {
        e.push_back("VKSHADE_FAULT_CALLS=" + calls.string());
    }
    return e;
}

class ViewerCall : public ViewerSession, public ::testing::WithParamInterface<ViewerCase> {
  protected:
    bool wants_window_manager() const override { return false; }  // the viewer ends on its own
};

TEST_P(ViewerCall, EndsWithOneLineNamingItAndNoHang) {
    const ViewerCase c = GetParam();
    const std::string fault =
        std::string(c.function) + "@" + std::to_string(c.call) + "=" + c.result;
    auto e = env();
    const auto extra = fault_env(fault);
    e.insert(e.end(), extra.begin(), extra.end());
    std::vector<std::string> args{VKSHADE_BINARY, "--validation", "--out",
                                  (dir_ / "shots").string()};
    if (c.shm) {
        args.insert(args.end(), {"--present", "shm", "--vsync", "off"});
    }
    viewer_ = Child(args, e, dir_ / "viewer.out", dir_ / "viewer.err");
    ASSERT_GT(viewer_.pid(), 0);
    // Each of these calls comes while the viewer starts or draws its first frames.
    ASSERT_TRUE(wait_until([&] { return !viewer_.running(); }, 30000ms))
        << fault << ": the viewer is still running\n"
        << read_file(dir_ / "viewer.err");
    const std::string err = read_file(dir_ / "viewer.err");
    EXPECT_EQ(viewer_.exit_code(), 1) << fault << "\n" << err;
    EXPECT_NE(
        err.find("VK_LAYER_VKSHADE_fault: call " + std::to_string(c.call) + " of " + c.function),
        std::string::npos)
        << err;
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) {
        // The loader's account of a failed vkCreateDevice is not the viewer's.
        if (!line.starts_with("VK_LAYER_VKSHADE_fault:") &&
            !line.starts_with("vkshade: loader error: vkCreateDevice:")) {
            lines.push_back(line);
        }
    }
    ASSERT_EQ(lines.size(), 1u) << fault << ": one line\n" << err;
    const std::string operation = c.operation != nullptr ? c.operation : c.function;
    EXPECT_TRUE(lines[0].starts_with("vkshade: error: " + operation)) << fault << "\n" << err;
    EXPECT_NE(lines[0].find(c.result), std::string::npos) << fault << "\n" << err;
}

INSTANTIATE_TEST_SUITE_P(Sweep, ViewerCall, ::testing::ValuesIn(kViewerCalls),
                         [](const ::testing::TestParamInfo<ViewerCase>& param) {
                             return std::string(param.param.function);
                         });

// ImGui's backend reports its failures through a callback it then ignores (1.86 binds and maps
// the buffer it failed to create); the viewer ends at the first one. Its font texture is the
// second image the viewer makes (after the window's depth image). The engine never flushes mapped
// memory, so the second flush is the backend's upload of the panel's first frame.
INSTANTIATE_TEST_SUITE_P(
    ImGuiDrawing, ViewerCall,
    ::testing::Values(ViewerCase{"vkCreateImage", 2, "VK_ERROR_OUT_OF_HOST_MEMORY", kFonts},
                      ViewerCase{"vkBindImageMemory", 2, "VK_ERROR_OUT_OF_DEVICE_MEMORY", kFonts},
                      ViewerCase{"vkFlushMappedMemoryRanges", 2, "VK_ERROR_OUT_OF_HOST_MEMORY",
                                 "ImGui_ImplVulkan_RenderDrawData"}),
    [](const ::testing::TestParamInfo<ViewerCase>& param) {
        return std::string(param.param.function) + "_" + std::to_string(param.param.call);
    });

// The MIT-SHM path makes its window images itself (before the depth image), imports their memory
// and waits for each frame's fence before the put: a failure there is the viewer's error, never a
// quiet fall-back to the swapchain (that is only for a server that refuses the segments).
INSTANTIATE_TEST_SUITE_P(
    MitShm, ViewerCall,
    ::testing::Values(
        ViewerCase{"vkCreateImage", 1, "VK_ERROR_OUT_OF_HOST_MEMORY", nullptr, true},
        ViewerCase{"vkAllocateMemory", 1, "VK_ERROR_OUT_OF_DEVICE_MEMORY", nullptr, true},
        ViewerCase{"vkBindImageMemory", 1, "VK_ERROR_OUT_OF_DEVICE_MEMORY", nullptr, true},
        ViewerCase{"vkCreateImageView", 1, "VK_ERROR_OUT_OF_HOST_MEMORY", nullptr, true},
        ViewerCase{"vkWaitForFences", 3, kLost, nullptr, true}),
    [](const ::testing::TestParamInfo<ViewerCase>& param) {
        return std::string(param.param.function);
    });

TEST_F(ViewerSession, TheSweepCoversEveryCallTheViewerMakes) {
    const fs::path calls = dir_ / "calls.txt";
    ASSERT_NO_FATAL_FAILURE(start_viewer({}, fault_env("", calls)));
    ASSERT_NO_FATAL_FAILURE(expect_clean_exit("Escape"));
    std::set<std::string> swept;
    for (const ViewerCase& c : kViewerCalls) {
        swept.insert(c.function);
    }
    std::set<std::string> called;
    std::istringstream in(read_file(calls));
    std::string function;
    uint64_t count = 0;
    while (in >> function >> count) {
        called.insert(function);
    }
    ASSERT_FALSE(called.empty()) << "the layer wrote no counts to " << calls;
    for (const std::string& f : called) {
        if (kTeardownOnly.contains(f)) {
            continue;
        }
        EXPECT_TRUE(swept.contains(f)) << "the viewer now calls " << f
                                       << ": add it to kViewerCalls (and to tests/fault_layer if "
                                          "the layer does not hook it yet)";
    }
    for (const std::string& f : swept) {
        EXPECT_TRUE(called.contains(f)) << f << " is swept but the viewer no longer calls it";
    }
}

TEST_F(ViewerSession, ADeviceLostWhilePresentingEndsWithOneLineNamingItAndNoHang) {
    // VK_LAYER_VKSHADE_fault (tests/fault_layer/) loses the device at the 1000th present; with
    // --move-light the viewer draws continuously (a few hundred frames a second on lavapipe), so
    // that comes a few seconds after the window.
    ASSERT_NO_FATAL_FAILURE(start_viewer(
        {"--move-light"}, {"XDG_DATA_HOME=" VKSHADE_FAULT_LAYER_HOME, "VKSHADE_FAULT_LAYER=1",
                           "VKSHADE_FAULT=vkQueuePresentKHR@1000=VK_ERROR_DEVICE_LOST"}));
    ASSERT_TRUE(wait_until([&] { return !viewer_.running(); }, 60000ms))
        << "the viewer did not end after losing its device";
    const std::string err = read_file(dir_ / "viewer.err");
    EXPECT_EQ(viewer_.exit_code(), 1) << err;
    EXPECT_NE(err.find("VK_LAYER_VKSHADE_fault: call 1000 of vkQueuePresentKHR"), std::string::npos)
        << err;
    EXPECT_NE(err.find("vkshade: error: vkQueuePresentKHR failed: VK_ERROR_DEVICE_LOST\n"),
              std::string::npos)
        << err;
    EXPECT_EQ(err.find("validation"), std::string::npos) << err;
}

}  // namespace
