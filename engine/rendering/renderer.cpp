// engine/rendering/renderer.cpp — what a scene needs (meshes, pipelines) and draw recording; the
// constants it draws with come from engine/rendering/draw_constants.h.
#include "engine/rendering/renderer.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstring>

#include <glm/common.hpp>

#include "engine/core/pipeline_layout.h"
#include "engine/scene/lighting.h"
#include "engine/scene/mesh_order.h"
#include "engine/scene/mesh_parts.h"
#include "engine/scene/mesh_size.h"
#include "engine/scene/transform.h"

namespace engine {

bool lamp_in_view(const FrameDesc& frame) {
    const FrameDraw* lamp = frame.lamp();
    if (lamp == nullptr) {
        return false;
    }
    // Conservative: the lamp is out of view only when all 8 corners lie outside the same clip
    // plane.
    const glm::dmat4 view_proj = frame.view_proj();
    std::array<int, 6> outside{};
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec4 offset((corner & 1) ? 0.5 : -0.5, (corner & 2) ? 0.5 : -0.5,
                                (corner & 4) ? 0.5 : -0.5, 1.0);
        const glm::dvec4 c =
            view_proj * glm::dvec4(glm::dvec3(lamp->model * offset) - frame.eye, 1.0);
        outside[0] += c.x < -c.w;
        outside[1] += c.x > c.w;
        outside[2] += c.y < -c.w;
        outside[3] += c.y > c.w;
        outside[4] += c.z < 0.0;
        outside[5] += c.z > c.w;
    }
    for (int count : outside) {
        if (count == 8) {
            return false;
        }
    }
    return true;
}

MeshBounds mesh_bounds(const Mesh& mesh) {
    if (mesh.vertices.empty()) {
        return {};
    }
    glm::vec3 lo = mesh.vertices[0].position, hi = lo;
    for (const Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    return {glm::dvec3(lo), glm::dvec3(hi)};
}

Result<SceneRenderer> SceneRenderer::create(const Context& context, VkRenderPass render_pass,
                                            uint32_t frames_in_flight, MeshLoader loader,
                                            VkPipelineCache cache) {
    assert(frames_in_flight > 0 && "a renderer needs at least one frame slot");
    SceneRenderer r;
    r.context_ = &context;
    r.render_pass_ = render_pass;
    r.loader_ = std::move(loader);
    auto pipelines = Pipelines::create(context, render_pass, cache);
    if (!pipelines) {
        return std::unexpected(pipelines.error());
    }
    r.pipelines_ = std::move(*pipelines);
    r.overlay_ = OverlayRenderer(context, render_pass, r.pipelines_.set_layout(), cache);

    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frames_in_flight};
    auto pool = create_descriptor_pool(context.device(), std::span(&size, 1), frames_in_flight, 0,
                                       "vkCreateDescriptorPool");
    if (!pool) {
        return std::unexpected(pool.error());
    }
    r.descriptor_pool_ = std::move(*pool);

    for (uint32_t i = 0; i < frames_in_flight; ++i) {
        auto ubo = Buffer::create(context, sizeof(FrameUniforms),
                                  VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::kUpload);
        if (!ubo) {
            return std::unexpected(ubo.error());
        }
        auto set =
            allocate_descriptor_sets(context.device(), r.descriptor_pool_.get(),
                                     r.pipelines_.set_layout(), 1, "vkAllocateDescriptorSets");
        if (!set) {
            return std::unexpected(set.error());
        }
        write_uniform_buffer(context.device(), set->front(), 0, ubo->get(), sizeof(FrameUniforms));
        r.uniforms_.push_back(std::move(*ubo));
        r.descriptor_sets_.push_back(set->front());
    }
    return r;
}

