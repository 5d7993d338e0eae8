// app/viewer/composite.h — the full-screen pass that shows the scene images in the swapchain.
//
// One small pipeline (composite.vert/.frag, viewer-only shaders) covers the three views: one
// image, Phong | Gouraud split at a column, and the |Phong − Gouraud| heat map. It also applies
// the output encoding, so the sRGB switch needs no new swapchain. It runs first in the swapchain
// render pass; ImGui draws on top in the same pass.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace viewer {

enum class ViewMode { kSingle = 0, kSplit = 1, kDifference = 2 };
const char* to_string(ViewMode mode);

/// Mirrors the push-constant block of composite.frag.
struct CompositeConstants {
    int32_t mode = 0;
    int32_t srgb = 0;
    float split_x = 0.0f;
    float full_scale = 0.1f;
};
static_assert(sizeof(CompositeConstants) == 16, "must match composite.frag's push constants");

class Composite {
  public:
    /// A pipeline for `render_pass` (subpass 0) and `slots` descriptor sets, one per frame in
    /// flight.
    static engine::Result<Composite> create(const engine::Context& context,
                                            VkRenderPass render_pass, uint32_t slots);
    Composite() = default;

    /// Points slot `slot`'s descriptor set at the scene images (after they were recreated). The
    /// set must not be in use by a pending frame.
    void bind_images(uint32_t slot, VkImageView a, VkImageView b);

    /// Records the full-screen draw inside the render pass the caller began.
    void record(VkCommandBuffer cmd, uint32_t slot, VkExtent2D extent,
                const CompositeConstants& constants) const;

  private:
    VkDevice device_ = VK_NULL_HANDLE;
    engine::Handle<VkSampler, vkDestroySampler> sampler_;
    engine::DescriptorSetLayoutHandle set_layout_;
    engine::PipelineLayoutHandle layout_;
    engine::PipelineHandle pipeline_;
    engine::DescriptorPoolHandle pool_;
    std::vector<VkDescriptorSet> sets_;  // freed with the pool
};

}  // namespace viewer
