// app/viewer/scene_view.h — what the 3D view region shows: the drawn scene, the renderer that
// draws it, and the compare view while one is shown.
//
// The single view draws straight into the window pass (the swapchain image) with the engine's
// SceneRenderer: no float image, no composite, nothing the capture would not do. Split, difference
// and sRGB output need float images; their engine::view::CompareView is made when such a view is
// chosen and destroyed (with its targets) when it is left. A candidate scene becomes the drawn one
// only once it validates and its mesh loads; until then the last valid one keeps drawing.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>

#include "app/viewer/frame_loop.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/rendering/pipelines.h"
#include "engine/rendering/renderer.h"
#include "engine/scene/scene_params.h"
#include "engine/view/compare_view.h"
#include "engine/view/view_settings.h"

namespace viewer {

/// What the view made and freed, for --verbose and the tests.
struct SceneViewCounters {
    uint64_t compare_views_created = 0;
    uint64_t compare_views_destroyed = 0;
    uint64_t float_targets_created = 0;  ///< by compare views destroyed so far and the current one
};

class SceneView {
  public:
    /// Draws into `window_pass`; `first` must already be valid (it is drawn from the first frame).
    /// `shortcuts`: the throughput shortcuts its renderers take (--shortcuts; the window's pass
    /// has no depth-free twin, so of them only the flat inputs apply).
    static engine::Result<SceneView> create(const engine::Context& context,
                                            VkRenderPass window_pass, engine::MeshLoader loader,
                                            const engine::SceneParams& first,
                                            const engine::Shortcuts& shortcuts);
    SceneView() = default;

    /// Makes `candidate` (its width and height the view region's) the drawn scene, shown as
    /// `view`. A candidate that fails validation or whose mesh does not load is refused: the
    /// inner value is why, and the last valid scene keeps drawing. The outer error is a Vulkan
    /// failure. Waits (through `loop`) for frames in flight before it frees what they use.
    engine::Result<std::optional<engine::Error>> apply(const engine::SceneParams& candidate,
                                                       const engine::view::ViewSettings& view,
                                                       double t, FrameLoop& loop);

    /// Records what comes before the window pass (a compare view's scene passes).
    engine::Result<void> record_before_pass(const Frame& frame, double t);
    /// Records the view into `region` of the window pass.
    void record_in_pass(const Frame& frame, VkRect2D region, double t);

    const engine::SceneParams& applied() const { return applied_; }
    const engine::view::ViewSettings& view() const { return view_; }
    bool comparing() const { return compare_.has_value(); }
    size_t triangle_count() const;
    /// The material parts of the mesh drawn (an OBJ's usemtl groups; empty without).
    const std::vector<engine::MeshPart>& mesh_parts() const;
    /// The model-space box of the mesh drawn.
    const engine::MeshBounds& mesh_bounds() const;
    /// What draws now, e.g. "phong[ambient+diffuse+specular, ccw]" (made when it changes, not
    /// every frame).
    const std::string& describe() const { return description_; }
    SceneViewCounters counters() const;

  private:
    engine::Result<void> sync_compare(bool needed, FrameLoop& loop);
    void update_description();

    const engine::Context* context_ = nullptr;
    VkRenderPass window_pass_ = VK_NULL_HANDLE;
    engine::MeshLoader loader_;
    engine::Shortcuts shortcuts_;
    engine::SceneRenderer single_;
    std::optional<engine::view::CompareView> compare_;
    engine::SceneParams applied_;
    engine::view::ViewSettings view_;
    SceneViewCounters counters_;
    std::string description_;
    std::optional<engine::PipelineKey> described_key_;  // what description_ was made for
    engine::view::ViewMode described_mode_ = engine::view::ViewMode::kSingle;
    bool described_compare_ = false;
};

}  // namespace viewer
