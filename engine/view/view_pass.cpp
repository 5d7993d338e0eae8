// engine/view/view_pass.cpp — the scene passes, then the composite in the target's render pass.
#include "engine/view/view_pass.h"

#include <array>
#include <utility>

namespace engine::view {

Result<ViewPass> ViewPass::create(const Context& context, const OffscreenRenderer& renderer,
                                  const ViewSettings& settings, bool srgb, MeshLoader loader,
                                  VkPipelineCache cache) {
    ViewPass p;
    auto view = CompareView::create(context, renderer.target().render_pass(),
                                    renderer.frames_in_flight(), std::move(loader), cache);
    if (!view) {
        return std::unexpected(view.error());
    }
    p.view_ = std::move(*view);
    p.view_.set_shortcuts(renderer.shortcuts());  // the shortcuts the renderer's owner chose
    p.settings_ = settings;
    p.srgb_ = srgb;
    return p;
}

Result<void> ViewPass::prepare(const SceneParams& params, double t) {
    return view_.prepare(params, settings_, t);
}

Result<void> ViewPass::record(VkCommandBuffer cmd, uint32_t slot, const RenderTarget& target,
                              const SceneParams& params, double t) {
    if (auto scenes = view_.record_scenes(cmd, slot, params, settings_, t); !scenes) {
        return scenes;
    }
    // The composite covers every pixel; the clear only gives the depth attachment a value.
    std::array<VkClearValue, 2> clears{};
    clears[0].color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = target.render_pass();
    begin.framebuffer = target.framebuffer();
    begin.renderArea = {{0, 0}, target.extent()};
    begin.clearValueCount = static_cast<uint32_t>(clears.size());
    begin.pClearValues = clears.data();
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    view_.record_composite(cmd, slot, {{0, 0}, target.extent()}, settings_, srgb_);
    vkCmdEndRenderPass(cmd);
    return {};
}

}  // namespace engine::view
