// app/viewer/scene_targets.h — the float images the viewer draws the scene into before it shows
// them in the window.
//
// The scene is drawn into RGBA32F images (linear, unclamped, like the tests' targets) instead of
// straight into the swapchain: the compare and difference views need Phong and Gouraud side by
// side, the sRGB switch becomes a shader flag rather than a new swapchain, and F12 reads back
// exactly the pixels `--frames` would encode. Each frame in flight owns its own pair, so one
// frame's composite never races the next frame's scene pass.
#pragma once

#include <vulkan/vulkan.h>

#include "engine/core/buffer.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/gpu_image.h"
#include "engine/core/handle.h"
#include "engine/image/image.h"

namespace viewer {

inline constexpr VkFormat kSceneFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

/// Colour + depth render pass that leaves colour in SHADER_READ_ONLY_OPTIMAL for the composite.
engine::Result<engine::RenderPassHandle> create_scene_pass(const engine::Context& context,
                                                           VkFormat depth_format);

/// One scene image: colour (sampled afterwards), depth, framebuffer.
class SceneTarget {
  public:
    static engine::Result<SceneTarget> create(const engine::Context& context, VkRenderPass pass,
                                              VkFormat depth_format, VkExtent2D extent);
    SceneTarget() = default;

    VkFramebuffer framebuffer() const { return framebuffer_.get(); }
    VkImageView view() const { return color_.view(); }
    VkExtent2D extent() const { return color_.extent(); }

    /// Copies the colour image to the host (waits for the queue). The image must be in
    /// SHADER_READ_ONLY_OPTIMAL, as every scene pass leaves it, and is left so.
    engine::Result<engine::ImageRgba32f> read_back(const engine::Context& context) const;

  private:
    engine::GpuImage color_;
    engine::GpuImage depth_;
    engine::FramebufferHandle framebuffer_;
};

}  // namespace viewer
