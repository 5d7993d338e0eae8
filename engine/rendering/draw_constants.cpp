// engine/rendering/draw_constants.cpp — frame set-up in double and the conversion to the shaders'
// float blocks (engine/rendering/draw_constants.h).
#include "engine/rendering/draw_constants.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "engine/scene/transform.h"

namespace engine {
namespace {

constexpr double kFloatMax = double(std::numeric_limits<float>::max());

/// A float as short as it reads back as a float ("3e30", not 2.999999894026671e30).
std::string float_text(float value) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    double shortest = 0.0;
    std::from_chars(buffer, end, shortest);
    return ec == std::errc{} ? format_number(shortest) : format_number(double(value));
}

bool all_finite(const float* values, size_t count) {
    return std::all_of(values, values + count, [](float v) { return std::isfinite(v); });
}

}  // namespace

float to_gpu_exponent(double shininess) {
    return static_cast<float>(std::min(shininess, kFloatMax));
}

glm::mat3 to_gpu_normal_matrix(const glm::dmat3& normal_matrix) {
    double largest = 0.0;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            largest = std::max(largest, std::abs(normal_matrix[c][r]));
        }
    }
    if (largest == 0.0) {
        return glm::mat3(0.0f);
    }
    // By a power of two, which is exact: the float entries keep the mantissas they would have had
    // unscaled, only their exponent moves into float's range.
    int exponent = 0;
    std::frexp(largest, &exponent);
    glm::mat3 scaled;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            scaled[c][r] = static_cast<float>(std::ldexp(normal_matrix[c][r], -exponent));
        }
    }
    return scaled;
}

DrawConstants object_constants(const FrameDesc& frame, const FrameDraw& draw) {
    // Camera-relative in double first: only the small difference is rounded to float.
    const glm::dmat4 relative = glm::translate(glm::dmat4(1.0), -frame.eye) * draw.model;
    DrawConstants dc{};
    dc.model = glm::mat4(relative);
    const glm::mat3 normal = to_gpu_normal_matrix(draw.normal_matrix);
    for (int i = 0; i < 3; ++i) {
        dc.normal_matrix[i] = glm::vec4(normal[i], 0.0f);
    }
    dc.material = draw.material;
    assert(is_finite(dc) && "validate() bounds the inputs so that the draw constants are finite");
    return dc;
}

DrawConstants lamp_constants(const FrameDraw& lamp) {
    DrawConstants dc{};
    dc.model = glm::mat4(glm::dmat4(glm::dmat3(lamp.model)));
    assert(is_finite(dc) && "validate() bounds the lamp size");
    return dc;
}

GpuMaterial to_gpu_material(const FrameMaterial& material) {
    return GpuMaterial{.color = glm::vec3(material.color),
                       .ka = static_cast<float>(material.material.ambient),
                       .kd = static_cast<float>(material.material.diffuse),
                       .ks = static_cast<float>(material.material.specular),
                       .shininess = to_gpu_exponent(material.material.shininess),
                       .padding = 0.0f};
}

FrameUniforms frame_uniforms(const FrameDesc& frame) {
    assert(frame.lights.size() <= kMaxLights && frame.materials.size() <= kMaxMaterials &&
           "check_material_count() bounds the materials; scenes have one light");
    FrameUniforms u{};
    u.view_proj = glm::mat4(frame.view_proj());
    u.view_pos = glm::vec3(0.0f);
    u.light_count = static_cast<int32_t>(frame.lights.size());
    const glm::dvec3 light = frame.lights.front().position;
    u.view_space_light = glm::vec3(view_space_light(frame.view, light));
    for (size_t i = 0; i < frame.lights.size(); ++i) {
        u.lights[i] = GpuLight{glm::vec3(frame.lights[i].position - frame.eye),
                               glm::vec3(frame.lights[i].color)};
    }
    for (size_t i = 0; i < frame.materials.size(); ++i) {
        u.materials[i] = to_gpu_material(frame.materials[i]);
    }
    assert(is_finite(u) && "validate() bounds the inputs so that the frame uniforms are finite");
    return u;
}

size_t used_bytes(const FrameDesc& frame) {
    return offsetof(FrameUniforms, materials) + frame.materials.size() * sizeof(GpuMaterial);
}

Result<void> check_material_count(size_t parts) {
    if (parts <= kMaxMaterials) {
        return {};
    }
    return fail_input(Param::kObjPath,
                      "the model is drawn in " + std::to_string(parts) +
                          " material parts; at most " + std::to_string(kMaxMaterials) +
                          " are drawn (or --materials none draws it in the scene's colour)",
                      double(kMaxMaterials));
}

Result<void> check_mesh_range(const Mesh& mesh) {
    float largest = 0.0f;
    bool normals_finite = true;
    for (const Vertex& v : mesh.vertices) {
        // !(a <= b) also catches NaN: the largest stays NaN-free and the test below sees it.
        for (int i = 0; i < 3; ++i) {
            const float a = std::abs(v.position[i]);
            largest = !(a <= largest) ? a : largest;
            normals_finite = normals_finite && std::isfinite(v.normal[i]);
        }
    }
    if (!(double(largest) <= limits::kMaxCoordinate)) {
        return fail_input(Param::kObjPath,
                          "the model has a coordinate of magnitude " + float_text(largest) +
                              "; the largest accepted is " + format_number(limits::kMaxCoordinate) +
                              " (a model fitted to the unit box always is in range)",
                          limits::kMaxCoordinate);
    }
    if (!normals_finite) {
        return fail_input(Param::kObjPath, "the model has a normal that is not finite");
    }
    return {};
}

bool is_finite(const DrawConstants& constants) {
    return all_finite(&constants.model[0][0], 16) && all_finite(&constants.normal_matrix[0][0], 12);
}

bool is_finite(const FrameUniforms& uniforms) {
    bool finite = all_finite(&uniforms.view_proj[0][0], 16) &&
                  all_finite(&uniforms.view_pos[0], 3) &&
                  all_finite(&uniforms.view_space_light[0], 3);
    for (const GpuLight& light : uniforms.lights) {
        finite = finite && all_finite(&light.position[0], 3) && all_finite(&light.color[0], 3);
    }
    for (const GpuMaterial& m : uniforms.materials) {
        const float values[] = {m.color.r, m.color.g, m.color.b, m.ka, m.kd, m.ks, m.shininess};
        finite = finite && all_finite(values, 7);
    }
    return finite;
}

}  // namespace engine
