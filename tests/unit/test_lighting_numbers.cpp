// tests/unit/test_lighting_numbers.cpp — the C++ lighting function against numbers computed by hand
// (issue 13.6), not against itself: each case's geometry is chosen so that l, v and r are simple,
// and the expected colour is written out from the formula in DESIGN.md.
//
// colour = (ka + kd·max(n·l, 0) + ks·max(v·r, 0)^s) · lightColor · objectColor, no specular where
// n·l <= 0. Everywhere below: ka 0.1, kd 1, ks 0.5, white light, object (1, 0.5, 0.31), the
// surface point at the origin with normal +Z.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/scene/lighting.h"

namespace {

const glm::dvec3 kObject{1.0, 0.5, 0.31};

glm::dvec3 shade(const glm::dvec3& light, const glm::dvec3& eye, double shininess,
                 const glm::dvec3& normal = {0.0, 0.0, 1.0}) {
    return engine::phong_reflection({{0.0, 0.0, 0.0},
                                     normal,
                                     light,
                                     eye,
                                     {1.0, 1.0, 1.0},
                                     kObject,
                                     engine::Material{0.1, 1.0, 0.5, shininess}});
}

void expect_colour(const glm::dvec3& got, double brightness) {
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(got[c], brightness * kObject[c], 1e-12) << "channel " << c;
    }
}

TEST(LightingNumbers, LightAt45DegreesEyeOnTheNormal) {
    // l = (1, 0, 1)/√2, so n·l = 1/√2; v = (0, 0, 1); r = reflect(−l, n) = (−1, 0, 1)/√2, so
    // v·r = 1/√2 and (v·r)² = 1/2: 0.1 + 0.70710678118654752 + 0.5 · 0.5.
    expect_colour(shade({1.0, 0.0, 1.0}, {0.0, 0.0, 2.0}, 2.0), 1.0571067811865475);
    // Shininess 32: (1/√2)^32 = 2^-16, so the specular term is 0.5 · 2^-16 = 7.62939453125e-6.
    expect_colour(shade({1.0, 0.0, 1.0}, {0.0, 0.0, 2.0}, 32.0), 0.80711441058107877);
}

TEST(LightingNumbers, EyeOnTheMirrorDirectionGetsTheWholeSpecularStrength) {
    // v = r = (−1, 0, 1)/√2: v·r = 1, so any shininess gives ks: 0.1 + 1/√2 + 0.5.
    for (const double s : {1.0, 32.0, 1e6}) {
        expect_colour(shade({1.0, 0.0, 1.0}, {-3.0, 0.0, 3.0}, s), 1.3071067811865475);
    }
    // Shininess 0 is a flat lobe: 1 wherever v·r > 0, here with v·r = 1/√2.
    expect_colour(shade({1.0, 0.0, 1.0}, {0.0, 0.0, 2.0}, 0.0), 1.3071067811865475);
}

TEST(LightingNumbers, LightBehindTheSurfaceLeavesAmbientOnly) {
    // n·l = −1/√2: no diffuse, and no specular although v·r = 1/√2 > 0 (the cut-off).
    expect_colour(shade({1.0, 0.0, -1.0}, {0.0, 0.0, 2.0}, 1.0), 0.1);
}

TEST(LightingNumbers, GrazingLightKeepsItsSpecularUntilItCrossesThePlane) {
    // The light almost in the plane: l = (10, 0, 0.01)/√100.0001, n·l = 9.99999500000375e-4.
    // The eye at (−2, 0, 2): v = (−1, 0, 1)/√2, r = (−10, 0, 0.01)/√100.0001, so
    // v·r = 10.01 / (√2 · √100.0001) = 0.70781353406105540; shininess 1.
    expect_colour(shade({10.0, 0.0, 0.01}, {-2.0, 0.0, 2.0}, 1.0), 0.45490676653052810);
    // A hundredth below the plane: n·l < 0, so diffuse and specular both vanish — the specular
    // term drops from 0.354 to 0 at n·l = 0, by design (no highlight through the unlit side).
    expect_colour(shade({10.0, 0.0, -0.01}, {-2.0, 0.0, 2.0}, 1.0), 0.1);
}

TEST(LightingNumbers, AnUnnormalisedNormalShadesLikeItsDirection) {
    // The normal is re-normalised: (0, 0, 7) is +Z.
    expect_colour(shade({1.0, 0.0, 1.0}, {0.0, 0.0, 2.0}, 2.0, {0.0, 0.0, 7.0}),
                  1.0571067811865475);
}

}  // namespace
