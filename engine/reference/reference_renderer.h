// engine/reference/reference_renderer.h — the CPU reference image of a scene, in double.
//
// Ray-casts every pixel centre against the mesh (and the lamp cube), so barycentrics are exactly
// perspective-correct, and shades with engine::phong_reflection: per pixel with the interpolated
// normal for Phong, per vertex with interpolated colours for Gouraud, the first vertex's colour
// over each triangle for flat. It uses the same model, normal and projection matrices as the GPU
// path (engine/scene/transform.h) and the same pixel-centre convention (pixel (x, y) covers NDC
// ((x+0.5)/W·2−1, (y+0.5)/H·2−1), row 0 at the top).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/image/image.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// Patch id of the background and of the lamp in ReferenceImage::patch.
inline constexpr int32_t kBackgroundPatch = -1;
inline constexpr int32_t kLampPatch = -2;

struct ReferenceImage {
    ImageRgba32f color;          ///< unclamped linear colour; background = clear colour, alpha 1
    std::vector<int32_t> patch;  ///< per pixel: mesh patch id, kLampPatch or kBackgroundPatch
    /// Per pixel 1 where the comparison must not look: within 1 pixel (8-neighbourhood) of a pixel
    /// with a different patch id (silhouettes, the cube's edges, the lamp's outline); with flat
    /// shading, of a pixel of another triangle (each triangle has its own colour).
    std::vector<uint8_t> mask;

    double masked_fraction() const;
};

/// Renders the draws of `frame` (engine/scene/frame_desc.h) of `mesh`: its shading mode, camera,
/// light, materials and size, the clear colour, the lamp when the frame draws it, two-sided
/// lighting (back faces lit with the flipped normal) and the mistake. Values are linear and
/// unclamped; sRGB output plays no part (the comparison happens before encoding), and gamma-twice
/// gives the object's values as its shader encodes them (the target's encoding comes after).
ReferenceImage render_reference(const FrameDesc& frame, const Mesh& mesh);
/// The reference of `params` at time t: render_reference(describe_frame(params, mesh, t), mesh).
ReferenceImage render_reference(const SceneParams& params, const Mesh& mesh, double t = 0.0);

}  // namespace engine
