// engine/view/scene_targets.cpp — the scene render pass and the float targets.
#include "engine/view/scene_targets.h"

#include <array>

#include "engine/core/render_pass.h"

namespace engine::view {

Result<RenderPassHandle> create_scene_pass(const Context& context, VkFormat depth_format) {
    RenderPassDesc desc;
    desc.name = "scene";
    desc.color_format = kSceneFormat;
    desc.depth_format = depth_format;
    desc.color_final_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    // Before: the same frame slot's previous composite read the colour (its fence was waited, but
    // the layout transition from UNDEFINED must still come after that read). After: the
    // composite's fragment shader samples it.
    desc.before = {VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0};
    desc.after = {VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT};
    return create_render_pass(context, desc);
}

Result<SceneTarget> SceneTarget::create(const Context& context, VkRenderPass pass,
                                        VkFormat depth_format, VkExtent2D extent) {
    SceneTarget t;
    auto color = GpuImage::create(context, kSceneFormat, extent,
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
                                  VK_IMAGE_ASPECT_COLOR_BIT);
    if (!color) {
        return std::unexpected(color.error());
    }
    t.color_ = std::move(*color);
    auto depth =
        GpuImage::create(context, depth_format, extent, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                         VK_IMAGE_ASPECT_DEPTH_BIT);
    if (!depth) {
        return std::unexpected(depth.error());
    }
    t.depth_ = std::move(*depth);
    const std::array<VkImageView, 2> views{t.color_.view(), t.depth_.view()};
    auto framebuffer = create_framebuffer(context.device(), pass, views, extent, "scene");
    if (!framebuffer) {
        return std::unexpected(framebuffer.error());
    }
    t.framebuffer_ = std::move(*framebuffer);
    return t;
}

}  // namespace engine::view
