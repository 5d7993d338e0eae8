// engine/rendering/pipelines.cpp — pipeline layouts, embedded shader modules and lazy pipeline
// creation.
#include "engine/rendering/pipelines.h"

#include <array>
#include <cassert>
#include <span>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "engine/core/graphics_pipeline.h"
#include "engine/core/pipeline_layout.h"
#include "engine/rendering/shader_interface.h"
#include "engine/scene/mesh.h"

// SPIR-V compiled at build time by glslangValidator (cmake/Shaders.cmake); regenerate with
//   glslangValidator --target-env vulkan1.0 -Os --vn kPhongVert -o phong.vert.h shaders/phong.vert
#include "shaders/gouraud.frag.h"
#include "shaders/gouraud.vert.h"
#include "shaders/gouraud_flat.frag.h"
#include "shaders/gouraud_flat.vert.h"
#include "shaders/gouraud_flat_probe.frag.h"
#include "shaders/gouraud_flat_probe.vert.h"
#include "shaders/gouraud_probe.frag.h"
#include "shaders/gouraud_probe.vert.h"
#include "shaders/lamp.frag.h"
#include "shaders/lamp.vert.h"
#include "shaders/phong.frag.h"
#include "shaders/phong.vert.h"
#include "shaders/phong_flat.frag.h"
#include "shaders/phong_flat.vert.h"
#include "shaders/phong_probe.frag.h"
#include "shaders/phong_vertex_specular.frag.h"
#include "shaders/phong_vertex_specular.vert.h"

