// engine/rendering/overlay_renderer.h — the wireframe and normals overlays: line lists drawn over
// the shaded object with its transform (docs/overlays.md).
//
// Nothing is created until a frame has an overlay: no pipeline layout, no pipeline, no line
// buffer. The lines come from the CPU mesh (engine/scene/overlay_lines.h), built once per mesh and
// overlay; the one line-list pipeline (shaders/overlay.vert, overlay.frag) draws both, depth
// tested against the object so hidden lines stay hidden. SceneRenderer owns one and records it
// after the object and the lamp.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>

#include "engine/core/buffer.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/rendering/shader_interface.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/mesh.h"

namespace engine {

/// layout(push_constant, std430) uniform OverlayConstants of shaders/overlay.vert.
struct OverlayConstants {
    glm::mat4 model;  ///< model space -> camera-relative world (the object's)
    /// The normal matrix, a mat3: std430 puts its columns 16 bytes apart (.w is that padding).
    glm::vec4 normal_matrix[3];
    glm::vec3 color;           ///< the line colour
    float line_length = 0.0f;  ///< a normal line's length in world units; 0 for the wireframe
};
static_assert(offsetof(OverlayConstants, model) == 0);
static_assert(offsetof(OverlayConstants, normal_matrix) == 64);
static_assert(offsetof(OverlayConstants, color) == 112);
static_assert(offsetof(OverlayConstants, line_length) == 124);
static_assert(sizeof(OverlayConstants) == 128, "128 bytes is the guaranteed maxPushConstantsSize");

/// The wireframe's colour, cyan: the default coral object under a white light never has green
/// above red, so its pixels cannot be mistaken for shading.
inline constexpr glm::vec3 kWireframeColor{0.0f, 1.0f, 1.0f};
/// The normal lines' colour, magenta (blue above green, which the coral object never has).
inline constexpr glm::vec3 kNormalsColor{1.0f, 0.0f, 1.0f};

/// What a recorded pass draws of the overlays, as a comparable value (RecordedPass).
struct OverlayPass {
    VkPipeline pipeline = VK_NULL_HANDLE;  ///< VK_NULL_HANDLE: no overlay is drawn
    VkBuffer wireframe = VK_NULL_HANDLE;   ///< VK_NULL_HANDLE: no wireframe
    uint32_t wireframe_vertices = 0;
    VkBuffer normals = VK_NULL_HANDLE;  ///< VK_NULL_HANDLE: no normals
    uint32_t normal_vertices = 0;
    float line_length = 0.0f;  ///< the normal lines' (normal_line_length)

    bool operator==(const OverlayPass&) const = default;
};

class OverlayRenderer {
  public:
    /// Keeps what the pipeline will need; creates nothing. `set_layout` is the frame uniforms'
    /// (Pipelines::set_layout()), whose view-projection the lines are drawn with.
    OverlayRenderer(const Context& context, VkRenderPass render_pass,
                    VkDescriptorSetLayout set_layout, VkPipelineCache cache);
    OverlayRenderer() = default;

    /// Whether the lines `overlays` draws are built for the current mesh.
    bool has_lines(const Overlays& overlays) const;
    /// Builds and uploads those of the lines of `overlays` that are not built yet, from `mesh`
    /// (the current mesh).
    Result<void> build_lines(const Mesh& mesh, const Overlays& overlays);
    /// Forgets every line list (the mesh changed).
    void drop_lines();

    /// The pass that draws the overlays of `frame` over a mesh whose model-space box is
    /// [lo, hi]: the pipeline (created on first use) and the lines built by build_lines(), which
    /// must have been given frame.overlays. An empty pass when the frame has no overlay.
    Result<OverlayPass> prepare(const FrameDesc& frame, const glm::dvec3& lo, const glm::dvec3& hi);

    /// Records `pass` into `cmd`, inside the render pass, with the frame uniforms of `set` and the
    /// object's transform from `object`. Returns the number of draws recorded.
    uint32_t record(VkCommandBuffer cmd, VkDescriptorSet set, const OverlayPass& pass,
                    const DrawConstants& object) const;

    /// Pipelines created so far (0 or 1): what a test asserts to know an overlay cost nothing.
    uint32_t pipelines_created() const { return pipeline_ ? 1u : 0u; }
    /// Line buffers uploaded so far.
    uint64_t line_uploads() const { return line_uploads_; }

  private:
    struct Lines {
        Buffer buffer;
        uint32_t vertex_count = 0;
    };
    Result<void> create_pipeline();

    const Context* context_ = nullptr;
    VkRenderPass render_pass_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineCache cache_ = VK_NULL_HANDLE;
    PipelineLayoutHandle layout_;
    PipelineHandle pipeline_;
    std::optional<Lines> wireframe_;
    std::optional<Lines> normals_;
    NormalsOverlay normals_mode_ = NormalsOverlay::kNone;  // what normals_ holds
    uint64_t line_uploads_ = 0;
};

}  // namespace engine
