// engine/rendering/recorded_pass.h — what a recorded render pass holds besides the per-frame
// uniforms, as a comparable value.
//
// SceneRenderer::pass_for() describes the prepared frame as a RecordedPass and record_pass()
// records exactly what it holds, so two frames with equal RecordedPass values record the same
// commands: the re-submission shortcut (engine/rendering/shortcuts.h) submits the command buffer
// of the first again for the second, rewriting only the uniform buffer. The comparison is
// defaulted: every field takes part, a field added later included.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <cstring>

#include <glm/vec4.hpp>

#include "engine/rendering/overlay_renderer.h"
#include "engine/rendering/shader_interface.h"

namespace engine {

/// Push constants compare by their bytes, the bytes a draw pushes (the padding is zeroed).
inline bool operator==(const DrawConstants& a, const DrawConstants& b) {
    return std::memcmp(&a, &b, sizeof(DrawConstants)) == 0;
}

/// One draw of the object: an index range and its material's index in the frame uniforms.
struct ObjectDraw {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
    uint32_t material = 0;
    bool operator==(const ObjectDraw&) const = default;
};

struct RecordedPass {
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    int32_t x = 0;  ///< the viewport's corner in the framebuffer (the viewer's view region)
    int32_t y = 0;
    uint32_t width = 0;
    uint32_t height = 0;
    glm::vec4 clear{0.0f};
    VkPipeline object_pipeline = VK_NULL_HANDLE;  ///< VK_NULL_HANDLE: only the clear
    VkBuffer object_vertices = VK_NULL_HANDLE;
    VkBuffer object_indices = VK_NULL_HANDLE;
    uint32_t object_index_count = 0;
    VkIndexType object_index_type = VK_INDEX_TYPE_UINT32;
    DrawConstants object{};  ///< the object's transform; each draw sets its material index
    /// The object's draws, one per material part: the renderer's array, valid until its next
    /// prepare(); `object_draws_version` changes whenever their contents do.
    const ObjectDraw* object_draws = nullptr;
    uint32_t object_draw_count = 0;
    uint64_t object_draws_version = 0;
    VkPipeline lamp_pipeline = VK_NULL_HANDLE;  ///< VK_NULL_HANDLE: the lamp is not drawn
    DrawConstants lamp{};
    OverlayPass overlays{};  ///< the wireframe and normal lines (none: pipeline VK_NULL_HANDLE)
    /// false: the object is drawn without a depth test, in the depth-free twin of the pass (the
    /// depth-free shortcut).
    bool depth = true;
    /// With depth false: the colour image is kept as the previous frame left it, not cleared (the
    /// kept-colour shortcut).
    bool keep_colour = false;

    bool operator==(const RecordedPass&) const = default;
};

}  // namespace engine
