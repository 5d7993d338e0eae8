// engine/view/render_view.cpp — a view rendered into an offscreen target and read back.
#include "engine/view/render_view.h"

#include <array>

#include "engine/core/buffer.h"
#include "engine/rendering/offscreen.h"
#include "engine/rendering/render_target.h"
#include "engine/view/compare_view.h"

namespace engine::view {

namespace {

Result<ImageRgba8> render_through_composite(const Context& context, const SceneParams& params,
                                            double t, const ViewSettings& settings,
                                            MeshLoader loader) {
    auto target =
        RenderTarget::create(context, ColorFormat::kRgba8Unorm, params.width, params.height);
    if (!target) {
        return std::unexpected(target.error());
    }
    auto view = CompareView::create(context, target->render_pass(), 1, std::move(loader));
    if (!view) {
        return std::unexpected(view.error());
    }
    if (auto ready = view->prepare(params, settings, t); !ready) {
        return std::unexpected(ready.error());
    }
    auto buffer = Buffer::create(context, target->image_bytes(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                 MemoryUse::kReadback);
    if (!buffer) {
        return std::unexpected(buffer.error());
    }
    Result<void> recorded;
    auto done = context.submit_and_wait([&](VkCommandBuffer cmd) {
        recorded = view->record_scenes(cmd, 0, params, settings, t);
        if (!recorded) {
            return;  // the empty command buffer still submits; the error is reported below
        }
        std::array<VkClearValue, 2> clears{};
        clears[0].color = {{0.0f, 0.0f, 0.0f, 1.0f}};
        clears[1].depthStencil = {1.0f, 0};
        VkRenderPassBeginInfo begin{};
        begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
        begin.renderPass = target->render_pass();
        begin.framebuffer = target->framebuffer();
        begin.renderArea = {{0, 0}, target->extent()};
        begin.clearValueCount = static_cast<uint32_t>(clears.size());
        begin.pClearValues = clears.data();
        vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
        view->record_composite(cmd, 0, {{0, 0}, target->extent()}, settings, params.srgb);
        vkCmdEndRenderPass(cmd);
        target->record_copy_to(cmd, *buffer);
    });
    if (!recorded) {
        return std::unexpected(recorded.error());
    }
    if (!done) {
        return std::unexpected(done.error());
    }
    return target->read_rgba8(*buffer);
}

}  // namespace

Result<ImageRgba8> render_view(const Context& context, const SceneParams& params, double t,
                               const ViewSettings& settings, MeshLoader loader) {
    if (!needs_float_targets(settings, params.srgb)) {
        auto renderer = OffscreenRenderer::create(context, ColorFormat::kRgba8Unorm, params.width,
                                                  params.height, 1, std::move(loader));
        if (!renderer) {
            return std::unexpected(renderer.error());
        }
        return renderer->render_rgba8(params, t);
    }
    return render_through_composite(context, params, t, settings, std::move(loader));
}

}  // namespace engine::view
