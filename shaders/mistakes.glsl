// shaders/mistakes.glsl — the classic student mistakes `--mistake NAME` draws on purpose.
//
// One specialization constant selects at most one; a correct pipeline (kMistake 0) compiles every
// mistake branch away, so it renders what it rendered before they existed. The values are
// engine::Mistake (engine/scene/mistake.h); the C++ reference (engine/scene/lighting.cpp and
// engine/reference/reference_renderer.cpp) makes the same mistakes.
layout(constant_id = 4) const int kMistake = 0;

const int kMistakeModelMatrixNormals = 1;  // normals through the model matrix
const int kMistakeNoRenormalize = 2;       // interpolated normal not re-normalised (Phong)
const int kMistakeUnclampedDiffuse = 3;    // no max(n·l, 0)
const int kMistakeSpecularBehind = 4;      // specular not gated on n·l > 0
const int kMistakeReflectSign = 5;         // reflect(l, n) instead of reflect(-l, n)
const int kMistakeSpecularAtVertices = 6;  // Phong with the specular term per vertex
const int kMistakeGammaTwice = 7;          // sRGB-encoded here and by the sRGB target
const int kMistakeViewSpaceMix = 8;        // view-space lighting with the world-space light

// The sRGB transfer function of [0, 1] (what an sRGB target applies), for gamma-twice.
vec3 srgb_encode(vec3 linear) {
    vec3 c = clamp(linear, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}
