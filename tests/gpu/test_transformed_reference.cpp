// tests/gpu/test_transformed_reference.cpp — a rotated, non-uniformly scaled, mirrored smooth mesh
// on the GPU equals the C++ reference, and a transposed normal matrix would not (issue 13.6).
//
// Every other GPU-vs-reference case has a diagonal model matrix, for which M, Mᵀ, M⁻ᵀ and the
// cofactor agree up to scale: a transposed model or normal matrix would pass them. Here the model
// is T·R·S with a rotation about (1, 2, 3) and the scale (1.4, −0.7, 0.9) (det < 0: a mirror).
// The negative control renders the same mesh with the transposed normal matrix baked into its
// vertex normals (the GPU's own matrix then being the identity) and shows that the comparison
// rejects it by a wide margin; the same route with the right matrix passes, so the route itself
// is not what differs.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <memory>
#include <utility>

#include "app/report/report_extreme.h"
#include "engine/rendering/draw_constants.h"
#include "engine/scene/mesh.h"
#include "engine/scene/transform.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::Shading;

// Float shading against double: 5.1e-6 measured (Phong and Gouraud, lavapipe), allowed 4 times
// that. A transposed normal matrix is off by 0.66-0.70.
constexpr double kTolerance = 2e-5;

engine::SceneParams transformed_scene(Shading shading) {
    engine::SceneParams p;
    p.shading = shading;
    p.mesh.kind = engine::MeshKind::kSphere;
    p.mesh.sphere_rings = 16;
    p.mesh.sphere_segments = 32;
    p.transform.translate = {0.1, -0.05, 0.2};
    p.transform.rotate_deg = 35.0;
    p.transform.rotate_axis = {1.0, 2.0, 3.0};
    p.transform.scale = {1.4, -0.7, 0.9};
    p.camera.eye = {1.5, 1.8, 2.6};
    p.light.position = {0.6, 0.5, 1.5};
    p.light.draw_lamp = false;
    p.width = 400;
    p.height = 300;
    return p;
}

/// `mesh` with the model matrix applied to its positions and `normal_matrix` to its normals, for
/// a scene whose own transform is the identity. A mirror reverses the triangles' winding, which
/// the renderer answers with its clockwise pipeline; baked in, the triangles are re-wound instead.
engine::Mesh baked(const engine::Mesh& mesh, const glm::dmat4& model,
                   const glm::dmat3& normal_matrix) {
    engine::Mesh out = mesh;
    for (engine::Vertex& v : out.vertices) {
        v.position = glm::vec3(glm::dvec3(model * glm::dvec4(glm::dvec3(v.position), 1.0)));
        // Not normalised: the GPU interpolates the transformed normal as it is and normalises per
        // fragment, and under a non-uniform scale normalising first would weight it otherwise.
        v.normal = glm::vec3(normal_matrix * glm::dvec3(v.normal));
    }
    if (glm::determinant(glm::dmat3(model)) < 0.0) {
        for (size_t t = 0; t + 2 < out.indices.size(); t += 3) {
            std::swap(out.indices[t + 1], out.indices[t + 2]);
        }
    }
    return out;
}

class TransformedReference : public GpuTest, public ::testing::WithParamInterface<Shading> {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        params_ = transformed_scene(GetParam());
        auto mesh = engine::make_mesh(params_.mesh);
        ASSERT_TRUE(mesh.has_value());
        mesh_ = std::move(*mesh);
        expected_ = engine::render_reference(params_, mesh_);
        frame_ = engine::describe_frame(params_, mesh_, 0.0);
    }

    /// The GPU image of the mesh with `normal_matrix` baked in and an identity transform.
    engine::ImageRgba32f render_baked(const glm::dmat3& normal_matrix) {
        engine::SceneParams identity = params_;
        identity.transform = {};
        auto image = app::render_mesh(context(), identity,
                                      baked(mesh_, frame_.draws.front().model, normal_matrix));
        EXPECT_TRUE(image.has_value()) << (image ? "" : image.error().message);
        return image ? std::move(*image) : engine::ImageRgba32f{};
    }

    engine::SceneParams params_;
    engine::Mesh mesh_;
    engine::ReferenceImage expected_;
    engine::FrameDesc frame_;
};

TEST_P(TransformedReference, TheSceneIsReallyRotatedScaledAndMirrored) {
    const glm::dmat3 m(frame_.draws.front().model);
    EXPECT_LT(glm::determinant(m), 0.0) << "a mirror";
    EXPECT_GT(glm::length(m[0] - glm::dvec3(m[0][0], 0, 0)), 0.1) << "not diagonal";
    const glm::dmat3 n = frame_.draws.front().normal_matrix;
    EXPECT_GT(glm::length(glm::dvec3(n[0][1] - n[1][0], n[0][2] - n[2][0], n[1][2] - n[2][1])), 0.1)
        << "the normal matrix is not symmetric, so its transpose is another matrix";
    EXPECT_LT(expected_.masked_fraction(), 0.05);
    EXPECT_GT(expected_.masked_fraction(), 0.0) << "the sphere is in view";
}

TEST_P(TransformedReference, TheGpuImageMatchesTheReference) {
    const engine::ImageRgba32f actual = render_float(params_);
    expect_images_near(actual, expected_.color, expected_.mask, kTolerance, "transformed sphere");
}

TEST_P(TransformedReference, ATransposedNormalMatrixFailsTheSameComparison) {
    // The route itself is faithful: the right matrix, baked, passes ...
    const engine::ImageRgba32f right = render_baked(frame_.draws.front().normal_matrix);
    expect_images_near(right, expected_.color, expected_.mask, kTolerance, "baked, right matrix");
    // ... and the transposed one fails by far more than the tolerance.
    const engine::ImageRgba32f wrong =
        render_baked(glm::transpose(frame_.draws.front().normal_matrix));
    const engine::ImageErrorStats stats =
        engine::compare_images(wrong, expected_.color, expected_.mask);
    std::printf("[ transposed normal matrix ] max |diff| %.3f\n", stats.max_abs);
    EXPECT_GT(stats.max_abs, 100 * kTolerance) << "a transposed normal matrix would pass";
}

INSTANTIATE_TEST_SUITE_P(Shading, TransformedReference,
                         ::testing::Values(Shading::kPhong, Shading::kGouraud),
                         [](const ::testing::TestParamInfo<Shading>& param_info) {
                             return std::string(engine::to_string(param_info.param));
                         });

}  // namespace
}  // namespace vkshade_test
