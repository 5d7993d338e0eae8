// app/viewer/panel_cache.h — the panel's pixels, kept between frames while ImGui draws the same.
//
// On lavapipe, rasterising the panel (about 300×600 blended, textured pixels and a thousand glyph
// quads) costs more than the lit scene beside it. The panel changes only on input and when its
// numbers refresh (4 times a second), so it is drawn only when ImGui's draw data changes. Where
// the window's image keeps its pixels between frames (MIT-SHM's one image, Presenter::keeps_pixels)
// the panel stays in the window image itself: a frame that changes nothing in it clears and draws
// only the view. Elsewhere (a swapchain) the panel is drawn into an image of its own and copied
// into the window image next to the 3D view. Whenever ImGui draws outside the panel's column (a
// popup, a tooltip, the mesh list), the cache steps aside and ImGui draws straight into the window
// pass as usual. It is one of the throughput shortcuts: with `--shortcuts off` the viewer draws
// ImGui into every frame (Viewer::record).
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
        kReuse,    ///< the kept pixels are this frame's panel (own image: copy it)
        kRefresh,  ///< draw ImGui and keep it (in_window(): into the window pass, then
                   ///< note_drawn_in_window; else into the own image, then copy it)
    };

    /// With `in_window` the panel is kept in the window's image (FrameLoop::keeps_pixels): no
    /// image or pass of its own. Otherwise an image pass compatible with the window pass
    /// (`color` and `depth` formats), so ImGui's pipeline draws there too.
    static engine::Result<PanelCache> create(const engine::Context& context, VkFormat color,
                                             VkFormat depth, bool in_window);
    PanelCache() = default;

    /// What this frame does with ImGui's finished `draw_data`, whose panel is the column
    /// [0, `column`) × [0, `height`) of framebuffer pixels. `window_holds_last_frame`
    /// (Frame::holds_last_frame) says whether the window image still shows the last frame.
    Plan plan(const ImDrawData& draw_data, VkExtent2D column, bool window_holds_last_frame);
    /// Whether the kept panel lives in the window image.
    bool in_window() const { return in_window_; }
    /// After a kRefresh drawn into the window pass (in_window()): the column now shows it.
    void note_drawn_in_window(VkExtent2D column);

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
    Plan choose(const ImDrawData& draw_data, VkExtent2D column);
    static void serialise(const ImDrawData& draw_data, std::vector<char>& out);
    /// Whether `draw_data` serialises to `kept`, compared in place (no second copy).
    static bool matches(const ImDrawData& draw_data, const std::vector<char>& kept);

    const engine::Context* context_ = nullptr;
    bool in_window_ = false;
    VkFormat color_format_ = VK_FORMAT_UNDEFINED;
    engine::RenderPassHandle pass_;
    engine::GpuImage image_;
    engine::FramebufferHandle framebuffer_;
    VkImageView depth_view_ = VK_NULL_HANDLE;
    bool valid_ = false;
    uint64_t refreshes_ = 0;
    // The draw data the kept pixels show (vertices, indices and commands, byte for byte), and
    // this frame's, which becomes it once a refresh is recorded (valid until ImGui's next frame).
    std::vector<char> cached_;
    const ImDrawData* planned_ = nullptr;
    VkExtent2D framebuffer_extent_{0, 0};  // the column the kept pixels cover
};

}  // namespace viewer
