// engine/reference/sphere_truth.h — the exact sphere as ground truth for the accuracy report.
//
// A tessellated sphere is only an approximation of the surface the user means. The truth here is
// the exact sphere, ray-cast in double at pixel centres (the same pixel-centre and camera
// conventions as engine/reference/reference_renderer.h), with its analytic normal, shaded by the
// same lighting model (engine::phong_reflection). The lamp is not drawn.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

#include "engine/image/image.h"
#include "engine/scene/scene_params.h"

namespace engine {

/// A sphere in world space.
struct Sphere {
    glm::dvec3 centre{0.0, 0.0, 0.0};
    double radius = 1.0;  ///< > 0
};

struct SphereTruthImage {
    ImageRgba32f color;            ///< linear, unclamped; background = clear colour, alpha 1
    std::vector<uint8_t> covered;  ///< per pixel 1 where the centre's ray hits the sphere
    uint64_t covered_count = 0;
};

/// Ray-casts `sphere` seen by params.camera at params.width × params.height, lit by params.light
/// at time t with params.material and params.object_color. params.mesh and params.transform are
/// ignored: `sphere` is the object. Hits outside [near, far] (view depth) count as misses.
SphereTruthImage render_sphere_truth(const SceneParams& params, const Sphere& sphere,
                                     double t = 0.0);

/// The pixels two renders can be compared on: 0 where both `a` and `b` cover the pixel and so do
/// all 8 neighbours (inside the image), 1 elsewhere — the silhouettes of both, widened by one
/// pixel, are left out. Same-sized masks, one byte per pixel (asserted).
std::vector<uint8_t> both_covered_mask(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                                       uint32_t width, uint32_t height);

}  // namespace engine
