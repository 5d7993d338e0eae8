// engine/scene/frame_desc.cpp — building a FrameDesc (engine/scene/frame_desc.h).
#include "engine/scene/frame_desc.h"

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/lighting.h"
#include "engine/scene/transform.h"

namespace engine {

const FrameDraw* FrameDesc::lamp() const {
    for (const FrameDraw& draw : draws) {
        if (draw.lamp) {
            return &draw;
        }
    }
    return nullptr;
}

void describe_frame(FrameDesc& desc, const SceneParams& params, std::span<const DrawnPart> parts,
                    double t) {
    desc.width = params.width;
    desc.height = params.height;
    desc.view = camera_relative_view(params.camera);
    desc.proj = projection(params.camera, double(params.width) / double(params.height));
    desc.near_plane = params.camera.near_plane;
    desc.far_plane = params.camera.far_plane;
    desc.eye = params.camera.eye;
    desc.lights.clear();
    desc.lights.push_back(FrameLight{light_position_at(params.light, t), params.light.color});
    desc.clear_color = params.clear_color;
    desc.shading = params.shading;
    desc.lighting = params.lighting;
    desc.specular_tint = params.specular_tint;
    desc.two_sided = params.two_sided;
    desc.mistake = params.mistake;
    desc.overlays = params.overlays;
    desc.terms = params.terms;
    desc.convex = is_convex(params.mesh.kind);

    const glm::dmat4 model = model_matrix(params.transform);
    const glm::dmat3 normals = normal_matrix(model);
    desc.materials.clear();
    desc.draws.clear();
    for (const DrawnPart& part : parts) {
        desc.draws.push_back(FrameDraw{part.first_triangle, part.triangle_count,
                                       static_cast<uint32_t>(desc.materials.size()), model, normals,
                                       false});
        desc.materials.push_back(part.surface);
    }
    const glm::dvec3 light = desc.lights.front().position;
    if (params.light.draw_lamp && !lamp_too_near(params, light)) {
        const glm::dmat4 lamp_model =
            glm::scale(glm::translate(glm::dmat4(1.0), light), glm::dvec3(params.light.lamp_size));
        desc.draws.push_back(FrameDraw{0, 0, 0, lamp_model, glm::dmat3(1.0), true});
    }
}

FrameDesc describe_frame(const SceneParams& params, const std::vector<MeshPart>& parts,
                         size_t triangle_count, double t) {
    FrameDesc desc;
    describe_frame(desc, params, drawn_parts(params, parts, triangle_count), t);
    return desc;
}

FrameDesc describe_frame(const SceneParams& params, const Mesh& mesh, double t) {
    return describe_frame(params, mesh.parts, mesh.triangle_count(), t);
}

}  // namespace engine
