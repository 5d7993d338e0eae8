// tests/gpu/test_overlays.cpp — the wireframe and normals overlays (docs/overlays.md): lines of
// their own colour drawn over the shaded image exactly where lines are, hidden where the object
// hides them, and nothing created or drawn when they are off (the engine's counters). The
// validation layer watches every render (GpuTest's TearDown fails a test on any message).
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/rendering/offscreen.h"
#include "engine/rendering/overlay_renderer.h"
#include "engine/scene/enum_names.h"
#include "engine/scene/frame_desc.h"
#include "engine/scene/overlay_lines.h"
#include "engine/scene/transform.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

constexpr uint32_t kWidth = 400;
constexpr uint32_t kHeight = 300;

engine::SceneParams scene() {
    engine::SceneParams p;
    p.width = kWidth;
    p.height = kHeight;
    return p;
}

engine::OffscreenRenderer make_renderer(engine::ColorFormat format) {
    auto r = engine::OffscreenRenderer::create(GpuTest::context(), format, kWidth, kHeight, 2);
    EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
    return std::move(*r);
}

/// The float target holds the line colour exactly: the overlay's shader writes it unlit.
bool is_colour(const glm::vec4& c, const glm::vec3& colour) {
    return c.r == colour.r && c.g == colour.g && c.b == colour.b;
}

bool is_clear(const glm::vec4& c) {
    return c.r == 0.1f && c.g == 0.1f && c.b == 0.1f;
}

/// Whether a pixel within `radius` of (x, y) has `colour` (a line is one pixel wide and the
/// rasteriser rounds its position to a pixel).
bool colour_near(const engine::ImageRgba32f& image, int x, int y, const glm::vec3& colour,
                 int radius = 1) {
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            const int px = x + dx, py = y + dy;
            if (px >= 0 && py >= 0 && px < int(image.width) && py < int(image.height) &&
                is_colour(image.at(uint32_t(px), uint32_t(py)), colour)) {
                return true;
            }
        }
    }
    return false;
}

/// The pixel a world-space point of `params`' default frame projects to.
glm::ivec2 project(const engine::SceneParams& params, const glm::dvec3& world) {
    const engine::FrameDesc frame = engine::describe_frame(params, {}, 0, 0.0);
    const glm::dvec4 clip = frame.view_proj() * glm::dvec4(world - frame.eye, 1.0);
    return {int((clip.x / clip.w * 0.5 + 0.5) * params.width),
            int((clip.y / clip.w * 0.5 + 0.5) * params.height)};
}

/// How the overlay image differs from the plain one.
struct Difference {
    size_t changed = 0;           ///< pixels that differ
    size_t not_line_colour = 0;   ///< of those, pixels that are not `colour`
    size_t off_object = 0;        ///< of those, pixels that are background in the plain image
    size_t off_object_apart = 0;  ///< of those, with no object pixel among their 8 neighbours
};

Difference difference(const engine::ImageRgba32f& plain, const engine::ImageRgba32f& overlay,
                      const glm::vec3& colour) {
    Difference d;
    for (uint32_t y = 0; y < plain.height; ++y) {
        for (uint32_t x = 0; x < plain.width; ++x) {
            const glm::vec4 a = plain.at(x, y), b = overlay.at(x, y);
            if (a == b) {
                continue;
            }
            ++d.changed;
            d.not_line_colour += !is_colour(b, colour);
            if (!is_clear(a)) {
                continue;
            }
            ++d.off_object;
            bool beside_object = false;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int px = int(x) + dx, py = int(y) + dy;
                    beside_object =
                        beside_object ||
                        (px >= 0 && py >= 0 && px < int(plain.width) && py < int(plain.height) &&
                         !is_clear(plain.at(uint32_t(px), uint32_t(py))));
                }
            }
            d.off_object_apart += !beside_object;
        }
    }
    return d;
}

class Overlays : public GpuTest {};

TEST_F(Overlays, OffTheyCreateNoPipelineNoBufferAndDrawNothing) {
    engine::OffscreenRenderer r = make_renderer(engine::ColorFormat::kRgba8Unorm);
    ASSERT_TRUE(r.render_rgba8(scene()).has_value());
    const engine::SceneRenderer& s = r.scene();
    EXPECT_EQ(s.overlays().pipelines_created(), 0u);
    EXPECT_EQ(s.overlays().line_uploads(), 0u);
    EXPECT_EQ(s.counters().overlay_draws, 0u);
    EXPECT_EQ(s.pipelines().created().size(), 1u) << "the object's pipeline only";
}

