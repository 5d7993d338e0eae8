// engine/view/compare_view.h — the views that need float scene images: split, difference, pair,
// terms, and the single view with sRGB encoding.
//
// CompareView owns everything those views need and nothing the plain single view uses: a float
// scene render pass with its own SceneRenderer, per-frame-slot RGBA32F targets (made on the first
// frame that needs them, at the size it needs) and the composite pipeline for the caller's output
// pass. The viewer creates one when such a view is chosen and destroys it when the view is left;
// render_view.h renders the same views headless. It knows nothing of windows, swapchains or ImGui:
// a caller needs a render pass with one UNORM colour attachment (and optionally depth) to draw
// into, a command buffer per slot, and to begin that pass between record_scenes and
// record_composite.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/rendering/renderer.h"
#include "engine/scene/scene_params.h"
#include "engine/view/composite.h"
#include "engine/view/scene_targets.h"
#include "engine/view/view_settings.h"

namespace engine::view {

/// Whether `settings` and `srgb` need float targets (split, difference, pair, terms, or sRGB
/// output).
bool needs_float_targets(const ViewSettings& settings, bool srgb);

class CompareView {
  public:
    /// `output_pass` is where record_composite draws (subpass 0); `slots` frames in flight.
    static Result<CompareView> create(const Context& context, VkRenderPass output_pass,
                                      uint32_t slots, MeshLoader loader = {},
                                      VkPipelineCache cache = VK_NULL_HANDLE);
    CompareView() = default;

    /// Checks `params` and builds what its view draws: both shading modes for split, difference
    /// and pair (or, with a mistake, the mistake and the correct scene), each term alone and all
    /// three for terms, the params' own otherwise.
    Result<void> prepare(const SceneParams& params, const ViewSettings& settings, double t);

    /// Records, outside any render pass, the scene passes of the view into slot `slot`'s targets
    /// (params.width × params.height, or pair_layout's / terms_layout's image size for pair and
    /// terms; made or remade first; the slot's previous frame must have finished): Phong into the
    /// first and Gouraud into the second for split, difference and pair (the mistake and the
    /// correct scene when `params` draws one); ambient, diffuse and specular alone and all three
    /// into the four for terms; `params` alone into the first otherwise.
    Result<void> record_scenes(VkCommandBuffer cmd, uint32_t slot, const SceneParams& params,
                               const ViewSettings& settings, double t);

    /// Records the composite into `region` of the output pass the caller began, labelled as
    /// record_scenes last drew slot `slot` (settings.contrast is replaced by that).
    void record_composite(VkCommandBuffer cmd, uint32_t slot, VkRect2D region,
                          const ViewSettings& settings, bool srgb);

    const SceneRenderer& scene() const { return renderer_; }
    /// The throughput shortcuts its scene renderer takes (SceneRenderer::set_shortcuts; its scene
    /// pass has no depth-free twin, so of them only the flat inputs apply).
    void set_shortcuts(const Shortcuts& shortcuts) { renderer_.set_shortcuts(shortcuts); }
    /// Float images made so far (each colour + depth pair counts once), for tests and --verbose.
    uint64_t targets_created() const { return targets_created_; }

  private:
    struct SlotTargets {
        // Phong (or the mistake), Gouraud (or the correct image) in split, difference and pair;
        // the terms view's four cells; the params' own image alone in the single view.
        std::array<SceneTarget, 4> images;
        Contrast contrast = Contrast::kShadings;  // what the two images were last drawn as
    };
    Result<void> ensure_targets(uint32_t slot, VkExtent2D extent, size_t count);

    const Context* context_ = nullptr;
    VkFormat depth_format_ = VK_FORMAT_UNDEFINED;
    RenderPassHandle scene_pass_;
    SceneRenderer renderer_;
    Composite composite_;
    std::vector<SlotTargets> slots_;
    uint64_t targets_created_ = 0;
};

}  // namespace engine::view
