// engine/rendering/probe_readback.h — what the GPU computed at one pixel (`vkshade probe`): the
// real pipeline's colour, and the fragment's inputs read back through the probe variants of the
// object's shaders (shaders/probe.glsl).
//
// The frame is rendered as a capture renders it (8-bit, the capture's encoding) and in RGBA32F,
// then once per probe output with the probe pipeline, into RGBA32F targets of its own: nothing of
// this exists unless a probe asks, so captures pay nothing for it.
#pragma once

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// What the GPU wrote at one pixel.
struct GpuPixel {
    /// The object's fragment won the pixel (not the lamp's, not the clear colour).
    bool on_object = false;
    glm::dvec3 position{0.0};  ///< camera-relative, interpolated
    glm::dvec3 normal{0.0};    ///< interpolated, not re-normalised, flipped on a back face
    /// Gouraud: the interpolated terms before the object colour (the probe variant's); Phong
    /// computes its terms per pixel from position and normal (engine/scene/lighting_probe.h).
    bool has_terms = false;
    glm::dvec3 ambient{0.0};
    glm::dvec3 diffuse{0.0};
    glm::dvec3 specular{0.0};
    glm::dvec3 color{0.0};                ///< the real pipeline's RGBA32F output (linear)
    std::array<uint8_t, 3> color_8bit{};  ///< its output in the capture's format (as a PNG has it)
};

/// The GPU at pixel (x, y) (inside params' size) of the frame of `params` at time t, with `mesh`
/// (params.mesh, made or loaded by the caller).
Result<GpuPixel> probe_gpu_pixel(const Context& context, const SceneParams& params,
                                 const Mesh& mesh, double t, uint32_t x, uint32_t y);

}  // namespace engine
