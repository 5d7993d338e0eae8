// tests/unit/test_normal_matrix.cpp — model, normal (cofactor), camera-relative view and
// projection.
#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/scene/transform.h"

namespace engine {
namespace {

double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

bool all_finite(const glm::dmat3& m) {
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

/// The largest entry difference between two matrices, relative to the larger's biggest entry.
template <typename Mat>
double relative_difference(const Mat& a, const Mat& b) {
    double diff = 0.0;
    double scale = 0.0;
    for (int c = 0; c < a.length(); ++c) {
        for (int r = 0; r < a[0].length(); ++r) {
            diff = std::max(diff, std::abs(a[c][r] - b[c][r]));
            scale = std::max({scale, std::abs(a[c][r]), std::abs(b[c][r])});
        }
    }
    return scale == 0.0 ? diff : diff / scale;
}

glm::dmat4 scale_matrix(const glm::dvec3& s) {
    return glm::scale(glm::dmat4(1.0), s);
}

const std::vector<glm::dvec3> kNormals{{1, 0, 0},    {0, 1, 0},         {0, 0, 1},  {1, 1, 1},
                                       {-1, 2, 0.5}, {0.3, -0.7, -0.2}, {0, -1, 0}, {-1, -1, 1}};

// ---------------------------------------------------------------------------------------------
// cofactor / normal_matrix

TEST(Cofactor, MatchesTheDefinitionByMinors) {
    const glm::dmat3 m(2.0, -1.0, 0.5, 3.0, 4.0, -2.0, 0.25, 1.5, -3.0);
    const glm::dmat3 cof = cofactor(m);
    for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) {
            // The minor of m[j][i]: drop column j and row i.
            double minor_entries[4];
            int n = 0;
            for (int c = 0; c < 3; ++c) {
                for (int r = 0; r < 3; ++r) {
                    if (c != j && r != i) {
                        minor_entries[n++] = m[c][r];
                    }
                }
            }
            const double minor =
                minor_entries[0] * minor_entries[3] - minor_entries[1] * minor_entries[2];
            const double sign = (i + j) % 2 == 0 ? 1.0 : -1.0;
            EXPECT_NEAR(cof[j][i], sign * minor, 1e-12) << "column " << j << " row " << i;
        }
    }
    EXPECT_LT(relative_difference(cof, glm::determinant(m) * glm::transpose(glm::inverse(m))),
              1e-12);
}

TEST(NormalMatrix, IdentityGivesIdentity) {
    EXPECT_EQ(normal_matrix(glm::dmat4(1.0)), glm::dmat3(1.0));
}

TEST(NormalMatrix, IgnoresTranslation) {
    const glm::dmat4 moved = glm::translate(glm::dmat4(1.0), glm::dvec3(1e6, -3.0, 2.0));
    EXPECT_EQ(normal_matrix(moved), glm::dmat3(1.0));
}

TEST(NormalMatrix, UniformScaleIsParallelToIdentity) {
    const glm::dmat3 n = normal_matrix(scale_matrix(glm::dvec3(3.0)));
    EXPECT_LT(relative_difference(n, glm::dmat3(9.0)), 1e-15) << "cof(3I) = 9I";
    for (const glm::dvec3& normal : kNormals) {
        EXPECT_LT(angle_between(n * normal, normal), 1e-12);
    }
}

TEST(NormalMatrix, NonUniformScaleKeepsNormalsPerpendicularToTransformedTangents) {
    const glm::dmat4 model =
        glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(1.0, 2.0, 3.0)) *
        scale_matrix(glm::dvec3(4.0, 0.25, 2.0));
    const glm::dmat3 m(model);
    const glm::dmat3 n = normal_matrix(model);
    // A tilted plane: normal (1,1,1) and two tangents in the plane.
    const glm::dvec3 normal(1.0, 1.0, 1.0);
    const glm::dvec3 t1(1.0, -1.0, 0.0);
    const glm::dvec3 t2(0.0, 1.0, -1.0);
    const glm::dvec3 world_normal = glm::normalize(n * normal);
    EXPECT_NEAR(glm::dot(world_normal, glm::normalize(m * t1)), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(world_normal, glm::normalize(m * t2)), 0.0, 1e-12);
    // The naive model matrix would tilt the normal off the surface: the check above can fail.
    EXPECT_GT(std::abs(glm::dot(glm::normalize(m * normal), glm::normalize(m * t1))), 0.1);
}