namespace engine {

namespace {

struct ProgramCode {
    std::span<const uint32_t> vert;
    std::span<const uint32_t> frag;
};

ProgramCode code_for(const PipelineKey& key) {
    switch (key.program) {
        case Program::kPhong:
            if (key.probe != ProbeOutput::kNone) {
                return {kPhongVert, kPhongProbeFrag};
            }
            if (key.mistake == Mistake::kSpecularAtVertices) {
                return {kPhongVertexSpecularVert, kPhongVertexSpecularFrag};
            }
            if (key.flat_lighting) {
                return {kPhongFlatVert, kPhongFlatFrag};
            }
            return {kPhongVert, kPhongFrag};
        case Program::kGouraud:
            if (key.probe != ProbeOutput::kNone) {
                return {kGouraudProbeVert, kGouraudProbeFrag};
            }
            return {kGouraudVert, kGouraudFrag};
        case Program::kFlat:
            if (key.probe != ProbeOutput::kNone) {
                return {kGouraudFlatProbeVert, kGouraudFlatProbeFrag};
            }
            return {kGouraudFlatVert, kGouraudFlatFrag};
        case Program::kLamp:
            return {kLampVert, kLampFrag};
    }
    return {};
}

/// The terms (kTerm* bits) some object draw of `frame` lights with a non-zero strength.
uint32_t object_strengths(const FrameDesc& frame) {
    uint32_t terms = 0;
    for (const FrameDraw& draw : frame.draws) {
        if (draw.lamp) {
            continue;
        }
        const Material& m = frame.materials[draw.material].material;
        terms |= (m.ambient != 0.0 ? kTermAmbient : 0u) | (m.diffuse != 0.0 ? kTermDiffuse : 0u) |
                 (m.specular != 0.0 ? kTermSpecular : 0u);
    }
    return terms;
}

/// Whether the object's transform keeps the meshes' counter-clockwise winding (det >= 0). Every
/// object draw has the same model matrix (describe_frame); without one, true.
bool object_front_ccw(const FrameDesc& frame) {
    const FrameDraw* first = nullptr;
    for (const FrameDraw& draw : frame.draws) {
        if (draw.lamp) {
            continue;
        }
        assert((first == nullptr || draw.model == first->model) &&
               "the object's draws share one model matrix");
        first = first == nullptr ? &draw : first;
    }
    return first == nullptr || glm::determinant(glm::dmat3(first->model)) >= 0.0;
}

}  // namespace

const char* to_string(Program program) {
    switch (program) {
        case Program::kPhong:
            return "phong";
        case Program::kGouraud:
            return "gouraud";
        case Program::kLamp:
            return "lamp";
        case Program::kFlat:
            return "flat";
    }
    return "?";
}

PipelineKey key_for(const FrameDesc& frame) {
    PipelineKey key;
    key.program = frame.shading == Shading::kPhong     ? Program::kPhong
                  : frame.shading == Shading::kGouraud ? Program::kGouraud
                                                       : Program::kFlat;
    // A term is compiled in when it is asked for (--terms) and some material of the object has a
    // non-zero strength for it: a term that is 0 everywhere adds 0 to every pixel.
    const uint32_t asked = (frame.terms.ambient ? kTermAmbient : 0u) |
                           (frame.terms.diffuse ? kTermDiffuse : 0u) |
                           (frame.terms.specular ? kTermSpecular : 0u);
    key.terms = asked & object_strengths(frame);
    key.front_ccw = object_front_ccw(frame);
    key.two_sided = frame.two_sided;
    key.mistake = frame.mistake;
    key.lighting = frame.lighting;
    key.specular_tint = frame.specular_tint;
    return key;
}

std::string describe(const PipelineKey& key) {
    std::string terms;
    const std::array<std::pair<uint32_t, const char*>, 3> names{
        {{kTermAmbient, "ambient"}, {kTermDiffuse, "diffuse"}, {kTermSpecular, "specular"}}};
    for (const auto& [bit, name] : names) {
        if ((key.terms & bit) != 0) {
            terms += terms.empty() ? name : std::string("+") + name;
        }
    }
    if (key.program == Program::kLamp) {
        terms = "unlit";
    }
    return std::string(to_string(key.program)) + "[" + (terms.empty() ? "black" : terms) + ", " +
           (key.front_ccw ? "ccw" : "cw") + (key.two_sided ? ", two-sided" : "") +
           (key.flat_lighting ? ", flat inputs" : "") + (key.depth_test ? "" : ", no depth") +
           (key.mistake == Mistake::kNone ? ""
                                          : std::string(", mistake ") + to_string(key.mistake)) +
           (key.lighting == LightingModel::kPhong ? ""
                                                  : std::string(", ") + to_string(key.lighting)) +
           (key.specular_tint == SpecularTint::kObject ? "" : ", light tint") +
           (key.probe == ProbeOutput::kNone
                ? ""
                : ", probe " + std::to_string(static_cast<uint32_t>(key.probe))) +
           "]";
}

Result<Pipelines> Pipelines::create(const Context& context, VkRenderPass render_pass,
                                    VkPipelineCache cache) {
    Pipelines p;
    p.device_ = context.device();
    p.render_pass_ = render_pass;
    p.cache_ = cache;

    VkDescriptorSetLayoutBinding binding{};
    binding.binding = 0;
    binding.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    binding.descriptorCount = 1;
    binding.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    auto set_layout = create_set_layout(p.device_, {&binding, 1});
    if (!set_layout) {
        return std::unexpected(set_layout.error());
    }
    p.set_layout_ = std::move(*set_layout);
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                    sizeof(DrawConstants)};
    auto layout = create_pipeline_layout(p.device_, p.set_layout_.get(), range);
    if (!layout) {
        return std::unexpected(layout.error());
    }
    p.layout_ = std::move(*layout);
    return p;
}

