// engine/view/view_pass.h — a compare view as an OffscreenRenderer's frame pass: frames in flight
// of the split, difference, pair or sRGB view, rendered headless, timed and read back like the
// scene's.
//
// ViewPass owns a CompareView whose composite draws into the renderer's 8-bit UNORM target: each
// frame records Phong and Gouraud (or the one scene) into the slot's float images, then the
// target's render pass with the composite over the whole image. This is what the viewer draws in
// its view region for the same settings, and what render_view.h and a `--view` capture read back.
#pragma once

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/rendering/offscreen.h"
#include "engine/view/compare_view.h"
#include "engine/view/view_settings.h"

namespace engine::view {

class ViewPass final : public FramePass {
  public:
    /// A view of `settings` for `renderer` (whose target it draws into, with its frames in
    /// flight); `srgb` encodes the output. Call renderer.set_frame_pass(this) to use it.
    static Result<ViewPass> create(const Context& context, const OffscreenRenderer& renderer,
                                   const ViewSettings& settings, bool srgb, MeshLoader loader = {},
                                   VkPipelineCache cache = VK_NULL_HANDLE);
    ViewPass() = default;

    Result<void> prepare(const SceneParams& params, double t) override;
    Result<void> record(VkCommandBuffer cmd, uint32_t slot, const RenderTarget& target,
                        const SceneParams& params, double t) override;
    const SceneRenderer& scene() const override { return view_.scene(); }

    const CompareView& view() const { return view_; }

  private:
    CompareView view_;
    ViewSettings settings_;
    bool srgb_ = false;
};

}  // namespace engine::view
