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
#include "engine/scene/lighting.h"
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

/// What the reference computed at one pixel (reference_pixel), for `vkshade probe`.
struct ReferencePixel {
    enum class Hit { kBackground, kLamp, kObject };
    Hit hit = Hit::kBackground;
    glm::dvec3 color{0.0};  ///< the pixel of render_reference's image (linear, unclamped)
    // The object's pixels only:
    uint32_t draw = 0;    ///< index into FrameDesc::draws
    size_t triangle = 0;  ///< index into the mesh's triangles
    /// The pixel's lighting inputs, camera-relative: the interpolated point and normal (flipped on
    /// a back face), the light, the eye and the draw's material.
    LightingInputs inputs{};
    /// The terms before the object colour: Phong shading's at the pixel, Gouraud's interpolated
    /// from its vertices' (so (ambient + diffuse + specular) · objectColor is `color`).
    glm::dvec3 ambient{0.0};
    glm::dvec3 diffuse{0.0};
    glm::dvec3 specular{0.0};
};

/// Renders the draws of `frame` (engine/scene/frame_desc.h) of `mesh`: its shading mode, camera,
/// light, materials and size, the clear colour, the lamp when the frame draws it, two-sided
/// lighting (back faces lit with the flipped normal) and the mistake. Values are linear and
/// unclamped; sRGB output plays no part (the comparison happens before encoding), and gamma-twice
/// gives the object's values as its shader encodes them (the target's encoding comes after).
ReferenceImage render_reference(const FrameDesc& frame, const Mesh& mesh);
/// The reference of `params` at time t: render_reference(describe_frame(params, mesh, t), mesh).
ReferenceImage render_reference(const SceneParams& params, const Mesh& mesh, double t = 0.0);
/// The reference at pixel (x, y) of `frame` (inside it), by the same visibility and shading passes
/// as render_reference restricted to that pixel.
ReferencePixel reference_pixel(const FrameDesc& frame, const Mesh& mesh, uint32_t x, uint32_t y);

}  // namespace engine
