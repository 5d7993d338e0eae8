// app/viewer/panel_cache.cpp — the three panel keepers and their passes.
#include "app/viewer/panel_cache.h"

#include <array>

#include <imgui.h>

#include "app/viewer/frame_loop.h"
#include "app/viewer/panel.h"
#include "engine/core/render_pass.h"

namespace viewer {

namespace {

void record_view(FrameLoop& loop, const Frame& frame, const float (&clear)[3],
                 const FrameDraws& draws, WindowPass pass) {
    loop.begin_pass(frame, draws.view(), clear, pass);
    draws.scene();
}

// ImGui draws into every frame.
class DirectPanel final : public PanelKeeper {
  public:
    engine::Result<void> record(FrameLoop& loop, const Frame& frame, VkExtent2D column,
                                const float (&clear)[3], const FrameDraws& draws) override {
        record_whole_window(loop, frame, column, clear, draws);
        return {};
    }
};

// The window image keeps the panel (Presenter::keeps_pixels): no image or pass of its own.
class InWindowPanel final : public PanelKeeper {
  public:
    engine::Result<void> record(FrameLoop& loop, const Frame& frame, VkExtent2D column,
                                const float (&clear)[3], const FrameDraws& draws) override {
        if (!frame.holds_last_frame) {
            changes_.forget();  // a new window image (a resize), or none kept
        }
        switch (changes_.plan(*ImGui::GetDrawData(), column)) {
            case PanelChanges::Plan::kReuse:
                // The window image still shows this panel: only the view is cleared and drawn.
                record_view(loop, frame, clear, draws, WindowPass::kKeepOutside);
                vkCmdEndRenderPass(frame.cmd);
                return {};
            case PanelChanges::Plan::kRefresh:
                record_whole_window(loop, frame, column, clear, draws);
                changes_.note_drawn();
                return {};
            case PanelChanges::Plan::kDirect:
                break;
        }
        changes_.forget();  // this frame draws the column with what lies outside it
        record_whole_window(loop, frame, column, clear, draws);
        return {};
    }
    void invalidate() override { changes_.forget(); }
    uint64_t refreshes() const override { return changes_.refreshes(); }