Result<VkPipeline> Pipelines::get(const PipelineKey& requested) {
    PipelineKey key = requested;
    if (key.program == Program::kLamp) {
        key.terms = kAllTerms;
        key.two_sided = false;
        key.depth_test = true;
        key.mistake = Mistake::kNone;  // the lamp's shaders light nothing
        key.probe = ProbeOutput::kNone;
        key.lighting = LightingModel::kPhong;
        key.specular_tint = SpecularTint::kObject;
    }
    if (key.program != Program::kPhong || key.mistake == Mistake::kSpecularAtVertices ||
        key.probe != ProbeOutput::kNone) {
        // Gouraud lights per vertex; the lamp is unlit; the vertex-specular variant has no flat
        // inputs; the probe variants read the blocks as they are.
        key.flat_lighting = false;
    }
    if ((key.program == Program::kGouraud || key.program == Program::kFlat) &&
        key.mistake == Mistake::kSpecularAtVertices) {
        key.mistake = Mistake::kNone;  // Gouraud and flat light the specular per vertex anyway
    }
    for (size_t i = 0; i < keys_.size(); ++i) {
        if (keys_[i] == key) {
            return pipelines_[i].get();
        }
    }
    auto pipeline = build(key);
    if (!pipeline) {
        return std::unexpected(pipeline.error());
    }
    keys_.push_back(key);
    pipelines_.push_back(std::move(*pipeline));
    return pipelines_.back().get();
}

Result<PipelineHandle> Pipelines::build(const PipelineKey& key) const {
    const ProgramCode code = code_for(key);
    auto vert = create_shader_module(device_, code.vert, to_string(key.program));
    auto frag = create_shader_module(device_, code.frag, to_string(key.program));
    if (!vert || !frag) {
        return std::unexpected(vert ? frag.error() : vert.error());
    }

    // Terms left out are compiled out through the specialization constants of lighting.glsl, and
    // so is the back-face branch of a one-sided pipeline.
    // The mistake (an int constant) compiles away the same way, and so do the reflection model and
    // the specular tint; the probe's output (an int) is read only by the probe variants (a
    // constant a module lacks is ignored).
    static_assert(sizeof(VkBool32) == sizeof(int32_t));
    const std::array<uint32_t, 8> terms{
        (key.terms & kTermAmbient) != 0 ? VK_TRUE : VK_FALSE,
        (key.terms & kTermDiffuse) != 0 ? VK_TRUE : VK_FALSE,
        (key.terms & kTermSpecular) != 0 ? VK_TRUE : VK_FALSE,
        key.two_sided ? VK_TRUE : VK_FALSE,
        static_cast<uint32_t>(key.mistake),
        key.lighting == LightingModel::kBlinnPhong ? VK_TRUE : VK_FALSE,
        key.specular_tint == SpecularTint::kLight ? VK_TRUE : VK_FALSE,
        static_cast<uint32_t>(key.probe)};
    std::array<VkSpecializationMapEntry, 8> entries{};
    for (uint32_t i = 0; i < entries.size(); ++i) {
        entries[i] = {kSpecAmbient + i, i * uint32_t{sizeof(uint32_t)}, sizeof(uint32_t)};
    }
    entries.back().constantID = kSpecProbeOutput;
    VkSpecializationInfo spec{};
    spec.mapEntryCount = static_cast<uint32_t>(entries.size());
    spec.pMapEntries = entries.data();
    spec.dataSize = sizeof(terms);
    spec.pData = terms.data();

    const std::array<VkVertexInputBindingDescription, 1> bindings{
        {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}}};
    const std::array<VkVertexInputAttributeDescription, 2> attributes{{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
    }};

    GraphicsPipelineDesc desc;
    desc.name = to_string(key.program);
    desc.vertex = vert->get();
    desc.fragment = frag->get();
    desc.specialization = &spec;
    desc.bindings = bindings;
    // The lamp reads positions only; an unused attribute would draw a validation warning.
    desc.attributes = std::span(attributes).first(key.program == Program::kLamp ? 1 : 2);
    desc.cull = key.two_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
    // Meshes are counter-clockwise seen from outside; the projection's Y flip keeps that CCW in
    // Vulkan's framebuffer coordinates. A mirroring model matrix reverses it.
    desc.front_face = key.front_ccw ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE;
    desc.depth_test = key.depth_test;
    desc.layout = layout_.get();
    desc.render_pass = render_pass_;
    desc.cache = cache_;
    return create_graphics_pipeline(device_, desc);
}

}  // namespace engine
