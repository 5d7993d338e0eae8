// engine/rendering/renderer.h — records a frame (FrameDesc) into a render pass: the object and the
// lamp.
//
// SceneRenderer is shared by every path (offscreen capture, tests, report, viewer): it owns the
// pipelines for one render pass, the GPU copies of the meshes, and one uniform buffer per frame in
// flight. prepare() turns SceneParams and t into the frame's FrameDesc (engine/scene/frame_desc.h),
// which is all that recording reads. It builds only what a scene uses — the pipeline of its shading
// mode and terms, the lamp pipeline only once the lamp is in view — and counts what it built and
// drew. Per-frame data that depends on t lives in the uniform buffer, so a caller can keep a
// recorded command buffer and submit it again while only the uniforms change (RecordedPass).
// Which throughput shortcuts it takes is set_shortcuts()' (engine/rendering/shortcuts.h).
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <optional>
#include <vector>

#include "engine/core/buffer.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/rendering/draw_constants.h"
#include "engine/rendering/overlay_renderer.h"
#include "engine/rendering/pipelines.h"
#include "engine/rendering/recorded_pass.h"
#include "engine/rendering/shader_interface.h"
#include "engine/rendering/shortcuts.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// Loads the mesh of a MeshParams that make_mesh cannot build (an OBJ file); set by the app.
using MeshLoader = std::function<Result<Mesh>(const MeshParams&)>;

/// What the renderer has done so far; tests assert on these instead of on timings.
struct RenderCounters {
    uint64_t frames_recorded = 0;  ///< render passes (or draw sets) recorded into command buffers
    uint64_t object_draws = 0;     ///< object draws recorded
    uint64_t lamp_draws = 0;       ///< lamp draws recorded
    uint64_t overlay_draws = 0;    ///< wireframe and normals draws recorded
    uint64_t mesh_uploads = 0;
    uint64_t uniform_updates = 0;  ///< per-frame uniform writes (one per frame rendered)
};

/// Whether the frame draws the lamp (not too near the eye: lamp_too_near, lighting.h) and any part
/// of its cube can be inside the view frustum (a conservative test).
bool lamp_in_view(const FrameDesc& frame);

/// An axis-aligned box in model space (a mesh's vertices).
struct MeshBounds {
    glm::dvec3 min{0.0};
    glm::dvec3 max{0.0};
};
/// The box around `mesh`'s vertices (zero for a mesh without any).
MeshBounds mesh_bounds(const Mesh& mesh);

/// A generated mesh (sphere, torus, teapot) whose vertices and indices exceed the device's
/// largest heap, or whose making would need more host memory than is available, is bad input
/// naming its size parameter, known from `mesh` before it is made (the largest take minutes).
/// SceneRenderer checks it before each mesh; a front end may call it first, to say nothing about a
/// mesh it will not make.
Result<void> check_mesh_fits(const Context& context, const MeshParams& mesh);

class SceneRenderer {
  public:
    /// `frames_in_flight` uniform buffers; record() with slot < frames_in_flight.
    static Result<SceneRenderer> create(const Context& context, VkRenderPass render_pass,
                                        uint32_t frames_in_flight, MeshLoader loader = {},
                                        VkPipelineCache cache = VK_NULL_HANDLE);
    SceneRenderer() = default;

    /// Uploads the mesh when params.mesh changed, describes the frame of `params` at t (frame())
    /// and builds the pipelines it needs. Refuses invalid parameters (engine::validate) before
    /// anything reaches the GPU. The calls below record the frame the last successful prepare()
    /// described.
    Result<void> prepare(const SceneParams& params, double t);
    /// The frame the last successful prepare() described.
    const FrameDesc& frame() const { return frame_; }

    /// Records the whole render pass into `cmd` for `framebuffer`: clear, object, lamp. The uniform
    /// buffer of `slot` must not be in use by the GPU (its previous frame's fence has signalled).
    void record(VkCommandBuffer cmd, uint32_t slot, VkFramebuffer framebuffer, VkExtent2D extent);

    /// Records only the draws, inside a render pass the caller began, into `region` of its
    /// framebuffer (the viewer draws its panel beside it). The frame's width × height (the
    /// prepared params') is the region's size: it sets the aspect.
    void record_draws(VkCommandBuffer cmd, uint32_t slot, VkRect2D region);

    /// The commands the prepared frame needs, as a comparable value.
    RecordedPass pass_for(VkFramebuffer framebuffer, VkExtent2D extent) const;
    /// Writes the prepared frame's uniforms — everything that depends on t — into the buffer of
    /// `slot`, which the GPU must not be reading.
    void update_uniforms(uint32_t slot);
    /// Records the render pass `pass` describes (clear, object, lamp) with the descriptor set of
    /// `slot`. The uniforms are not written: call update_uniforms() before each submission.
    void record_pass(VkCommandBuffer cmd, uint32_t slot, const RecordedPass& pass);

