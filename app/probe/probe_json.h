// app/probe/probe_json.h — `vkshade probe`'s output: the GPU's and the reference's values at one
// pixel side by side, and their difference, as one JSON object (docs/probe.md).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/reference/reference_renderer.h"
#include "engine/rendering/probe_readback.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/scene_params.h"

namespace app {

/// Where and when the probe looked.
struct ProbeWhere {
    uint32_t x = 0;
    uint32_t y = 0;
    int frame = 0;
    double t = 0.0;
};

/// The probe's JSON object, its keys in the order written: the pixel, the scene's shading,
/// "on_object" (the GPU's), then "gpu", "reference" and "difference" (gpu − reference, where both
/// saw the object; only the colours otherwise). The GPU side's lighting values are the C++ twin's
/// (engine/scene/lighting_probe.h) at the GPU's position and normal (Gouraud: its interpolated
/// terms), beside the colour its real pipeline produced.
nlohmann::ordered_json probe_json(const engine::SceneParams& params, const engine::FrameDesc& frame,
                                  const ProbeWhere& where, const engine::GpuPixel& gpu,
                                  const engine::ReferencePixel& reference);

/// Probes pixel (where.x, where.y) of the frame of `params` at where.t with `mesh` (params.mesh,
/// made or loaded by the caller): the GPU on `context` (engine/rendering/probe_readback.h) and the
/// reference, as probe_json. `vkshade probe` prints it; the viewer shows it for a clicked pixel.
engine::Result<nlohmann::ordered_json> probe_pixel(const engine::Context& context,
                                                   const engine::SceneParams& params,
                                                   const engine::Mesh& mesh,
                                                   const ProbeWhere& where);

}  // namespace app
