// app/probe/probe_json.cpp — the probe's JSON object (app/probe/probe_json.h).
#include "app/probe/probe_json.h"

#include <glm/vec4.hpp>

#include "engine/image/image_compare.h"
#include "engine/scene/lighting_probe.h"
#include "engine/scene/mistake.h"
#include "engine/scene/transform.h"

namespace app {
namespace {

using json = nlohmann::ordered_json;

json vec(const glm::dvec3& v) {
    return json::array({v.x, v.y, v.z});
}

json rgb8(const std::array<uint8_t, 3>& c) {
    return json::array({c[0], c[1], c[2]});
}

/// A linear colour as the capture writes it (8-bit, its encoding): engine::to_rgba8's rounding.
std::array<uint8_t, 3> as_8bit(const glm::dvec3& color, bool srgb) {
    const engine::ImageRgba32f one{1, 1, {glm::vec4(glm::vec3(color), 1.0f)}};
    const engine::ImageRgba8 encoded = engine::to_rgba8(one, srgb);
    return {encoded.bytes[0], encoded.bytes[1], encoded.bytes[2]};
}

/// The lighting inputs of the frame's object where the reference did not see it: its first
/// draw's material, the light as the shaders light with it (camera-relative), the eye at 0.
engine::LightingInputs frame_inputs(const engine::FrameDesc& frame) {
    uint32_t material = 0;
    for (const engine::FrameDraw& draw : frame.draws) {
        if (!draw.lamp) {
            material = draw.material;
            break;
        }
    }
    const glm::dvec3 light = frame.lights.front().position;
    engine::LightingInputs in;
    in.light_pos = frame.mistake == engine::Mistake::kViewSpaceMix
                       ? engine::view_space_light(frame.view, light)
                       : light - frame.eye;
    in.view_pos = glm::dvec3(0.0);
    in.light_color = frame.lights.front().color;
    in.object_color = frame.materials[material].color;
    in.material = frame.materials[material].material;
    in.mistake = frame.mistake;
    in.model = frame.lighting;
    in.tint = frame.specular_tint;
    return in;
}

/// One side's values on the object: the model explained at `in` (engine/scene/lighting_probe.h)
/// with the frame's terms drawn, with the terms given (Gouraud's interpolated ones, flat's
/// provoking vertex's) or the model's at the pixel. H and N·H only for Blinn-Phong.
json side_on_object(const engine::LightingInputs& in, engine::Terms drawn, const glm::dvec3& eye,
                    const glm::dvec3* terms) {
    const engine::LightingExplained e = engine::explain_lighting(in, drawn);
    const glm::dvec3 ambient = terms != nullptr ? terms[0] : e.ambient;
    const glm::dvec3 diffuse = terms != nullptr ? terms[1] : e.diffuse;
    const glm::dvec3 specular = terms != nullptr ? terms[2] : e.specular;
    json side{{"on_object", true},
              {"position", vec(in.position)},
              {"position_world", vec(in.position + eye)},
              {"normal_interpolated", vec(e.normal_interpolated)},
              {"normal", vec(e.normal)},
              {"L", vec(e.to_light)},
              {"V", vec(e.to_eye)},
              {"R", vec(e.reflected)}};
    const bool blinn = in.model == engine::LightingModel::kBlinnPhong;
    if (blinn) {
        side["H"] = vec(e.halfway);
    }
    side["n_dot_l"] = e.n_dot_l;
    side["r_dot_v"] = e.r_dot_v;
    if (blinn) {
        side["n_dot_h"] = e.n_dot_h;
    }
    side["specular_factor"] = e.specular_factor;
    side["ambient"] = vec(ambient);
    side["diffuse"] = vec(diffuse);
    side["specular"] = vec(specular);
    side["model_color_linear"] = vec(engine::combine_terms(in, ambient, diffuse, specular));
    return side;
}

/// a − b: an integer for integers (8-bit levels), else a double.
json minus(const json& a, const json& b) {
    if (a.is_number_integer() && b.is_number_integer()) {
        return a.get<int64_t>() - b.get<int64_t>();
    }
    return a.get<double>() - b.get<double>();
}

/// gpu − reference for every number and list of numbers both sides have.
json difference(const json& gpu, const json& reference) {
    json out = json::object();
    for (const auto& [key, a] : gpu.items()) {
        if (!reference.contains(key)) {
            continue;
        }
        const json& b = reference[key];
        if (a.is_number() && b.is_number()) {
            out[key] = minus(a, b);
        } else if (a.is_array() && b.is_array() && a.size() == b.size()) {
            json d = json::array();
            for (size_t i = 0; i < a.size(); ++i) {
                d.push_back(minus(a[i], b[i]));
            }
            out[key] = d;
        }
    }
    return out;
}

const char* hit_name(engine::ReferencePixel::Hit hit) {
    switch (hit) {
        case engine::ReferencePixel::Hit::kObject:
            return "object";
        case engine::ReferencePixel::Hit::kLamp:
            return "lamp";
        case engine::ReferencePixel::Hit::kBackground:
            return "background";
    }
    return "?";
}

}  // namespace

nlohmann::ordered_json probe_json(const engine::SceneParams& params, const engine::FrameDesc& frame,
                                  const ProbeWhere& where, const engine::GpuPixel& gpu,
                                  const engine::ReferencePixel& reference) {
    const bool srgb = engine::srgb_output(params);
    const bool ref_on = reference.hit == engine::ReferencePixel::Hit::kObject;
    engine::LightingInputs in = ref_on ? reference.inputs : frame_inputs(frame);

    json gpu_side = json{{"on_object", false}};
    if (gpu.on_object) {
        in.position = gpu.position;
        in.normal = gpu.normal;
        const glm::dvec3 terms[3] = {gpu.ambient, gpu.diffuse, gpu.specular};
        gpu_side = side_on_object(in, frame.terms, frame.eye, gpu.has_terms ? terms : nullptr);
    }
    gpu_side["color_linear"] = vec(gpu.color);
    gpu_side["color_8bit"] = rgb8(gpu.color_8bit);

    json ref_side = json{{"on_object", false}};
    if (ref_on) {
        const glm::dvec3 terms[3] = {reference.ambient, reference.diffuse, reference.specular};
        ref_side = side_on_object(reference.inputs, frame.terms, frame.eye, terms);
    }
    ref_side["hit"] = hit_name(reference.hit);
    ref_side["color_linear"] = vec(reference.color);
    ref_side["color_8bit"] = rgb8(as_8bit(reference.color, srgb));

    const char* terms_from = params.shading == engine::Shading::kGouraud
                                 ? "the vertices' terms, interpolated (Gouraud)"
                             : params.shading == engine::Shading::kFlat
                                 ? "the triangle's first (provoking) vertex's terms (flat)"
                                 : "this pixel";
    return json{{"pixel", json::array({where.x, where.y})},
                {"size", json::array({params.width, params.height})},
                {"frame", where.frame},
                {"t", where.t},
                {"shading", engine::to_string(params.shading)},
                {"lighting", engine::to_string(frame.lighting)},
                {"specular_tint", engine::to_string(frame.specular_tint)},
                {"terms", engine::to_string(frame.terms)},
                {"mistake", engine::to_string(frame.mistake)},
                {"space", "camera-relative world space: world axes, the eye at the origin"},
                {"terms_from", terms_from},
                {"light_position", vec(in.light_pos)},
                {"light_color", vec(in.light_color)},
                {"object_color", vec(in.object_color)},
                {"material",
                 {{"ambient", in.material.ambient},
                  {"diffuse", in.material.diffuse},
                  {"specular", in.material.specular},
                  {"shininess", in.material.shininess}}},
                {"on_object", gpu.on_object},
                {"gpu", gpu_side},
                {"reference", ref_side},
                {"difference", difference(gpu_side, ref_side)}};
}

engine::Result<nlohmann::ordered_json> probe_pixel(const engine::Context& context,
                                                   const engine::SceneParams& params,
                                                   const engine::Mesh& mesh,
                                                   const ProbeWhere& where) {
    auto gpu = engine::probe_gpu_pixel(context, params, mesh, where.t, where.x, where.y);
    if (!gpu) {
        return std::unexpected(gpu.error());
    }
    const engine::FrameDesc frame = engine::describe_frame(params, mesh, where.t);
    const engine::ReferencePixel reference = engine::reference_pixel(frame, mesh, where.x, where.y);
    return probe_json(params, frame, where, *gpu, reference);
}

}  // namespace app
