// engine/rendering/draw_constants.cpp — frame set-up in double and the conversion to the shaders'
// float blocks (engine/rendering/draw_constants.h).
#include "engine/rendering/draw_constants.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <limits>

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
    apply_surface(dc, frame.materials[draw.material]);
    assert(is_finite(dc) && "validate() bounds the inputs so that the draw constants are finite");
    return dc;
}

void apply_surface(DrawConstants& constants, const Surface& surface) {
    constants.color =
        glm::vec4(glm::vec3(surface.color), static_cast<float>(surface.material.specular));
    constants.normal_matrix[0].w = to_gpu_exponent(surface.material.shininess);
}

DrawConstants lamp_constants(const FrameDesc& frame, const FrameDraw& lamp) {
    DrawConstants dc{};
    dc.model = glm::mat4(glm::dmat4(glm::dmat3(lamp.model)));
    dc.color = glm::vec4(glm::vec3(frame.lights.front().color), 1.0f);
    assert(is_finite(dc) && "validate() bounds the lamp size and the light colour");
    return dc;
}

FrameUniforms frame_uniforms(const FrameDesc& frame) {
    const FrameLight& light = frame.lights.front();
    // Ambient and diffuse are the scene's in every material (mesh_parts.h); the shaders read the
    // draw's specular strength and shininess from its push constants.
    const Material& material = frame.materials.front().material;
    FrameUniforms u{};
    u.view_proj = glm::mat4(frame.view_proj());
    u.light_pos = glm::vec4(glm::vec3(light.position - frame.eye), 1.0f);
    u.light_color = glm::vec4(glm::vec3(light.color), 1.0f);
    u.material = glm::vec4(float(material.ambient), float(material.diffuse),
                           float(material.specular), to_gpu_exponent(material.shininess));
    u.view_pos = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    u.view_space_light = glm::vec4(glm::vec3(view_space_light(frame.view, light.position)), 1.0f);
    assert(is_finite(u) && "validate() bounds the inputs so that the frame uniforms are finite");
    return u;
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
    static_assert(sizeof(DrawConstants) % sizeof(float) == 0);
    return all_finite(reinterpret_cast<const float*>(&constants),
                      sizeof(constants) / sizeof(float));
}

bool is_finite(const FrameUniforms& uniforms) {
    static_assert(sizeof(FrameUniforms) % sizeof(float) == 0);
    return all_finite(reinterpret_cast<const float*>(&uniforms), sizeof(uniforms) / sizeof(float));
}

}  // namespace engine