Result<SceneRenderer::GpuMesh> SceneRenderer::upload(const Context& context, const Mesh& mesh) {
    if (mesh.vertices.empty() || mesh.indices.empty()) {
        return fail(Error::Kind::kInvalidInput, "the mesh has no triangles");
    }
    // The same triangles in vertex-cache order, with 16-bit indices where they fit
    // (engine/scene/mesh_order.h): a heavy sphere shades each vertex ~1.5 times instead of ~2.
    const GpuMeshData data = order_for_gpu(mesh);
    auto vertices = Buffer::create_with_data(context, std::as_bytes(std::span(data.vertices)),
                                             VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    if (!vertices) {
        return std::unexpected(vertices.error());
    }
    const bool short_indices = !data.indices16.empty();
    auto indices =
        Buffer::create_with_data(context,
                                 short_indices ? std::as_bytes(std::span(data.indices16))
                                               : std::as_bytes(std::span(data.indices32)),
                                 VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (!indices) {
        return std::unexpected(indices.error());
    }
    return GpuMesh{std::move(*vertices), std::move(*indices),
                   static_cast<uint32_t>(data.index_count()),
                   short_indices ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32};
}

Result<void> check_mesh_fits(const Context& context, const MeshParams& mesh) {
    if (!generated_mesh_size(mesh)) {
        return {};  // no /proc/meminfo read for the meshes that need no budget
    }
    const Context::Heap local = context.largest_heap_with(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    return check_mesh_budget(mesh, MeshBudget{local.bytes, host_available_bytes()});
}

Result<Mesh> SceneRenderer::load_mesh(const SceneParams& params) const {
    if (auto fits = check_mesh_fits(*context_, params.mesh); !fits) {
        return std::unexpected(fits.error());
    }
    Result<Mesh> mesh = params.mesh.kind == MeshKind::kObj && loader_ ? loader_(params.mesh)
                                                                      : make_mesh(params.mesh);
    if (!mesh) {
        return std::unexpected(mesh.error());
    }
    if (auto in_range = check_mesh_range(*mesh); !in_range) {
        return std::unexpected(in_range.error());
    }
    return mesh;
}

Result<void> SceneRenderer::upload_object(const SceneParams& params) {
    Result<Mesh> mesh = load_mesh(params);
    if (!mesh) {
        return std::unexpected(mesh.error());
    }
    auto gpu = upload(*context_, *mesh);
    if (!gpu) {
        Error e = gpu.error();
        if (is_out_of_memory(e)) {  // name what was too big: the tessellation or the model
            e.message += " (the mesh: " + std::to_string(mesh->triangle_count()) + " triangles, " +
                         mebibytes(mesh->vertices.size() * sizeof(mesh->vertices[0]) +
                                   mesh->indices.size() * sizeof(mesh->indices[0])) +
                         ")";
        }
        return std::unexpected(std::move(e));
    }
    // The overlays' lines follow the mesh: built now while it is at hand, when a scene has any.
    overlay_.drop_lines();
    if (params.overlays.any()) {
        if (auto lines = overlay_.build_lines(*mesh, params.overlays); !lines) {
            return lines;
        }
    }
    object_ = std::move(*gpu);
    object_params_ = params.mesh;
    object_triangles_ = mesh->triangle_count();
    object_bounds_ = engine::mesh_bounds(*mesh);
    object_parts_ = std::move(mesh->parts);
    ++counters_.mesh_uploads;
    return {};
}

Result<void> SceneRenderer::prepare_lamp(bool in_view) {
    lamp_pipeline_ = VK_NULL_HANDLE;
    if (!in_view) {
        return {};
    }
    if (!lamp_) {
        auto gpu = upload(*context_, make_cube(1.0f));
        if (!gpu) {
            return std::unexpected(gpu.error());
        }
        lamp_ = std::move(*gpu);
    }
    auto lamp_pipeline = pipelines_.get(PipelineKey{Program::kLamp, kAllTerms, true});
    if (!lamp_pipeline) {
        return std::unexpected(lamp_pipeline.error());
    }
    lamp_pipeline_ = *lamp_pipeline;
    note_variant(PipelineKey{Program::kLamp, kAllTerms, true});
    return {};
}

Result<void> SceneRenderer::prepare_overlays(const SceneParams& params) {
    overlay_pass_ = {};
    if (!params.overlays.any()) {
        return {};
    }
    if (!overlay_.has_lines(params.overlays)) {
        Result<Mesh> mesh = load_mesh(params);
        if (!mesh) {
            return std::unexpected(mesh.error());
        }
        if (auto lines = overlay_.build_lines(*mesh, params.overlays); !lines) {
            return lines;
        }
    }
    auto pass = overlay_.prepare(frame_, object_bounds_.min, object_bounds_.max);
    if (!pass) {
        return std::unexpected(pass.error());
    }
    overlay_pass_ = *pass;
    return {};
}

Result<void> SceneRenderer::prepare(const SceneParams& params, double t) {
    // Validated once per distinct value, not every frame: validation builds its messages as
    // strings, and a steady capture must not allocate per frame.
    bool draws_stale = false;  // the object's draws follow the params and the mesh's parts
    if (!validated_ || !(*validated_ == params)) {
        if (auto valid = validate(params); !valid) {
            return valid;
        }
        validated_ = params;
        ++params_version_;
        draws_stale = true;
    }
    if (!object_params_ || !(*object_params_ == params.mesh)) {
        if (auto uploaded = upload_object(params); !uploaded) {
            return uploaded;
        }
        draws_stale = true;
    }
    if (draws_stale) {
        drawn_parts_ = drawn_parts(params, object_parts_, object_triangles_);
    }
    if (auto fits = check_material_count(drawn_parts_.size()); !fits) {
        return fits;
    }
    describe_frame(frame_, params, drawn_parts_, t);
    if (draws_stale) {
        update_object_draws();
    }
    const bool lamp = lamp_in_view(frame_);
    const PipelineKey object_key = object_key_for(frame_, lamp);
    auto object_pipeline = pipelines_.get(object_key);
    if (!object_pipeline) {
        return std::unexpected(object_pipeline.error());
    }
    object_pipeline_ = *object_pipeline;
    object_key_ = object_key;
    note_variant(object_key);
    if (auto lamp_ready = prepare_lamp(lamp); !lamp_ready) {
        return lamp_ready;
    }
    return prepare_overlays(params);
}

PipelineKey SceneRenderer::object_key_for(const FrameDesc& frame, bool lamp_in_view) const {
    PipelineKey key = key_for(frame);
    // What the frame does not decide: the shortcut layer's variants and the probe's output.
    key.flat_lighting = flat_inputs(shortcuts_, key.program, object_triangles_);
    key.depth_test = !depth_free(shortcuts_, frame, lamp_in_view);
    key.probe = probe_output_;
    return key;
}

void SceneRenderer::update_object_draws() {
    object_draws_.clear();
    for (const FrameDraw& draw : frame_.draws) {
        if (draw.lamp) {
            continue;
        }
        object_draws_.push_back(
            ObjectDraw{3 * draw.first_triangle, 3 * draw.triangle_count, draw.material});
    }
    ++object_draws_version_;
}

void SceneRenderer::note_variant(const PipelineKey& key) {
    for (const PipelineKey& used : variants_used_) {
        if (used == key) {
            return;
        }
    }
    variants_used_.push_back(key);
}

void SceneRenderer::set_shortcuts(const Shortcuts& shortcuts, VkRenderPass depth_free_pass,
                                  VkRenderPass kept_colour_pass) {
    shortcuts_ = shortcuts;
    depth_free_pass_ = depth_free_pass;
    kept_colour_pass_ = kept_colour_pass;
    if (depth_free_pass == VK_NULL_HANDLE) {
        shortcuts_.depth_free = false;  // no pass to draw a depth-free frame in
    }
    if (kept_colour_pass == VK_NULL_HANDLE) {
        shortcuts_.keep_colour = false;
    }
}

RecordedPass SceneRenderer::pass_for(VkFramebuffer framebuffer, VkExtent2D extent) const {
    assert(object_pipeline_ != VK_NULL_HANDLE && "prepare() must succeed before pass_for()");
    RecordedPass pass;
    pass.framebuffer = framebuffer;
    pass.width = extent.width;
    pass.height = extent.height;
    pass.clear = glm::vec4(glm::vec3(frame_.clear_color), 1.0f);
    pass.object_pipeline = object_pipeline_;
    pass.object_vertices = object_->vertices.get();
    pass.object_indices = object_->indices.get();
    pass.object_index_count = object_->index_count;
    pass.object_index_type = object_->index_type;
    // Every object draw has the same transform; each sets its own material (record_pass).
    pass.object = object_constants(frame_, frame_.draws.front());
    pass.object_draws = object_draws_.data();
    pass.object_draw_count = static_cast<uint32_t>(object_draws_.size());
    pass.object_draws_version = object_draws_version_;
    pass.lamp_pipeline = lamp_pipeline_;
    if (lamp_pipeline_ != VK_NULL_HANDLE) {
        pass.lamp = lamp_constants(*frame_.lamp());
    }
    pass.overlays = overlay_pass_;
    pass.depth = object_key_.depth_test;
    return pass;
}

void SceneRenderer::update_uniforms(uint32_t slot) {
    assert(slot < uniforms_.size() && "frame slot out of range");
    const FrameUniforms uniforms = frame_uniforms(frame_);
    std::memcpy(uniforms_[slot].mapped(), &uniforms, used_bytes(frame_));
    ++counters_.uniform_updates;
}

void SceneRenderer::record(VkCommandBuffer cmd, uint32_t slot, VkFramebuffer framebuffer,
                           VkExtent2D extent) {
    update_uniforms(slot);
    record_pass(cmd, slot, pass_for(framebuffer, extent));
}

void SceneRenderer::record_pass(VkCommandBuffer cmd, uint32_t slot, const RecordedPass& pass) {
    std::array<VkClearValue, 2> clears{};
    clears[0].color = {{pass.clear.r, pass.clear.g, pass.clear.b, 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = pass.depth         ? render_pass_
                       : pass.keep_colour ? kept_colour_pass_
                                          : depth_free_pass_;
    begin.framebuffer = pass.framebuffer;
    begin.renderArea = {{0, 0}, {pass.width, pass.height}};
    begin.clearValueCount = static_cast<uint32_t>(clears.size());
    begin.pClearValues = clears.data();
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    record_draw_commands(cmd, slot, pass);
    vkCmdEndRenderPass(cmd);
}

void SceneRenderer::record_draws(VkCommandBuffer cmd, uint32_t slot, VkRect2D region) {
    update_uniforms(slot);
    RecordedPass pass = pass_for(VK_NULL_HANDLE, region.extent);
    pass.x = region.offset.x;
    pass.y = region.offset.y;
    record_draw_commands(cmd, slot, pass);
}

void SceneRenderer::record_draw_commands(VkCommandBuffer cmd, uint32_t slot,
                                         const RecordedPass& pass) {
    assert(slot < uniforms_.size() && "frame slot out of range");
    const VkViewport viewport{float(pass.x),      float(pass.y), float(pass.width),
                              float(pass.height), 0.0f,          1.0f};
    const VkRect2D scissor{{pass.x, pass.y}, {pass.width, pass.height}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    VkPipelineLayout layout = pipelines_.layout();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1,
                            &descriptor_sets_[slot], 0, nullptr);
    constexpr VkShaderStageFlags kStages =
        VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const VkDeviceSize zero = 0;

    if (pass.object_pipeline != VK_NULL_HANDLE) {  // null: a clear-only frame
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.object_pipeline);
        vkCmdBindVertexBuffers(cmd, 0, 1, &pass.object_vertices, &zero);
        vkCmdBindIndexBuffer(cmd, pass.object_indices, 0, pass.object_index_type);
        // One draw per material part (one for a mesh without materials): the same transform, each
        // with its material's index.
        for (uint32_t i = 0; i < pass.object_draw_count; ++i) {
            const ObjectDraw& draw = pass.object_draws[i];
            DrawConstants constants = pass.object;
            constants.material = draw.material;
            vkCmdPushConstants(cmd, layout, kStages, 0, sizeof(constants), &constants);
            vkCmdDrawIndexed(cmd, draw.index_count, 1, draw.first_index, 0, 0);
            ++counters_.object_draws;
        }
    }

    if (pass.lamp_pipeline != VK_NULL_HANDLE) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.lamp_pipeline);
        vkCmdPushConstants(cmd, layout, kStages, 0, sizeof(pass.lamp), &pass.lamp);
        VkBuffer lamp_vb = lamp_->vertices.get();
        vkCmdBindVertexBuffers(cmd, 0, 1, &lamp_vb, &zero);
        vkCmdBindIndexBuffer(cmd, lamp_->indices.get(), 0, lamp_->index_type);
        vkCmdDrawIndexed(cmd, lamp_->index_count, 1, 0, 0, 0);
        ++counters_.lamp_draws;
    }

    // Last, over the object and the lamp; the overlay rebinds the set with its own layout.
    counters_.overlay_draws +=
        overlay_.record(cmd, descriptor_sets_[slot], pass.overlays, pass.object);
    ++counters_.frames_recorded;
}

}  // namespace engine
