// engine/reference/sphere_truth.cpp — the exact sphere, ray-cast in double at pixel centres.
//
// Everything is camera-relative (the eye at the origin), as on the GPU and in the reference
// renderer, so the rays all start at the origin and only their directions depend on the pixel.
#include "engine/reference/sphere_truth.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cassert>
#include <cmath>
#include <optional>

#include "engine/scene/lighting.h"
#include "engine/scene/transform.h"

namespace engine {
namespace {

/// The nearer ray parameter s >= 0 where s·d (|d| = 1) meets the sphere of centre c (relative to
/// the eye) and radius r, or nullopt. The roots are taken in the cancellation-free form: the
/// product of the roots is |c|² − r², so the near root is (|c|² − r²) / (b + √disc) with b = d·c.
std::optional<double> intersect_sphere(const glm::dvec3& d, const glm::dvec3& c, double r) {
    const double b = glm::dot(d, c);
    const double dist = glm::length(c);
    const double c_term = (dist - r) * (dist + r);  // |c|² − r² without squaring large values
    const double disc = b * b - c_term;
    if (disc < 0.0) {
        return std::nullopt;
    }
    const double root = std::sqrt(disc);
    if (c_term < 0.0) {
        return b + root;  // the eye is inside: the far root is the only one in front
    }
    if (b <= 0.0) {
        return std::nullopt;  // the sphere is behind the eye
    }
    return c_term / (b + root);
}

}  // namespace

SphereTruthImage render_sphere_truth(const SceneParams& params, const Sphere& sphere, double t) {
    assert(params.width > 0 && params.height > 0 && "render_sphere_truth: empty image");
    assert(sphere.radius > 0.0 && "render_sphere_truth: the radius must be positive");
    const uint32_t width = params.width, height = params.height;
    const glm::dmat4 view = camera_relative_view(params.camera);
    const glm::dmat4 inverse_view_proj =
        glm::inverse(projection(params.camera, double(width) / double(height)) * view);
    // The view axis in camera-relative world space: view depth = dot(P, forward).
    const glm::dvec3 forward = glm::normalize(params.camera.target - params.camera.eye);
    const glm::dvec3 centre = sphere.centre - params.camera.eye;
    const glm::dvec3 light = light_position_at(params.light, t) - params.camera.eye;

    SphereTruthImage image;
    image.color = ImageRgba32f{width, height, std::vector<glm::vec4>(size_t{width} * height)};
    image.covered.assign(image.color.pixels.size(), 0);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const glm::dvec2 ndc((x + 0.5) / width * 2.0 - 1.0, (y + 0.5) / height * 2.0 - 1.0);
            const glm::dvec4 near_h = inverse_view_proj * glm::dvec4(ndc, 0.0, 1.0);
            const glm::dvec3 dir = glm::normalize(glm::dvec3(near_h) / near_h.w);
            const size_t i = size_t{y} * width + x;
            glm::dvec3 color = params.clear_color;
            const std::optional<double> s = intersect_sphere(dir, centre, sphere.radius);
            const double depth = s ? *s * glm::dot(dir, forward) : 0.0;
            if (s && depth >= params.camera.near_plane && depth <= params.camera.far_plane) {
                const glm::dvec3 p = *s * dir;
                color = phong_reflection(
                    LightingInputs{p, (p - centre) / sphere.radius, light, glm::dvec3(0.0),
                                   params.light.color, params.object_color, params.material,
                                   Mistake::kNone, params.lighting, params.specular_tint});
                image.covered[i] = 1;
                ++image.covered_count;
            }
            image.color.pixels[i] = glm::vec4(glm::dvec4(color, 1.0));
        }
    }
    return image;
}

std::vector<uint8_t> both_covered_mask(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                                       uint32_t width, uint32_t height) {
    assert(a.size() == size_t{width} * height && b.size() == a.size() &&
           "both_covered_mask: one byte per pixel in both coverage masks");
    const auto both = [&](uint32_t x, uint32_t y) {
        const size_t i = size_t{y} * width + x;
        return a[i] != 0 && b[i] != 0;
    };
    std::vector<uint8_t> mask(a.size(), 1);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            bool inside = true;
            const uint32_t y0 = y > 0 ? y - 1 : 0, y1 = y + 1 < height ? y + 1 : y;
            const uint32_t x0 = x > 0 ? x - 1 : 0, x1 = x + 1 < width ? x + 1 : x;
            for (uint32_t ny = y0; ny <= y1 && inside; ++ny) {
                for (uint32_t nx = x0; nx <= x1 && inside; ++nx) {
                    inside = both(nx, ny);
                }
            }
            mask[size_t{y} * width + x] = inside ? 0 : 1;
        }
    }
    return mask;
}

}  // namespace engine