    const Pipelines& pipelines() const { return pipelines_; }
    const RenderCounters& counters() const { return counters_; }
    /// The distinct pipeline keys prepare() chose for a frame so far, in first-use order.
    const std::vector<PipelineKey>& variants_used() const { return variants_used_; }
    /// The key of the object's pipeline that the last successful prepare() chose: key_for(frame())
    /// plus the fields the frame does not decide (flat inputs, the depth test, the probe).
    const PipelineKey& object_key() const { return object_key_; }
    size_t triangle_count() const { return object_triangles_; }
    /// Changes whenever prepare() is given parameters unequal to the last ones (t aside).
    uint64_t params_version() const { return params_version_; }
    /// The throughput shortcuts this renderer takes (engine/rendering/shortcuts.h: flat inputs and
    /// depth-free; kept colour is the caller's, through record_pass). Depth-free frames need
    /// `depth_free_pass`, a pass compatible with the one given to create() whose depth attachment
    /// is neither cleared nor stored (RenderTarget::depth_free_pass), and kept-colour ones
    /// `kept_colour_pass`, the same with the colour loaded; without them (the viewer, the compare
    /// views) every frame tests depth. Takes effect at the next prepare().
    void set_shortcuts(const Shortcuts& shortcuts, VkRenderPass depth_free_pass = VK_NULL_HANDLE,
                       VkRenderPass kept_colour_pass = VK_NULL_HANDLE);
    const Shortcuts& shortcuts() const { return shortcuts_; }
    /// The object is drawn with its probe variant writing `output` (kNone: its colour, as always);
    /// only into an RGBA32F target (engine/rendering/probe_readback.h). Takes effect at the next
    /// prepare().
    void set_probe_output(ProbeOutput output) { probe_output_ = output; }
    /// The material parts of the mesh drawn (empty for a mesh without materials).
    const std::vector<MeshPart>& mesh_parts() const { return object_parts_; }
    /// The overlays' pipeline and lines (engine/rendering/overlay_renderer.h).
    const OverlayRenderer& overlays() const { return overlay_; }
    /// The model-space box of the mesh drawn (its vertices, as uploaded).
    const MeshBounds& mesh_bounds() const { return object_bounds_; }

  private:
    struct GpuMesh {
        Buffer vertices;
        Buffer indices;
        uint32_t index_count = 0;
        VkIndexType index_type = VK_INDEX_TYPE_UINT32;
    };
    static Result<GpuMesh> upload(const Context& context, const Mesh& mesh);
    /// The object's mesh for `params.mesh`, made or loaded and checked (not uploaded).
    Result<Mesh> load_mesh(const SceneParams& params) const;
    void note_variant(const PipelineKey& key);
    /// The object's pipeline for `frame`: key_for(frame) with the shortcut layer's fields (flat
    /// inputs, the depth test) and the probe's output.
    PipelineKey object_key_for(const FrameDesc& frame, bool lamp_in_view) const;
    /// prepare()'s mesh step: makes (or loads) the object's mesh for `params.mesh` and uploads it.
    Result<void> upload_object(const SceneParams& params);
    /// prepare()'s lamp step: the lamp's pipeline (and its cube, once) when the lamp is in view.
    Result<void> prepare_lamp(bool in_view);
    /// prepare()'s overlay step: the lines of the scene's overlays (the mesh made again the first
    /// time an overlay is turned on for it) and their pipeline; nothing without an overlay.
    Result<void> prepare_overlays(const SceneParams& params);
    /// The object's draws from the frame's draws (on a change of the params or the mesh only).
    void update_object_draws();
    void record_draw_commands(VkCommandBuffer cmd, uint32_t slot, const RecordedPass& pass);

    const Context* context_ = nullptr;
    VkRenderPass render_pass_ = VK_NULL_HANDLE;
    MeshLoader loader_;
    Pipelines pipelines_;
    DescriptorPoolHandle descriptor_pool_;
    std::vector<Buffer> uniforms_;
    std::vector<VkDescriptorSet> descriptor_sets_;  // freed with the pool
    std::optional<SceneParams> validated_;          // the last value validate() accepted
    std::optional<MeshParams> object_params_;
    std::optional<GpuMesh> object_;
    std::optional<GpuMesh> lamp_;
    size_t object_triangles_ = 0;
    MeshBounds object_bounds_;
    std::vector<MeshPart> object_parts_;
    std::vector<DrawnPart> drawn_parts_;  // of object_parts_ under *validated_
    FrameDesc frame_;                     // described by prepare(), read by recording
    std::vector<ObjectDraw> object_draws_;
    uint64_t object_draws_version_ = 0;
    Shortcuts shortcuts_;  // none until set_shortcuts()
    VkRenderPass depth_free_pass_ = VK_NULL_HANDLE;
    VkRenderPass kept_colour_pass_ = VK_NULL_HANDLE;
    ProbeOutput probe_output_ = ProbeOutput::kNone;
    uint64_t params_version_ = 0;
    PipelineKey object_key_;  // resolved by prepare(): the object's pipeline, depth test included
    // Resolved by prepare() for record().
    VkPipeline object_pipeline_ = VK_NULL_HANDLE;
    VkPipeline lamp_pipeline_ = VK_NULL_HANDLE;
    OverlayRenderer overlay_;
    OverlayPass overlay_pass_;
    RenderCounters counters_;
    std::vector<PipelineKey> variants_used_;
};

}  // namespace engine
