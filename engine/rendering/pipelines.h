// engine/rendering/pipelines.h — the Phong, Gouraud and lamp graphics pipelines, created on first
// use.
//
// A pipeline is described by a plain PipelineKey before it is built. Nothing is created up front:
// a headless Phong capture builds one Phong pipeline and never a Gouraud one, and a term whose
// strength is 0 selects a specialization-constant variant without it. The set counts what it
// created so tests can assert it.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// The shaders of a pipeline: one per shading frequency (kFlat: Gouraud's with flat varyings),
/// and the unlit lamp.
enum class Program { kPhong, kGouraud, kLamp, kFlat };

/// Which lighting terms a pipeline evaluates (bit set of kTermAmbient | kTermDiffuse | ...).
enum Term : uint32_t { kTermAmbient = 1, kTermDiffuse = 2, kTermSpecular = 4, kAllTerms = 7 };

/// What a probe pipeline writes instead of the colour (shaders/probe.glsl, `vkshade probe`):
/// kNone for every pipeline but the probe's, which are built only while probing.
enum class ProbeOutput : uint32_t {
    kNone = 0,
    kPosition = 1,  ///< the fragment's camera-relative position
    kNormal = 2,    ///< its interpolated normal, not re-normalised (flipped on a back face)
    kAmbient = 3,   ///< Gouraud: the interpolated ambient term, before the object colour
    kDiffuse = 4,   ///< Gouraud: the interpolated diffuse term
    kSpecular = 5,  ///< Gouraud: the interpolated specular term
};

struct PipelineKey {
    Program program = Program::kPhong;
    uint32_t terms = kAllTerms;  ///< ignored (kAllTerms) for the lamp
    bool front_ccw = true;       ///< false for mirrored transforms (det < 0 flips the winding)
    bool two_sided = false;      ///< back faces drawn, lit with the flipped normal (not the lamp)
    /// Phong only: the phong_flat shaders, whose fragment stage gets the lighting inputs as flat
    /// varyings (lighting.glsl). The same image either way: the flat-inputs shortcut
    /// (engine/rendering/shortcuts.h).
    bool flat_lighting = false;
    /// false: drawn without a depth test, for a frame whose object covers each pixel at most once
    /// and has no lamp beside it (the depth-free shortcut, engine/rendering/shortcuts.h). Always
    /// true for the lamp.
    bool depth_test = true;
    /// The classic mistake the object's shaders make (kMistake, shaders/mistakes.glsl); kNone
    /// compiles every mistake branch away. Always kNone for the lamp.
    Mistake mistake = Mistake::kNone;
    /// The object's probe variant (RGBA32F targets only); kNone for the lamp.
    ProbeOutput probe = ProbeOutput::kNone;
    /// The reflection model (kBlinnPhong, lighting.glsl). Always kPhong for the lamp.
    LightingModel lighting = LightingModel::kPhong;
    /// The highlight's colour (kSpecularLightTint, lighting.glsl). Always kObject for the lamp.
    SpecularTint specular_tint = SpecularTint::kObject;
    bool operator==(const PipelineKey&) const = default;
};

/// The key the object of `frame` is drawn with, read from the frame alone: its shading frequency,
/// the terms asked for (FrameDesc::terms) that some object material has a non-zero strength for,
/// the winding of its model matrix, whether back faces are drawn, its mistake, its reflection
/// model and its specular tint. The fields left at their defaults (flat inputs, the depth test,
/// the probe) are the shortcut layer's and the probe's (SceneRenderer::object_key()).
PipelineKey key_for(const FrameDesc& frame);
/// "phong[ambient+diffuse+specular, ccw]" ("..., ccw, two-sided]" with back faces, ", flat
/// inputs" with flat lighting inputs, ", no depth" without the depth test, ", mistake NAME" with a
/// mistake, ", blinn-phong" for that model, ", light tint" for the light's highlight colour), for
/// --verbose and test messages.
std::string describe(const PipelineKey& key);
const char* to_string(Program program);

class Pipelines {
  public:
    /// Creates the descriptor-set and pipeline layouts; pipelines come later, from get().
    /// `cache` may be VK_NULL_HANDLE.
    static Result<Pipelines> create(const Context& context, VkRenderPass render_pass,
                                    VkPipelineCache cache = VK_NULL_HANDLE);
    Pipelines() = default;

    /// The pipeline for `key`, built the first time it is asked for.
    Result<VkPipeline> get(const PipelineKey& key);

    VkPipelineLayout layout() const { return layout_.get(); }
    VkDescriptorSetLayout set_layout() const { return set_layout_.get(); }
    /// Every pipeline built so far, in creation order.
    const std::vector<PipelineKey>& created() const { return keys_; }

  private:
    Result<PipelineHandle> build(const PipelineKey& key) const;

    VkDevice device_ = VK_NULL_HANDLE;
    VkRenderPass render_pass_ = VK_NULL_HANDLE;
    VkPipelineCache cache_ = VK_NULL_HANDLE;
    DescriptorSetLayoutHandle set_layout_;
    PipelineLayoutHandle layout_;
    std::vector<PipelineKey> keys_;  // parallel to pipelines_
    std::vector<PipelineHandle> pipelines_;
};

}  // namespace engine