TEST_F(Overlays, OnTheyCreateOneLinePipelineAndDrawEachOverlayOncePerFrame) {
    engine::OffscreenRenderer r = make_renderer(engine::ColorFormat::kRgba8Unorm);
    engine::SceneParams p = scene();
    p.overlays.wireframe = true;
    p.overlays.normals = engine::NormalsOverlay::kFace;
    ASSERT_TRUE(r.render_rgba8(p).has_value());
    ASSERT_TRUE(r.render_rgba8(p, 0.5).has_value());
    const engine::SceneRenderer& s = r.scene();
    EXPECT_EQ(s.overlays().pipelines_created(), 1u) << "one line-list pipeline draws both";
    EXPECT_EQ(s.overlays().line_uploads(), 2u) << "the wireframe's and the normals' lines, once";
    EXPECT_EQ(s.counters().overlay_draws, 2u * s.counters().frames_recorded);
    EXPECT_EQ(s.pipelines().created().size(), 1u) << "no second object pipeline";
}

TEST_F(Overlays, TurnedOnLaterTheyAreBuiltThenAndTurnedOffTheyAreNoLongerDrawn) {
    // The same renderer through off, on, off: each frame equals a fresh renderer's, so a
    // command buffer recorded without the overlay is never submitted for a frame with it.
    engine::OffscreenRenderer r = make_renderer(engine::ColorFormat::kRgba8Unorm);
    engine::SceneParams off = scene();
    engine::SceneParams on = off;
    on.overlays.wireframe = true;
    for (const auto& [params, what] :
         {std::pair{off, "off"}, std::pair{on, "on"}, std::pair{off, "off again"}}) {
        auto frame = r.render_rgba8(params);
        ASSERT_TRUE(frame.has_value()) << frame.error().message;
        engine::OffscreenRenderer fresh = make_renderer(engine::ColorFormat::kRgba8Unorm);
        auto expected = fresh.render_rgba8(params);
        ASSERT_TRUE(expected.has_value()) << expected.error().message;
        expect_images_equal(*frame, *expected, what);
    }
    EXPECT_EQ(r.scene().overlays().line_uploads(), 1u) << "the mesh's wireframe, once";
}

TEST_F(Overlays, TheWireframeChangesOnlyLinePixelsAndOnlyOnTheObjectOrBesideIt) {
    engine::SceneParams p = scene();
    const engine::ImageRgba32f plain = render_float(p);
    p.overlays.wireframe = true;
    const engine::ImageRgba32f wire = render_float(p);
    const Difference d = difference(plain, wire, engine::kWireframeColor);
    EXPECT_GT(d.changed, 4u * 100u) << "the front face's outline alone is 4 x ~120 pixels";
    EXPECT_EQ(d.not_line_colour, 0u) << "every changed pixel is the wireframe's colour";
    // A silhouette edge's line may cover a pixel whose centre the face just misses; no further.
    EXPECT_EQ(d.off_object_apart, 0u) << d.off_object << " off the object";
}