  private:
    PanelChanges changes_;
};

// The panel drawn into an image of its own (where ImGui draws something new) and copied into
// each frame's window image after the view's pass.
class CopiedPanel final : public PanelKeeper {
  public:
    static engine::Result<std::unique_ptr<PanelKeeper>> create(const engine::Context& context,
                                                               VkFormat color, VkFormat depth) {
        auto keeper = std::make_unique<CopiedPanel>();
        keeper->context_ = &context;
        keeper->color_format_ = color;
        // Compatible with the window pass (depth included, though ImGui uses none), so ImGui's
        // pipeline draws here too. Its dependencies order an earlier frame's copy (which read the
        // image) before this pass, and this pass before this frame's copy.
        engine::RenderPassDesc desc =
            window_pass_desc(color, depth, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
        desc.name = "panel";
        auto pass = engine::create_render_pass(context, desc);
        if (!pass) {
            return std::unexpected(pass.error());
        }
        keeper->pass_ = std::move(*pass);
        return std::unique_ptr<PanelKeeper>(std::move(keeper));
    }

    engine::Result<void> record(FrameLoop& loop, const Frame& frame, VkExtent2D column,
                                const float (&clear)[3], const FrameDraws& draws) override {
        const PanelChanges::Plan plan = changes_.plan(*ImGui::GetDrawData(), column);
        if (plan == PanelChanges::Plan::kDirect) {
            record_whole_window(loop, frame, column, clear, draws);
            return {};
        }
        if (plan == PanelChanges::Plan::kRefresh) {
            if (needs_new_image(column, loop.depth_view())) {
                if (auto idle = loop.wait_idle(); !idle) {
                    return idle;
                }
                if (auto made = make_image(column, loop.depth_view()); !made) {
                    return made;
                }
            }
            begin_refresh(frame.cmd, column);
            draws.imgui(frame.cmd);
            vkCmdEndRenderPass(frame.cmd);
            changes_.note_drawn();
        }
        // Only the view is drawn; the panel's pixels come from the own image.
        record_view(loop, frame, clear, draws, WindowPass::kBeforeCopy);
        loop.end_pass_and_copy(frame, [&](VkCommandBuffer cmd, VkImage target) {
            VkImageCopy region{};
            region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
            region.extent = {column.width, column.height, 1};
            vkCmdCopyImage(cmd, image_.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        });
        return {};
    }
    void invalidate() override { changes_.forget(); }
    uint64_t refreshes() const override { return changes_.refreshes(); }

  private:
    bool needs_new_image(VkExtent2D column, VkImageView depth) const {
        const VkExtent2D have = image_.extent();
        return have.width < column.width || have.height < column.height || depth != depth_view_ ||
               framebuffer_extent_.width != column.width ||
               framebuffer_extent_.height != column.height;
    }

    // An image at least `column` large (the window's depth image, as large as the framebuffer,
    // beside it), and a framebuffer of exactly `column`.
    engine::Result<void> make_image(VkExtent2D column, VkImageView depth) {
        changes_.forget();
        framebuffer_ = engine::FramebufferHandle{};
        const VkExtent2D have = image_.extent();
        if (have.width < column.width || have.height < column.height) {
            // Wider than asked, so dragging the panel's edge does not remake it at every step.
            const VkExtent2D size{(column.width + 63u) / 64u * 64u, column.height};
            image_ = engine::GpuImage{};
            auto image = engine::GpuImage::create(
                *context_, color_format_, size,
                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                VK_IMAGE_ASPECT_COLOR_BIT);
            if (!image) {
                return std::unexpected(image.error());
            }
            image_ = std::move(*image);
        }
        const std::array<VkImageView, 2> views{image_.view(), depth};
        auto framebuffer =
            engine::create_framebuffer(context_->device(), pass_.get(), views, column, "panel");
        if (!framebuffer) {
            return std::unexpected(framebuffer.error());
        }
        framebuffer_ = std::move(*framebuffer);
        framebuffer_extent_ = column;
        depth_view_ = depth;
        return {};
    }

    // Begins the panel pass, cleared to the panel's background; the caller records ImGui and
    // ends it. Its end orders the writes before the copy.
    void begin_refresh(VkCommandBuffer cmd, VkExtent2D column) const {
        std::array<VkClearValue, 2> clears{};
        clears[0].color = {{kPanelBackground[0], kPanelBackground[1], kPanelBackground[2], 1.0f}};
        clears[1].depthStencil = {1.0f, 0};
        VkRenderPassBeginInfo begin{};
        begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
        begin.renderPass = pass_.get();
        begin.framebuffer = framebuffer_.get();
        begin.renderArea = {{0, 0}, column};
        begin.clearValueCount = static_cast<uint32_t>(clears.size());
        begin.pClearValues = clears.data();
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    }

    const engine::Context* context_ = nullptr;
    VkFormat color_format_ = VK_FORMAT_UNDEFINED;
    engine::RenderPassHandle pass_;
    engine::GpuImage image_;
    engine::FramebufferHandle framebuffer_;
    VkExtent2D framebuffer_extent_{0, 0};
    VkImageView depth_view_ = VK_NULL_HANDLE;
    PanelChanges changes_;
};

}  // namespace

engine::Result<std::unique_ptr<PanelKeeper>> make_panel_keeper(const engine::Context& context,
                                                               const FrameLoop& loop, bool keep) {
    if (keep && loop.keeps_pixels()) {
        return std::unique_ptr<PanelKeeper>(std::make_unique<InWindowPanel>());
    }
    if (keep && loop.can_copy_into_image()) {
        return CopiedPanel::create(context, loop.color_format(), loop.depth_format());
    }
    return std::unique_ptr<PanelKeeper>(std::make_unique<DirectPanel>());
}

void record_whole_window(const FrameLoop& loop, const Frame& frame, VkExtent2D column,
                         const float (&clear)[3], const FrameDraws& draws) {
    loop.begin_pass(frame, {{0, 0}, frame.extent}, clear, WindowPass::kPresent);
    // The panel's background, where ImGui draws none (panel.cpp).
    VkClearAttachment attachment{};
    attachment.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
    attachment.clearValue.color = {
        {kPanelBackground[0], kPanelBackground[1], kPanelBackground[2], 1.0f}};
    const VkClearRect rect{{{0, 0}, column}, 0, 1};
    if (column.width > 0) {
        vkCmdClearAttachments(frame.cmd, 1, &attachment, 1, &rect);
    }
    draws.scene();
    draws.imgui(frame.cmd);
    vkCmdEndRenderPass(frame.cmd);
}

}  // namespace viewer