TEST(NormalMatrix, RotationEqualsTheRotation) {
    const glm::dmat4 rotation =
        glm::rotate(glm::dmat4(1.0), glm::radians(37.0), glm::normalize(glm::dvec3(1, 2, 3)));
    EXPECT_LT(relative_difference(normal_matrix(rotation), glm::dmat3(rotation)), 1e-14);
}

TEST(NormalMatrix, MirrorKeepsOutwardNormalsOutward) {
    for (const glm::dvec3& mirror : {glm::dvec3(-1, 1, 1), glm::dvec3(-2, 0.5, 1),
                                     glm::dvec3(-1, -1, -1), glm::dvec3(1, -3, 1)}) {
        Transform transform;
        transform.translate = {5.0, -2.0, 1.0};
        transform.rotate_deg = 20.0;
        transform.rotate_axis = {0.0, 1.0, 1.0};
        transform.scale = mirror;
        const glm::dmat4 model = model_matrix(transform);
        ASSERT_LT(glm::determinant(glm::dmat3(model)), 0.0);
        const glm::dmat3 n = normal_matrix(model);
        const glm::dvec3 centre(model * glm::dvec4(0, 0, 0, 1));
        for (const glm::dvec3& direction : kNormals) {
            // On a unit sphere centred at the origin the outward normal is the position itself.
            const glm::dvec3 p = glm::normalize(direction);
            const glm::dvec3 world_p(model * glm::dvec4(p, 1.0));
            EXPECT_GT(glm::dot(n * p, world_p - centre), 0.0) << "normal turned inward";
            // The bare cofactor points inward for a mirror: that is what the sign fixes.
            EXPECT_LT(glm::dot(cofactor(glm::dmat3(model)) * p, world_p - centre), 0.0);
        }
    }
}

TEST(NormalMatrix, SingularScaleIsFiniteAndKeepsTheFlattenedAxisNormal) {
    // (A flattened mirror such as scale(−1, 1, 0) has no outside; only orientation-keeping
    // flattenings are pinned here.)
    for (const glm::dvec3& flat : {glm::dvec3(1, 0, 1), glm::dvec3(0, 2, 3), glm::dvec3(2, 3, 0)}) {
        const glm::dmat3 n = normal_matrix(scale_matrix(flat));
        ASSERT_TRUE(all_finite(n));
        for (int axis = 0; axis < 3; ++axis) {
            if (flat[axis] != 0.0) {
                continue;
            }
            glm::dvec3 normal(0.0);
            normal[axis] = 1.0;
            const glm::dvec3 mapped = n * normal;
            // det = 0 counts as positive, so the flattened face keeps its direction.
            EXPECT_GT(mapped[axis], 0.0) << "axis " << axis;
            EXPECT_LT(angle_between(mapped, normal), 1e-15);
        }
    }
    // Sign of zero is +1: the result is the cofactor itself.
    const glm::dmat4 flattened = scale_matrix(glm::dvec3(-1, 0, 1));
    EXPECT_EQ(normal_matrix(flattened), cofactor(glm::dmat3(flattened)));
}

