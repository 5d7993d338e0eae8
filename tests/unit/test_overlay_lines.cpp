// tests/unit/test_overlay_lines.cpp — the overlays' line lists built on the CPU
// (engine/scene/overlay_lines.h): the cube's wireframe is its 12 edges and 6 face diagonals, each
// once; a normal line per vertex or per triangle; the normal lines' length from the object's size.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

#include "engine/scene/mesh.h"
#include "engine/scene/overlay_lines.h"

namespace {

using engine::NormalsOverlay;
using engine::Vertex;

TEST(OverlayLines, TheCubesWireframeIsItsTwelveEdgesAndSixDiagonalsEachOnce) {
    const std::vector<Vertex> lines = engine::wireframe_lines(engine::make_cube());
    ASSERT_EQ(lines.size(), 2u * 18u);
    int edges = 0, diagonals = 0;
    for (size_t i = 0; i < lines.size(); i += 2) {
        const double length = glm::length(lines[i + 1].position - lines[i].position);
        edges += std::abs(length - 1.0) < 1e-6;
        diagonals += std::abs(length - std::sqrt(2.0)) < 1e-6;
        EXPECT_EQ(lines[i].normal, glm::vec3(0.0f));
    }
    EXPECT_EQ(edges, 12);
    EXPECT_EQ(diagonals, 6);
}

TEST(OverlayLines, ASmoothMeshSharesEachEdgeBetweenItsTwoTriangles) {
    // A closed mesh of T triangles has 3T/2 edges (Euler: every edge borders two triangles).
    const engine::Mesh sphere = engine::make_sphere(8, 12);
    const std::vector<Vertex> lines = engine::wireframe_lines(sphere);
    EXPECT_EQ(lines.size() / 2, 3 * sphere.triangle_count() / 2);
}

TEST(OverlayLines, VertexNormalsAreOneLinePerVertexAtItsPositionWithItsNormal) {
    const engine::Mesh cube = engine::make_cube();
    const std::vector<Vertex> lines = engine::normal_lines(cube, NormalsOverlay::kVertex);
    ASSERT_EQ(lines.size(), 2 * cube.vertices.size());
    for (size_t i = 0; i < cube.vertices.size(); ++i) {
        for (const Vertex& end : {lines[2 * i], lines[2 * i + 1]}) {
            EXPECT_EQ(end.position, cube.vertices[i].position);
            EXPECT_EQ(end.normal, cube.vertices[i].normal);
        }
    }
    EXPECT_TRUE(engine::normal_lines(cube, NormalsOverlay::kNone).empty());
}

TEST(OverlayLines, FaceNormalsStartAtEachTrianglesCentroidAlongItsUnitNormal) {
    const engine::Mesh cube = engine::make_cube();
    const std::vector<Vertex> lines = engine::normal_lines(cube, NormalsOverlay::kFace);
    ASSERT_EQ(lines.size(), 2 * cube.triangle_count());
    for (size_t t = 0; t < cube.triangle_count(); ++t) {
        const Vertex& a = cube.vertices[cube.indices[3 * t]];
        const Vertex& b = cube.vertices[cube.indices[3 * t + 1]];
        const Vertex& c = cube.vertices[cube.indices[3 * t + 2]];
        const glm::vec3 centroid = (a.position + b.position + c.position) / 3.0f;
        EXPECT_LT(glm::length(lines[2 * t].position - centroid), 1e-6f) << t;
        // The cube's flat vertex normals are its face normals: the cross product agrees.
        EXPECT_LT(glm::length(lines[2 * t].normal - a.normal), 1e-6f) << t;
        EXPECT_EQ(lines[2 * t + 1].position, lines[2 * t].position);
    }
}

TEST(OverlayLines, AZeroAreaTriangleHasAZeroNormalNotANan) {
    engine::Mesh m;
    m.vertices = {{{0, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}}, {{2, 0, 0}, {0, 0, 1}}};
    m.indices = {0, 1, 2};
    const std::vector<Vertex> lines = engine::normal_lines(m, NormalsOverlay::kFace);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0].normal, glm::vec3(0.0f));
}

TEST(OverlayLines, TheNormalsAreATenthOfTheTransformedObjectsDiagonal) {
    const glm::dvec3 lo(-0.5), hi(0.5);
    EXPECT_DOUBLE_EQ(engine::normal_line_length(lo, hi, glm::dmat4(1.0)), 0.1 * std::sqrt(3.0));
    // Stretched along X: the box is 2 x 1 x 1; moved: the length does not change.
    const glm::dmat4 stretched =
        glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(5.0, 0.0, 0.0)), {2.0, 1.0, 1.0});
    EXPECT_DOUBLE_EQ(engine::normal_line_length(lo, hi, stretched), 0.1 * std::sqrt(6.0));
}

}  // namespace
