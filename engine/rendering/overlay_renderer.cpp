// engine/rendering/overlay_renderer.cpp — the overlays' pipeline, line buffers and draws
// (engine/rendering/overlay_renderer.h).
#include "engine/rendering/overlay_renderer.h"

#include <array>
#include <cstring>
#include <span>
#include <vector>

#include "engine/core/graphics_pipeline.h"
#include "engine/core/pipeline_layout.h"
#include "engine/scene/overlay_lines.h"

// SPIR-V compiled at build time by glslangValidator (cmake/Shaders.cmake).
#include "shaders/overlay.frag.h"
#include "shaders/overlay.vert.h"

namespace engine {

OverlayRenderer::OverlayRenderer(const Context& context, VkRenderPass render_pass,
                                 VkDescriptorSetLayout set_layout, VkPipelineCache cache)
    : context_(&context), render_pass_(render_pass), set_layout_(set_layout), cache_(cache) {}

bool OverlayRenderer::has_lines(const Overlays& overlays) const {
    const bool wireframe = !overlays.wireframe || wireframe_.has_value();
    const bool normals = overlays.normals == NormalsOverlay::kNone ||
                         (normals_.has_value() && normals_mode_ == overlays.normals);
    return wireframe && normals;
}

Result<void> OverlayRenderer::build_lines(const Mesh& mesh, const Overlays& overlays) {
    const auto upload = [&](const std::vector<Vertex>& lines) -> Result<Lines> {
        auto buffer = Buffer::create_with_data(*context_, std::as_bytes(std::span(lines)),
                                               VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        if (!buffer) {
            return std::unexpected(buffer.error());
        }
        ++line_uploads_;
        return Lines{std::move(*buffer), static_cast<uint32_t>(lines.size())};
    };
    if (overlays.wireframe && !wireframe_) {
        auto lines = upload(wireframe_lines(mesh));
        if (!lines) {
            return std::unexpected(lines.error());
        }
        wireframe_ = std::move(*lines);
    }
    if (overlays.normals != NormalsOverlay::kNone &&
        (!normals_ || normals_mode_ != overlays.normals)) {
        auto lines = upload(normal_lines(mesh, overlays.normals));
        if (!lines) {
            return std::unexpected(lines.error());
        }
        normals_ = std::move(*lines);
        normals_mode_ = overlays.normals;
    }
    return {};
}

void OverlayRenderer::drop_lines() {
    wireframe_.reset();
    normals_.reset();
    normals_mode_ = NormalsOverlay::kNone;
}

Result<void> OverlayRenderer::create_pipeline() {
    const VkDevice device = context_->device();
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(OverlayConstants)};
    auto layout =
        create_pipeline_layout(device, set_layout_, range, "vkCreatePipelineLayout (overlay)");
    if (!layout) {
        return std::unexpected(layout.error());
    }
    auto vert = create_shader_module(device, kOverlayVert, "overlay");
    auto frag = create_shader_module(device, kOverlayFrag, "overlay");
    if (!vert || !frag) {
        return std::unexpected(vert ? frag.error() : vert.error());
    }
    const std::array<VkVertexInputBindingDescription, 1> bindings{
        {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}}};
    const std::array<VkVertexInputAttributeDescription, 2> attributes{{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
    }};
    GraphicsPipelineDesc desc;
    desc.name = "overlay";
    desc.vertex = vert->get();
    desc.fragment = frag->get();
    desc.bindings = bindings;
    desc.attributes = attributes;
    desc.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    // Tested against the object's depth: the shader pulls each line a little towards the eye, so
    // lines on the visible surface pass and those behind it do not.
    desc.depth_test = true;
    desc.layout = layout->get();
    desc.render_pass = render_pass_;
    desc.cache = cache_;
    auto pipeline = create_graphics_pipeline(device, desc);
    if (!pipeline) {
        return std::unexpected(pipeline.error());
    }
    layout_ = std::move(*layout);
    pipeline_ = std::move(*pipeline);
    return {};
}

Result<OverlayPass> OverlayRenderer::prepare(const FrameDesc& frame, const glm::dvec3& lo,
                                             const glm::dvec3& hi) {
    if (!frame.overlays.any() || frame.draws.empty() || frame.draws.front().lamp) {
        return OverlayPass{};
    }
    if (!pipeline_) {
        if (auto created = create_pipeline(); !created) {
            return std::unexpected(created.error());
        }
    }
    OverlayPass pass;
    pass.pipeline = pipeline_.get();
    if (frame.overlays.wireframe && wireframe_) {
        pass.wireframe = wireframe_->buffer.get();
        pass.wireframe_vertices = wireframe_->vertex_count;
    }
    if (frame.overlays.normals != NormalsOverlay::kNone && normals_ &&
        normals_mode_ == frame.overlays.normals) {
        pass.normals = normals_->buffer.get();
        pass.normal_vertices = normals_->vertex_count;
        pass.line_length =
            static_cast<float>(normal_line_length(lo, hi, frame.draws.front().model));
    }
    return pass;
}

uint32_t OverlayRenderer::record(VkCommandBuffer cmd, VkDescriptorSet set, const OverlayPass& pass,
                                 const DrawConstants& object) const {
    if (pass.pipeline == VK_NULL_HANDLE) {
        return 0;
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipeline);
    // The overlay's layout has its own push constants, so the set is bound again with it.
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set, 0,
                            nullptr);
    OverlayConstants constants{};
    constants.model = object.model;
    std::memcpy(constants.normal_matrix, object.normal_matrix, sizeof(constants.normal_matrix));
    const VkDeviceSize zero = 0;
    uint32_t draws = 0;
    const auto draw = [&](VkBuffer lines, uint32_t vertices, const glm::vec3& color, float length) {
        constants.color = color;
        constants.line_length = length;
        vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(constants),
                           &constants);
        vkCmdBindVertexBuffers(cmd, 0, 1, &lines, &zero);
        vkCmdDraw(cmd, vertices, 1, 0, 0);
        ++draws;
    };
    if (pass.wireframe != VK_NULL_HANDLE) {
        draw(pass.wireframe, pass.wireframe_vertices, kWireframeColor, 0.0f);
    }
    if (pass.normals != VK_NULL_HANDLE) {
        draw(pass.normals, pass.normal_vertices, kNormalsColor, pass.line_length);
    }
    return draws;
}

}  // namespace engine
