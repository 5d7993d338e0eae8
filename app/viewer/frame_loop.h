// app/viewer/frame_loop.h — the window's surface and swapchain, and the frames in flight.
//
// Each FrameData owns what one frame in flight needs: a command buffer, a fence, the semaphore
// that acquire signals, timestamp queries, and the scene images it draws into. begin() waits for
// the slot's previous frame, acquires a swapchain image and hands back a recording command buffer;
// end() submits and presents. A swapchain that is OUT_OF_DATE or SUBOPTIMAL, or whose size no
// longer matches the window, is recreated; a 0×0 window yields no frame until it has a size again.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <optional>

#include "app/viewer/scene_targets.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/core/swapchain.h"

namespace viewer {

inline constexpr uint32_t kFramesInFlight = 2;

/// Owns a VkSurfaceKHR (destroyed with the instance's vkDestroySurfaceKHR).
class Surface {
  public:
    Surface() = default;
    Surface(VkInstance instance, VkSurfaceKHR surface) : instance_(instance), surface_(surface) {}
    Surface(Surface&& other) noexcept;
    Surface& operator=(Surface&& other) noexcept;
    Surface(const Surface&) = delete;
    ~Surface();
    VkSurfaceKHR get() const { return surface_; }

  private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

struct FrameData {
    VkCommandBuffer cmd = VK_NULL_HANDLE;  // freed with the context's pool
    engine::FenceHandle fence;
    engine::SemaphoreHandle image_ready;
    engine::QueryPoolHandle queries;  // start and end timestamps
    bool timestamps_written = false;
    SceneTarget scene_a;  // the drawn mode (Phong in the compare views)
    SceneTarget scene_b;  // Gouraud, for the compare views
};

/// A frame being recorded.
struct Frame {
    uint32_t slot = 0;   ///< index of the FrameData (and of SceneRenderer's uniform buffer)
    uint32_t image = 0;  ///< swapchain image
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
};

class FrameLoop {
  public:
    static engine::Result<FrameLoop> create(const engine::Context& context, Surface surface,
                                            VkExtent2D extent, bool vsync);
    FrameLoop() = default;
    FrameLoop(FrameLoop&& other) noexcept;
    FrameLoop& operator=(FrameLoop&&) = delete;
    FrameLoop(const FrameLoop&) = delete;
    ~FrameLoop();

    /// Waits for the slot's previous frame, acquires an image and begins the command buffer.
    /// nullopt when there is nothing to draw into now (0×0 window, swapchain just recreated).
    engine::Result<std::optional<Frame>> begin(VkExtent2D window_extent);
    /// Ends the command buffer, submits it and presents.
    engine::Result<void> end(const Frame& frame);

    FrameData& data(uint32_t slot) { return frames_[slot]; }
    VkRenderPass render_pass() const { return render_pass_.get(); }
    const engine::Swapchain& swapchain() const { return swapchain_; }
    /// GPU time of the last frame whose fence was waited, from its timestamps.
    std::optional<double> last_gpu_ms() const { return last_gpu_ms_; }
    uint32_t swapchains_created() const { return swapchains_created_; }
    /// Waits for every submitted frame (before resources they use change or go away).
    [[nodiscard]] engine::Result<void> wait_idle() const;

  private:
    engine::Result<bool> recreate(VkExtent2D extent);

    const engine::Context* context_ = nullptr;
    Surface surface_;
    bool vsync_ = true;
    VkSurfaceFormatKHR format_{};
    engine::RenderPassHandle render_pass_;
    engine::Swapchain swapchain_;
    std::array<FrameData, kFramesInFlight> frames_;
    uint32_t next_slot_ = 0;
    std::optional<double> last_gpu_ms_;
    uint32_t swapchains_created_ = 0;
    bool recreate_pending_ = false;
};

}  // namespace viewer