TEST_F(Overlays, TheDefaultCubeShowsItsFrontEdgesAndDiagonalButNotItsHiddenEdges) {
    engine::SceneParams p = scene();
    p.overlays.wireframe = true;
    const engine::ImageRgba32f image = render_float(p);
    const glm::vec3 cyan = engine::kWireframeColor;
    // The eye (0, 0, 3) sees only the front face (z = 0.5): its four edges are drawn ...
    for (const glm::dvec3& mid :
         {glm::dvec3(0.0, 0.5, 0.5), glm::dvec3(0.0, -0.5, 0.5), glm::dvec3(0.5, 0.0, 0.5),
          glm::dvec3(-0.5, 0.0, 0.5), glm::dvec3(0.3, 0.5, 0.5), glm::dvec3(-0.5, -0.2, 0.5)}) {
        const glm::ivec2 px = project(p, mid);
        EXPECT_TRUE(colour_near(image, px.x, px.y, cyan))
            << "edge point " << mid.x << "," << mid.y << "," << mid.z << " at " << px.x << ","
            << px.y;
    }
    // ... and so is its diagonal, the edge its two triangles share.
    int diagonals = 0;
    const std::vector<engine::Vertex> lines = engine::wireframe_lines(engine::make_cube());
    for (size_t i = 0; i + 1 < lines.size(); i += 2) {
        const glm::vec3 a = lines[i].position, b = lines[i + 1].position;
        if (a.z == 0.5f && b.z == 0.5f && a.x != b.x && a.y != b.y) {
            ++diagonals;
            const glm::ivec2 px = project(p, 0.25 * glm::dvec3(a) + 0.75 * glm::dvec3(b));
            EXPECT_TRUE(colour_near(image, px.x, px.y, cyan)) << "the diagonal at " << px.x;
        }
    }
    EXPECT_EQ(diagonals, 1);
    // Off the edges, the face is shaded: a point a quarter in from a corner on the other
    // diagonal, and the edges of the back face and of the sides, hidden behind the front face
    // (the points chosen off the line the front diagonal projects to).
    for (const glm::dvec3& inside : {glm::dvec3(0.25, -0.25, 0.5), glm::dvec3(-0.25, 0.25, 0.5)}) {
        const glm::ivec2 px = project(p, inside);
        EXPECT_FALSE(colour_near(image, px.x, px.y, cyan, 3)) << "the face at " << px.x;
    }
    for (const glm::dvec3& hidden : {glm::dvec3(0.0, 0.5, -0.5), glm::dvec3(0.5, 0.0, -0.5),
                                     glm::dvec3(0.5, -0.5, 0.0), glm::dvec3(-0.5, 0.5, -0.2)}) {
        const glm::ivec2 px = project(p, hidden);
        EXPECT_FALSE(colour_near(image, px.x, px.y, cyan))
            << "hidden edge point " << hidden.x << "," << hidden.y << "," << hidden.z;
    }
}

TEST_F(Overlays, NormalLinesAreTheirColourAndStickOutOfTheCube) {
    engine::SceneParams p = scene();
    const engine::ImageRgba32f plain = render_float(p);
    for (const auto mode : {engine::NormalsOverlay::kVertex, engine::NormalsOverlay::kFace}) {
        const std::string name = engine::name_of(mode);
        p.overlays.normals = mode;
        const engine::ImageRgba32f normals = render_float(p);
        const Difference d = difference(plain, normals, engine::kNormalsColor);
        EXPECT_GT(d.changed, 10u) << name;
        EXPECT_EQ(d.not_line_colour, 0u) << name << ": every changed pixel is the lines' colour";
        // The side faces' normals (0.1 x the cube's diagonal, 0.17 long) reach past the front
        // face's silhouette into the background.
        EXPECT_GT(d.off_object, 5u) << name;
    }
}

TEST_F(Overlays, NormalLinesFollowTheObjectsTransform) {
    // Turned 40 degrees about Y and stretched along X, the cube shows two faces. Each of their
    // triangles' normal lines leaves its centroid along the transformed normal: three quarters
    // along, the line is in front of the face (nothing hides it) and drawn in its colour. An
    // untransformed normal would put that point elsewhere.
    engine::SceneParams p = scene();
    p.transform.rotate_deg = 40.0;
    p.transform.scale = {1.5, 1.0, 1.0};
    p.overlays.normals = engine::NormalsOverlay::kFace;
    const engine::ImageRgba32f image = render_float(p);
    const engine::Mesh cube = engine::make_cube();
    const glm::dmat4 model = engine::model_matrix(p.transform);
    const glm::dmat3 normals = engine::normal_matrix(model);
    const double length = engine::normal_line_length(glm::dvec3(-0.5), glm::dvec3(0.5), model);
    const std::vector<engine::Vertex> lines = engine::normal_lines(cube, p.overlays.normals);
    int checked = 0;
    for (size_t i = 0; i + 1 < lines.size(); i += 2) {
        const glm::dvec3 c(model * glm::dvec4(glm::dvec3(lines[i].position), 1.0));
        const glm::dvec3 n = glm::normalize(normals * glm::dvec3(lines[i].normal));
        if (glm::dot(n, p.camera.eye - c) <= 0.0) {
            continue;  // a face turned away: its line starts behind the front faces
        }
        ++checked;
        const glm::ivec2 px = project(p, c + 0.75 * length * n);
        EXPECT_TRUE(colour_near(image, px.x, px.y, engine::kNormalsColor))
            << "triangle " << i / 2 << " at " << px.x << "," << px.y;
    }
    EXPECT_EQ(checked, 4) << "two faces, two triangles each";
}

}  // namespace
}  // namespace vkshade_test
