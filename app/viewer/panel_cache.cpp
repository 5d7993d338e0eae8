// app/viewer/panel_cache.cpp — the panel image, its pass, the change test and the copy.
#include "app/viewer/panel_cache.h"

#include <array>
#include <cassert>
#include <cstring>

#include "app/viewer/frame_loop.h"
#include "app/viewer/panel.h"
#include "engine/core/render_pass.h"

namespace viewer {

namespace {

// Feeds `sink(bytes, size)` what decides the draw data's pixels: the display size, every vertex
// and index, and each command's fields (field by field: ImDrawCmd has padding, whose bytes mean
// nothing).
template <typename Sink>
void walk(const ImDrawData& data, Sink&& sink) {
    sink(&data.DisplaySize, sizeof(data.DisplaySize));
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList& list = *data.CmdLists[n];
        sink(list.VtxBuffer.Data, size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
        sink(list.IdxBuffer.Data, size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list.CmdBuffer) {
            sink(&cmd.ClipRect, sizeof(cmd.ClipRect));
            sink(&cmd.TextureId, sizeof(cmd.TextureId));
            sink(&cmd.VtxOffset, sizeof(cmd.VtxOffset));
            sink(&cmd.IdxOffset, sizeof(cmd.IdxOffset));
            sink(&cmd.ElemCount, sizeof(cmd.ElemCount));
        }
    }
}

}  // namespace

engine::Result<PanelCache> PanelCache::create(const engine::Context& context, VkFormat color,
                                              VkFormat depth, bool in_window) {
    PanelCache c;
    c.context_ = &context;
    c.color_format_ = color;
    c.in_window_ = in_window;
    if (in_window) {
        return c;  // the window image keeps the pixels: nothing of its own to make
    }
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
    c.pass_ = std::move(*pass);
    return c;
}

void PanelCache::serialise(const ImDrawData& data, std::vector<char>& out) {
    out.clear();
    walk(data, [&](const void* bytes, size_t size) {
        if (size > 0) {
            const char* b = static_cast<const char*>(bytes);
            out.insert(out.end(), b, b + size);
        }
    });
}

bool PanelCache::matches(const ImDrawData& data, const std::vector<char>& kept) {
    size_t at = 0;
    bool same = true;
    walk(data, [&](const void* bytes, size_t size) {
        if (!same || size == 0) {
            return;
        }
        same = at + size <= kept.size() && std::memcmp(kept.data() + at, bytes, size) == 0;
        at += size;
    });
    return same && at == kept.size();
}

PanelCache::Plan PanelCache::plan(const ImDrawData& data, VkExtent2D column,
                                  bool window_holds_last_frame) {
    if (in_window_ && !window_holds_last_frame) {
        valid_ = false;  // a new window image (a resize), or none kept
    }
    const Plan p = choose(data, column);
    if (in_window_ && p == Plan::kDirect) {
        valid_ = false;  // this frame draws the column with what lies outside it
    }
    return p;
}

void PanelCache::note_drawn_in_window(VkExtent2D column) {
    assert(planned_ != nullptr && "note_drawn_in_window without plan()");
    serialise(*planned_, cached_);
    framebuffer_extent_ = column;
    valid_ = true;
    ++refreshes_;
}

PanelCache::Plan PanelCache::choose(const ImDrawData& data, VkExtent2D column) {
    if (context_ == nullptr || column.width == 0) {
        return Plan::kDirect;
    }
    // What ImGui draws, not its clip rectangles (a window's first command clips to the whole
    // display): a visible vertex right of the column means a popup or tooltip over the view.
    // (Anti-aliased edges end in a transparent fringe half a pixel out; it shows nothing.)
    const float limit_x = float(column.width) / data.FramebufferScale.x;
    for (int n = 0; n < data.CmdListsCount; ++n) {
        for (const ImDrawVert& v : data.CmdLists[n]->VtxBuffer) {
            if (v.pos.x > limit_x && (v.col & IM_COL32_A_MASK) != 0) {
                return Plan::kDirect;
            }
        }
    }
    planned_ = &data;
    if (valid_ && framebuffer_extent_.width == column.width &&
        framebuffer_extent_.height == column.height && matches(data, cached_)) {
        return Plan::kReuse;
    }
    return Plan::kRefresh;
}

bool PanelCache::needs_new_image(VkExtent2D column, VkImageView depth) const {
    const VkExtent2D have = image_.extent();
    return have.width < column.width || have.height < column.height || depth != depth_view_ ||
           framebuffer_extent_.width != column.width || framebuffer_extent_.height != column.height;
}

engine::Result<void> PanelCache::make_image(VkExtent2D column, VkImageView depth) {
    valid_ = false;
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

void PanelCache::begin_refresh(VkCommandBuffer cmd, VkExtent2D column) {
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
    assert(planned_ != nullptr && "begin_refresh without plan()");
    serialise(*planned_, cached_);
    valid_ = true;
    ++refreshes_;
}

void PanelCache::record_copy(VkCommandBuffer cmd, VkImage target, VkExtent2D column) const {
    VkImageCopy region{};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.extent = {column.width, column.height, 1};
    vkCmdCopyImage(cmd, image_.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

}  // namespace viewer
