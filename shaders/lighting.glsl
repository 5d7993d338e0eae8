// shaders/lighting.glsl — the one definition of the lighting model and the interface blocks.
//
// Included by the Phong, Gouraud and lamp shaders so they cannot drift apart. Its C++ twins are
// engine/scene/lighting.cpp (the model) and engine/rendering/shader_interface.h (the blocks, with static_asserts).
// All positions are relative to the camera (the eye is at the origin), computed in double on the
// CPU, so a scene far from the world origin shades like the same scene at the origin.

// A point light: camera-relative position and colour.
struct Light {
    vec3 position;
    vec3 color;
};

// A material: the object colour and the reflection model's strengths and exponent.
struct Material {
    vec3 color;
    float ka;
    float kd;
    float ks;
    float shininess;
};

// The arrays' sizes (engine::kMaxLights, engine::kMaxMaterials).
const int kMaxLights = 1;
const int kMaxMaterials = 256;

// Per draw: 128 bytes, the guaranteed minimum of maxPushConstantsSize.
layout(push_constant, std430) uniform DrawConstants {
    mat4 model;          // model space -> camera-relative world space
    mat3 normal_matrix;  // cofactor(model3x3)·sign(det)
    uint material;       // index into frame.materials (a part of an OBJ model has its own)
} draw;

// Per frame: camera, lights and materials.
layout(set = 0, binding = 0, std140) uniform FrameUniforms {
    mat4 view_proj;   // camera-relative world -> clip (the view has no translation)
    vec3 view_pos;    // camera-relative eye, (0,0,0) unless a test moves it
    int light_count;  // lights in use (one today)
    // The world-space light position taken for a view-space one, brought back to camera-relative
    // world space (transpose(view) · world light): the light the view-space-mix mistake lights
    // with (shaders/mistakes.glsl).
    vec3 view_space_light;
    Light lights[kMaxLights];
    Material materials[kMaxMaterials];
} frame;

// Terms a scene leaves out (strength 0) are removed at pipeline creation, not branched on per pixel.
layout(constant_id = 0) const bool kAmbient = true;
layout(constant_id = 1) const bool kDiffuse = true;
layout(constant_id = 2) const bool kSpecular = true;
// Two-sided lighting: back faces are drawn (no culling) and lit with the flipped normal.
layout(constant_id = 3) const bool kTwoSided = false;
// constant_id 4: the classic mistake, if any.
#include "mistakes.glsl"
// The reflection model: Blinn-Phong's n·h instead of Phong's v·r in the specular term.
layout(constant_id = 5) const bool kBlinnPhong = false;
// The highlight in the light's colour alone instead of times the object colour.
layout(constant_id = 6) const bool kSpecularLightTint = false;

// Below this length a direction is undefined (the C++ twin uses the same value).
const float kMinLength = 1e-30;

vec3 safe_normalize(vec3 v, vec3 fallback) {
    float len = length(v);
    return (len > kMinLength && !isinf(len)) ? v / len : fallback;
}

// Two points closer than this fraction of their distance from the camera coincide: float
// positions carry ~1e-7 relative rounding, so the direction of a shorter difference is noise (a
// light placed exactly on a vertex would light it from a random direction). The C++ twin uses the
// same rule.
const float kCoincidentFraction = 1e-5;

// The unit direction from p to q, or `fallback` where the points coincide.
vec3 direction_between(vec3 p, vec3 q, vec3 fallback) {
    vec3 d = q - p;
    float len = length(d);
    float size = max(length(p), length(q));
    return (len > kCoincidentFraction * size) ? safe_normalize(d, fallback) : fallback;
}

// max(x,0)^s without pow of a base <= 0: shininess 0 is a flat lobe; a huge shininess underflows
// to 0 through exp2 of a large negative number instead of overflowing.
float specular_power(float x, float shininess) {
    if (!(x > 0.0)) {
        return 0.0;
    }
    if (shininess == 0.0) {
        return 1.0;
    }
    return exp2(shininess * log2(min(x, 1.0)));
}

// Blinn-Phong's half vector of unit l and v; zero where l = -v (undefined: no highlight).
vec3 halfway_vector(vec3 l, vec3 v) {
    return safe_normalize(l + v, vec3(0.0));
}

