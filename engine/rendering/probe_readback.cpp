// engine/rendering/probe_readback.cpp — the GPU's values at one pixel
// (engine/rendering/probe_readback.h).
#include "engine/rendering/probe_readback.h"

#include <glm/vec4.hpp>

#include <cassert>

#include "engine/rendering/offscreen.h"
#include "engine/scene/mistake.h"

namespace engine {
namespace {

// Alpha the probe variants write on the object (shaders/probe.glsl, kProbeObjectAlpha); the clear
// colour and the lamp write 1.
constexpr float kProbeObjectAlpha = -1.0f;

Result<OffscreenRenderer> make_renderer(const Context& context, const SceneParams& params,
                                        const Mesh& mesh, ColorFormat format) {
    // The renderer draws the caller's mesh (an OBJ was loaded and checked before).
    MeshLoader loader = [&mesh](const MeshParams&) -> Result<Mesh> { return mesh; };
    return OffscreenRenderer::create(context, format, params.width, params.height, 1, loader);
}

// The pixel (x, y) of the frame rendered with probe output `output` (kNone: the colour).
Result<glm::vec4> float_pixel(OffscreenRenderer& renderer, const SceneParams& params, double t,
                              ProbeOutput output, uint32_t x, uint32_t y) {
    renderer.set_probe_output(output);
    auto image = renderer.render_rgba32f(params, t);
    if (!image) {
        return std::unexpected(image.error());
    }
    return image->at(x, y);
}

}  // namespace

Result<GpuPixel> probe_gpu_pixel(const Context& context, const SceneParams& params,
                                 const Mesh& mesh, double t, uint32_t x, uint32_t y) {
    assert(x < params.width && y < params.height && "probe_gpu_pixel: outside the image");
    GpuPixel out;
    {
        // As a capture writes the frame: 8-bit, in its encoding.
        auto renderer =
            make_renderer(context, params, mesh,
                          srgb_output(params) ? ColorFormat::kRgba8Srgb : ColorFormat::kRgba8Unorm);
        if (!renderer) {
            return std::unexpected(renderer.error());
        }
        auto image = renderer->render_rgba8(params, t);
        if (!image) {
            return std::unexpected(image.error());
        }
        const size_t at = (size_t{y} * params.width + x) * 4;
        out.color_8bit = {image->bytes[at], image->bytes[at + 1], image->bytes[at + 2]};
    }
    auto renderer = make_renderer(context, params, mesh, ColorFormat::kRgba32f);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    auto color = float_pixel(*renderer, params, t, ProbeOutput::kNone, x, y);
    auto position = color ? float_pixel(*renderer, params, t, ProbeOutput::kPosition, x, y) : color;
    auto normal =
        position ? float_pixel(*renderer, params, t, ProbeOutput::kNormal, x, y) : position;
    if (!normal) {
        return std::unexpected(normal.error());
    }
    out.color = glm::dvec3(glm::vec3(*color));
    out.on_object = position->w == kProbeObjectAlpha;
    if (!out.on_object) {
        return out;
    }
    out.position = glm::dvec3(glm::vec3(*position));
    out.normal = glm::dvec3(glm::vec3(*normal));
    // Gouraud and flat light at the vertices: the pixel's terms are the vertices' interpolated
    // (or the provoking vertex's), not the model at the pixel.
    if (params.shading != Shading::kPhong) {
        out.has_terms = true;
        const std::array<std::pair<ProbeOutput, glm::dvec3*>, 3> terms{
            {{ProbeOutput::kAmbient, &out.ambient},
             {ProbeOutput::kDiffuse, &out.diffuse},
             {ProbeOutput::kSpecular, &out.specular}}};
        for (const auto& [output, value] : terms) {
            auto term = float_pixel(*renderer, params, t, output, x, y);
            if (!term) {
                return std::unexpected(term.error());
            }
            *value = glm::dvec3(glm::vec3(*term));
        }
    }
    return out;
}

}  // namespace engine
