// engine/view/composite.h — the pass that shows the compare views' float scene images in an
// 8-bit output (the viewer's swapchain image, or a headless render target).
//
// One small pipeline (shaders/composite.vert/.frag) covers the four views: one image with the
// output encoding, Phong | Gouraud split at a column, the |Phong − Gouraud| heat map, and the
// two whole views side by side (pair_layout.h), each with its annotations
// (engine/view/annotations.h). It draws into a region of a render pass the caller began, so the
// viewer's panel (ImGui, in the same pass) sits beside it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <vector>

#include "engine/core/buffer.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/view/annotations.h"
#include "engine/view/view_settings.h"

namespace engine::view {

/// Mirrors the push-constant block of composite.frag.
struct CompositeConstants {
    int32_t mode = 0;
    int32_t srgb = 0;
    float split_x = 0.0f;
    float full_scale = 0.1f;
    int32_t origin_x = 0;
    int32_t origin_y = 0;
    int32_t pair_width = 0;  ///< pair view: each image's size and its corner in the region
    int32_t pair_height = 0;
    int32_t pair_left_x = 0;
    int32_t pair_left_y = 0;
    int32_t pair_right_x = 0;
    int32_t pair_right_y = 0;
};
static_assert(sizeof(CompositeConstants) == 48, "must match composite.frag's push constants");
static_assert(offsetof(CompositeConstants, origin_x) == 16 &&
                  offsetof(CompositeConstants, pair_width) == 24 &&
                  offsetof(CompositeConstants, pair_left_x) == 32 &&
                  offsetof(CompositeConstants, pair_right_x) == 40,
              "ivec2 members of composite.frag's push constants");

class Composite {
  public:
    /// A pipeline for `render_pass` (subpass 0) and `slots` descriptor sets and annotation
    /// buffers, one per frame in flight.
    static Result<Composite> create(const Context& context, VkRenderPass render_pass,
                                    uint32_t slots);
    Composite() = default;

    /// Points slot `slot`'s descriptor set at the scene images (after they were recreated); `b`
    /// may equal `a` for the single view. The pair view's images are pair_layout's size. The set
    /// must not be in use by a pending frame.
    void bind_images(uint32_t slot, VkImageView a, VkImageView b);
    /// The same for the terms view's four images (ambient, diffuse, specular, sum;
    /// terms_layout's size); the two-image views bind `a` as the last two.
    void bind_images(uint32_t slot, VkImageView a, VkImageView b, VkImageView c, VkImageView d);

    /// Records the draw into `region` inside the render pass the caller began; writes the slot's
    /// annotations (the slot's previous frame must have finished). `srgb` encodes the output.
    void record(VkCommandBuffer cmd, uint32_t slot, VkRect2D region, const ViewSettings& settings,
                bool srgb);

  private:
    Result<void> create_annotation_buffers(const Context& context);

    VkDevice device_ = VK_NULL_HANDLE;
    Handle<VkSampler, vkDestroySampler> sampler_;
    DescriptorSetLayoutHandle set_layout_;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
    DescriptorPoolHandle pool_;
    std::vector<VkDescriptorSet> sets_;  // freed with the pool
    std::vector<Buffer> annotations_;    // one AnnotationBlock per slot, mapped
};

}  // namespace engine::view