// The light and material a draw is lit with, read from the blocks. In the phong_flat variant
// (VKSHADE_FLAT_LIGHTING) the vertex stage reads them and the fragment stage receives them as flat
// varyings (pack_lighting / unpack_lighting): lavapipe (Mesa 22.3) loads each push-constant and
// uniform-block component in a fragment shader with an 8-lane gather and a bounds check per lane,
// a fifth of the cube's Phong frame; a flat input is one broadcast per 4x4 block, but it costs
// setup per triangle, which a heavy mesh pays more for than it saves (docs/bench.md), even when
// declared and unused: hence a variant compiled with the macro, not a specialization constant.
// The values are passed on bit for bit: both variants give the same image.
Light draw_light() {
    vec3 position = kMistake == kMistakeViewSpaceMix ? frame.view_space_light
                                                     : frame.lights[0].position;
    return Light(position, frame.lights[0].color);
}

Material draw_material() {
    return frame.materials[draw.material];
}

// A light, a material and the eye as four vec4s, for flat varyings at four consecutive locations.
const int kLightingVaryings = 4;

vec4[kLightingVaryings] pack_lighting(Light light, Material m, vec3 view_pos) {
    return vec4[kLightingVaryings](vec4(light.position, m.ka), vec4(light.color, m.kd),
                                   vec4(m.color, m.ks), vec4(view_pos, m.shininess));
}

Light unpack_light(vec4 v[kLightingVaryings]) {
    return Light(v[0].xyz, v[1].xyz);
}

Material unpack_material(vec4 v[kLightingVaryings]) {
    return Material(v[2].xyz, v[0].w, v[1].w, v[2].w, v[3].w);
}

vec3 unpack_view_pos(vec4 v[kLightingVaryings]) {
    return v[3].xyz;
}

// The Phong reflection model's terms asked for (ambient + diffuse + specular) at camera-relative
// point p with normal n_in, seen from view_pos, before the object colour. The pipeline asks for
// kAmbient, kDiffuse and kSpecular; the gouraud-specular-only-vertices mistake splits them
// between the stages.
vec3 phong_terms(Material m, Light light, vec3 p, vec3 n_in, vec3 view_pos, bool ambient,
                 bool diffuse, bool specular) {
    vec3 to_eye = view_pos - p;
    // Fallbacks: a zero normal faces the eye; an eye or light on the surface looks or shines
    // along the normal. no-renormalize takes the interpolated normal as it comes.
    vec3 n = kMistake == kMistakeNoRenormalize
                 ? n_in
                 : safe_normalize(n_in, safe_normalize(to_eye, vec3(0.0, 0.0, 1.0)));
    vec3 v = direction_between(p, view_pos, n);
    vec3 l = direction_between(p, light.position, n);

    float n_dot_l = dot(n, l);
    vec3 result = vec3(0.0);
    if (ambient) {
        result += m.ka * light.color;
    }
    if (diffuse) {
        float lit = kMistake == kMistakeUnclampedDiffuse ? n_dot_l : max(n_dot_l, 0.0);
        result += m.kd * lit * light.color;
    }
    if (specular && (n_dot_l > 0.0 || kMistake == kMistakeSpecularBehind)) {
        // Blinn-Phong has no r: reflect-sign is a mistake of the Phong model only.
        vec3 r = kMistake == kMistakeReflectSign ? reflect(l, n) : reflect(-l, n);
        float lobe = kBlinnPhong ? dot(n, halfway_vector(l, v)) : dot(v, r);
        result += m.ks * specular_power(lobe, m.shininess) * light.color;
    }
    return result;
}

// The terms before the object colour tinted as kSpecularLightTint asks: the object colour times
// `lit` (ambient and diffuse, and specular with the object tint) plus `highlight` (the specular
// term alone with the light tint).
vec3 tinted(Material m, vec3 lit, vec3 highlight) {
    return kSpecularLightTint ? lit * m.color + highlight : (lit + highlight) * m.color;
}

// The reflection model (Phong or Blinn-Phong): (ambient + diffuse + specular) · objectColor at
// camera-relative point p with normal n, seen from view_pos (the specular term in the light's
// colour with kSpecularLightTint). Evaluated per vertex by Gouraud shading (gouraud.vert), once
// per triangle by flat shading (gouraud.vert's flat variant) and per fragment by Phong shading
// (phong.frag).
vec3 phong_reflection(Material m, Light light, vec3 p, vec3 n, vec3 view_pos) {
    return tinted(m, phong_terms(m, light, p, n, view_pos, kAmbient, kDiffuse, false),
                  phong_terms(m, light, p, n, view_pos, false, false, kSpecular));
}

vec3 transform_normal(vec3 n) {
    if (kMistake == kMistakeModelMatrixNormals) {
        return mat3(draw.model) * n;
    }
    vec3 t = draw.normal_matrix * n;
    // no-renormalize: the vertex normal is unit, as a rigid model's inverse transpose leaves it;
    // only the interpolated one is left short (phong_terms).
    return kMistake == kMistakeNoRenormalize ? safe_normalize(t, vec3(0.0)) : t;
}
