// engine/view/scene_targets.h — the float images the compare views draw the scene into before the
// composite shows them.
//
// RGBA32F (linear, unclamped, like the tests' targets): the split and difference views need Phong
// and Gouraud side by side, and the difference must see values before 8-bit rounding. Each frame
// in flight owns its own targets, so one frame's composite never races the next frame's scene
// pass.
#pragma once

#include <vulkan/vulkan.h>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/gpu_image.h"
#include "engine/core/handle.h"

namespace engine::view {

inline constexpr VkFormat kSceneFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

/// Colour + depth render pass that leaves colour in SHADER_READ_ONLY_OPTIMAL for the composite.
Result<RenderPassHandle> create_scene_pass(const Context& context, VkFormat depth_format);

/// One scene image: colour (sampled afterwards), depth, framebuffer.
class SceneTarget {
  public:
    static Result<SceneTarget> create(const Context& context, VkRenderPass pass,
                                      VkFormat depth_format, VkExtent2D extent);
    SceneTarget() = default;

    VkFramebuffer framebuffer() const { return framebuffer_.get(); }
    VkImageView view() const { return color_.view(); }
    VkExtent2D extent() const { return color_.extent(); }
    bool exists() const { return static_cast<bool>(framebuffer_); }

  private:
    GpuImage color_;
    GpuImage depth_;
    FramebufferHandle framebuffer_;
};

}  // namespace engine::view