TEST(NormalMatrix, ExtremeUniformScalesStayFiniteAndParallel) {
    for (double s : {1e-6, 1e6, 1e-120, 1e120, 1e-300, 1e300}) {
        for (double sign : {1.0, -1.0}) {
            const glm::dmat4 model =
                glm::rotate(glm::dmat4(1.0), glm::radians(50.0), glm::dvec3(0, 1, 0)) *
                scale_matrix(glm::dvec3(sign * s));
            const glm::dmat3 n = normal_matrix(model);
            ASSERT_TRUE(all_finite(n)) << "scale " << sign * s;
            const glm::dmat3 rotation(model * scale_matrix(glm::dvec3(1.0 / (sign * s))));
            for (const glm::dvec3& normal : kNormals) {
                const glm::dvec3 mapped = n * normal;
                ASSERT_GT(glm::length(mapped), 0.0) << "scale " << sign * s << " underflowed";
                // A negative uniform scale is a point reflection: the surface point with model
                // normal n lands on the far side, where the outward normal is −R·n.
                EXPECT_LT(angle_between(mapped, sign * (rotation * normal)), 1e-12)
                    << "scale " << sign * s;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// model_matrix

TEST(ModelMatrix, TinyAndHugeRotationAxesRotateLikeTheUnitAxis) {
    // Only the axis's direction matters (issue 13.1): 1e-320 squares to 0 and 1e200 to infinity,
    // which made glm::rotate's normalisation NaN.
    Transform unit;
    unit.rotate_deg = 30.0;
    unit.rotate_axis = {0.0, 1.0, 0.0};
    const glm::dmat4 expected = model_matrix(unit);
    for (const double k : {1e-320, 1e-300, 1e200, 1.7e308}) {
        Transform t = unit;
        t.rotate_axis = {0.0, k, 0.0};
        EXPECT_LT(relative_difference(model_matrix(t), expected), 1e-15) << k;
    }
}

TEST(CameraRelativeView, ATinyOrHugeUpOrViewDirectionGivesTheSameFrame) {
    Camera camera;
    const glm::dmat4 expected = camera_relative_view(camera);
    for (const double k : {1e-320, 1e-200, 1e300}) {
        Camera c = camera;
        c.up = {0.0, k, 0.0};
        EXPECT_LT(relative_difference(camera_relative_view(c), expected), 1e-15) << k;
    }
    Camera close = camera;
    close.eye = {0.0, 0.0, 1e-300};
    close.target = {0.0, 0.0, 0.0};
    EXPECT_LT(relative_difference(camera_relative_view(close), expected), 1e-15);
}

// The default test preset keeps asserts on (issue 13.6): a programmer mistake the engine asserts
// against fails loudly in the tests instead of rendering garbage. This one reaches an assert in
// library code (engine/scene/transform.cpp), so it shows the libraries are built with them too.
TEST(EngineAsserts, AreOnInTheTestedBuild) {
    Camera camera;
    camera.target = camera.eye;  // validate() refuses this; calling past it is a programmer error
    EXPECT_DEATH((void)camera_relative_view(camera), "camera target equals eye");
}

TEST(ModelMatrix, ComposesAsTranslateRotateScale) {
    Transform transform;
    transform.translate = {1.0, -2.0, 3.5};
    transform.rotate_deg = 75.0;
    transform.rotate_axis = {1.0, 2.0, -0.5};
    transform.scale = {2.0, 0.5, -1.5};
    const glm::dmat4 expected =
        glm::translate(glm::dmat4(1.0), transform.translate) *
        glm::rotate(glm::dmat4(1.0), glm::radians(75.0), transform.rotate_axis) *
        glm::scale(glm::dmat4(1.0), transform.scale);
    const glm::dmat4 model = model_matrix(transform);
    EXPECT_LT(relative_difference(model, expected), 1e-14);
    // Scale first, then rotate, then translate.
    const glm::dvec3 p(0.3, -0.4, 0.8);
    const glm::dvec3 by_hand =
        transform.translate +
        glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(75.0), transform.rotate_axis)) *
            (transform.scale * p);
    EXPECT_LT(glm::length(glm::dvec3(model * glm::dvec4(p, 1.0)) - by_hand), 1e-14);
}

TEST(ModelMatrix, DefaultTransformIsIdentity) {
    EXPECT_EQ(model_matrix(Transform{}), glm::dmat4(1.0));
}

TEST(ModelMatrix, ZeroAxisIsNoRotationNotNaN) {
    Transform transform;
    transform.rotate_deg = 30.0;
    transform.rotate_axis = {0.0, 0.0, 0.0};
    transform.translate = {1.0, 2.0, 3.0};
    transform.scale = {2.0, 2.0, 2.0};
    const glm::dmat4 expected =
        glm::translate(glm::dmat4(1.0), transform.translate) * scale_matrix(transform.scale);
    EXPECT_EQ(model_matrix(transform), expected);
}

// ---------------------------------------------------------------------------------------------
// camera_relative_view / projection

glm::dvec3 to_ndc(const Camera& camera, double aspect, const glm::dvec3& world) {
    const glm::dvec4 clip = projection(camera, aspect) * camera_relative_view(camera) *
                            glm::dvec4(world - camera.eye, 1.0);
    return glm::dvec3(clip) / clip.w;
}

TEST(CameraRelativeView, HasNoTranslationAndMatchesLookAt) {
    for (const glm::dvec3& eye : {glm::dvec3(0, 0, 3), glm::dvec3(1e6, 2e6, -3e6)}) {
        Camera camera;
        camera.eye = eye;
        camera.target = eye + glm::dvec3(0.5, -0.2, -1.0);
        const glm::dmat4 view = camera_relative_view(camera);
        EXPECT_EQ(view * glm::dvec4(0, 0, 0, 1), glm::dvec4(0, 0, 0, 1)) << "the eye is the origin";
        // Same rotation as the absolute lookAt, so relative positions land where they would.
        const glm::dmat4 absolute = glm::lookAt(camera.eye, camera.target, camera.up);
        EXPECT_LT(relative_difference(glm::dmat3(view), glm::dmat3(absolute)), 1e-12);
        // The camera looks down −Z in view space.
        const glm::dvec4 ahead = view * glm::dvec4(camera.target - camera.eye, 1.0);
        EXPECT_LT(ahead.z, 0.0);
        EXPECT_NEAR(ahead.x, 0.0, 1e-12);
        EXPECT_NEAR(ahead.y, 0.0, 1e-12);
    }
}

TEST(Projection, WorldUpLandsAtTheTopOfTheVulkanImage) {
    const Camera camera;  // eye (0,0,3) looking at the origin, +Y up
    const double aspect = 800.0 / 600.0;
    // Vulkan NDC y = −1 is the top row of the image: a point above the view centre goes there.
    EXPECT_LT(to_ndc(camera, aspect, {0.0, 0.5, 0.0}).y, 0.0);
    EXPECT_GT(to_ndc(camera, aspect, {0.0, -0.5, 0.0}).y, 0.0);
    EXPECT_GT(to_ndc(camera, aspect, {0.5, 0.0, 0.0}).x, 0.0) << "+X stays on the right";
    EXPECT_NEAR(to_ndc(camera, aspect, {0.0, 0.0, 0.0}).y, 0.0, 1e-15);
    // The edge of the 45° field of view at distance 3 is exactly NDC y = −1.
    const double half_height = 3.0 * std::tan(glm::radians(22.5));
    EXPECT_NEAR(to_ndc(camera, aspect, {0.0, half_height, 0.0}).y, -1.0, 1e-12);
    EXPECT_NEAR(to_ndc(camera, aspect, {half_height * aspect, 0.0, 0.0}).x, 1.0, 1e-12);
}

TEST(Projection, DepthRunsFromZeroAtNearToOneAtFar) {
    const Camera camera;
    const double aspect = 1.0;
    EXPECT_NEAR(to_ndc(camera, aspect, {0.0, 0.0, camera.eye.z - camera.near_plane}).z, 0.0, 1e-12);
    EXPECT_NEAR(to_ndc(camera, aspect, {0.0, 0.0, camera.eye.z - camera.far_plane}).z, 1.0, 1e-12);
    const double middle = to_ndc(camera, aspect, {0.0, 0.0, 0.0}).z;
    EXPECT_GT(middle, 0.0);
    EXPECT_LT(middle, 1.0);
}

}  // namespace
}  // namespace engine
