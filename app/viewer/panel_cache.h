// app/viewer/panel_cache.h — the panel's pixels, kept between frames while ImGui draws the same.
//
// On lavapipe, rasterising the panel (about 300×600 blended, textured pixels and a thousand glyph
// quads) costs more than the lit scene beside it. The panel changes only on input and when its
// numbers refresh (4 times a second), so it is drawn into an image of its own when ImGui's draw
// data changes, and otherwise copied into the swapchain image next to the 3D view. Whenever ImGui
// draws outside the panel's column (a popup, a tooltip, the mesh list), the cache steps aside and
// ImGui draws straight into the window pass as usual.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include <imgui.h>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/gpu_image.h"
#include "engine/core/handle.h"

namespace viewer {

class PanelCache {
  public:
    enum class Plan {
        kDirect,   ///< ImGui draws into the window pass (something lies outside the column)
        kReuse,    ///< the cached image holds this frame's panel: copy it
        kRefresh,  ///< draw ImGui into the cached image, then copy it
    };

    /// An image pass compatible with the window pass (`color` and `depth` formats), so ImGui's
    /// pipeline draws into both.
    static engine::Result<PanelCache> create(const engine::Context& context, VkFormat color,
                                             VkFormat depth);
    PanelCache() = default;

    /// What this frame does with ImGui's finished `draw_data`, whose panel is the column
    /// [0, `column`) × [0, `height`) of framebuffer pixels.
    Plan plan(const ImDrawData& draw_data, VkExtent2D column);

    /// Makes the image at least `column` large, drawing with `depth` (the window's depth image,
    /// as large as the framebuffer). Call before record_refresh when plan() said kRefresh; may
    /// wait for frames in flight through `wait_idle`.
    template <typename WaitIdle>
    engine::Result<void> ensure_size(VkExtent2D column, VkImageView depth, WaitIdle&& wait_idle) {
        if (!needs_new_image(column, depth)) {
            return {};
        }
        if (auto idle = wait_idle(); !idle) {
            return idle;
        }
        return make_image(column, depth);
    }

    /// Begins the panel pass (cleared to the panel's background); the caller records ImGui and
    /// ends it. Its end orders the writes before the copy.
    void begin_refresh(VkCommandBuffer cmd, VkExtent2D column);
    /// Copies the column into `target` (in TRANSFER_DST_OPTIMAL, after the window pass).
    void record_copy(VkCommandBuffer cmd, VkImage target, VkExtent2D column) const;
    /// Forgets the cached pixels (a new swapchain, a new format).
    void invalidate() { valid_ = false; }
    uint64_t refreshes() const { return refreshes_; }

  private:
    bool needs_new_image(VkExtent2D column, VkImageView depth) const;
    engine::Result<void> make_image(VkExtent2D column, VkImageView depth);
    static void serialise(const ImDrawData& draw_data, std::vector<char>& out);

    const engine::Context* context_ = nullptr;
    VkFormat color_format_ = VK_FORMAT_UNDEFINED;
    engine::RenderPassHandle pass_;
    engine::GpuImage image_;
    engine::FramebufferHandle framebuffer_;
    VkImageView depth_view_ = VK_NULL_HANDLE;
    bool valid_ = false;
    uint64_t refreshes_ = 0;
    // The draw data the cached image shows (vertices, indices and commands, byte for byte), and
    // this frame's, which becomes it once the refresh is recorded.
    std::vector<char> cached_, pending_;
    VkExtent2D framebuffer_extent_{0, 0};
};

}  // namespace viewer
