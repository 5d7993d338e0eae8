// tests/unit/test_reference_renderer.cpp — the CPU reference itself, image comparison and PNG
// output.
//
// The GPU tests trust these three pieces, so they are pinned here against values worked out by
// hand: the reference against engine::shade at known points, the metrics against tiny images
// with known differences, and the PNG writer against stb_image's decoder.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <utility>

#include "engine/core/atomic_file.h"
#include "engine/image/image_compare.h"
#include "engine/image/png.h"
#include "engine/reference/reference_renderer.h"
#include "engine/scene/lighting.h"
#include "engine/scene/mesh.h"
#include "engine/scene/transform.h"

#include "engine/image/stb_warnings_off.h"
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>
#include "engine/image/stb_warnings_on.h"

namespace engine {
namespace {

// The reference stores float: a value computed in double survives to about 6e-8 relative.
constexpr double kFloatTolerance = 1e-6;

size_t pixel_index(const ReferenceImage& image, uint32_t x, uint32_t y) {
    return size_t{y} * image.color.width + x;
}

glm::dvec3 rgb(const ReferenceImage& image, uint32_t x, uint32_t y) {
    return glm::dvec3(image.color.at(x, y));
}

// The pixel whose centre is nearest to where `world` projects.
glm::ivec2 project_to_pixel(const SceneParams& params, const glm::dvec3& world) {
    const double aspect = static_cast<double>(params.width) / static_cast<double>(params.height);
    const glm::dvec4 clip = projection(params.camera, aspect) *
                            camera_relative_view(params.camera) *
                            glm::dvec4(world - params.camera.eye, 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {static_cast<int>(std::lround((ndc.x + 1.0) * 0.5 * params.width - 0.5)),
            static_cast<int>(std::lround((ndc.y + 1.0) * 0.5 * params.height - 0.5))};
}

// An odd size puts the centre pixel's centre exactly on the optical axis.
SceneParams centred_scene() {
    SceneParams params;
    params.width = 201;
    params.height = 151;
    return params;
}

TEST(ReferenceRenderer, DefaultSceneHasCubeInCentreAndBackgroundInCorners) {
    const SceneParams params;
    const ReferenceImage image = render_reference(params, make_cube());
    ASSERT_EQ(image.color.width, 800u);
    ASSERT_EQ(image.color.height, 600u);
    EXPECT_GE(image.patch[pixel_index(image, 400, 300)], 0);
    for (auto [x, y] : {std::pair{0u, 0u}, {799u, 0u}, {0u, 599u}, {799u, 599u}}) {
        EXPECT_EQ(image.patch[pixel_index(image, x, y)], kBackgroundPatch);
        EXPECT_EQ(image.color.at(x, y), glm::vec4(glm::dvec4(params.clear_color, 1.0)));
    }
    EXPECT_EQ(image.color.at(400, 300).a, 1.0f);
}

TEST(ReferenceRenderer, FrontFaceCentreEqualsHandShading) {
    const SceneParams params = centred_scene();
    const ReferenceImage image = render_reference(params, make_cube());
    // The axis ray meets the front face (normal +z) at (0, 0, 0.5), seen from the eye at z = 3.
    const glm::dvec3 expected = phong_reflection(LightingInputs{{0.0, 0.0, 0.5},
                                                                {0.0, 0.0, 1.0},
                                                                params.light.position,
                                                                params.camera.eye,
                                                                params.light.color,
                                                                params.object_color,
                                                                params.material});
    const glm::dvec3 actual = rgb(image, 100, 75);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(actual[c], expected[c], kFloatTolerance) << "channel " << c;
    }
}

TEST(ReferenceRenderer, PhongAndGouraudAgreeOnFlatFaceUnderDistantLight) {
    // A distant light makes n·l the same at every point of a flat face, so both modes are exact.
    // The highlight still depends on the view direction, which varies across the face, so the
    // specular term is switched off.
    SceneParams params = centred_scene();
    params.light.position = {0.3e6, 0.2e6, 1.0e6};
    params.light.draw_lamp = false;
    params.material.specular = 0.0;
    const Mesh cube = make_cube();
    const ReferenceImage phong = render_reference(params, cube);
    params.shading = Shading::kGouraud;
    const ReferenceImage gouraud = render_reference(params, cube);
    const ImageErrorStats stats = compare_images(gouraud.color, phong.color, phong.mask);
    EXPECT_GT(stats.compared, 0u);
    EXPECT_LT(stats.max_abs, 1e-5);
}

TEST(ReferenceRenderer, GouraudLosesHighlightInsideFace) {
    // With the light straight in front of the face centre, Phong puts the highlight there; the
    // face's vertices see no highlight at shininess 32, so Gouraud is darker at the centre.
    SceneParams params = centred_scene();
    params.light.position = {0.0, 0.0, 3.0};
    params.light.draw_lamp = false;
    const Mesh cube = make_cube();
    const ReferenceImage phong = render_reference(params, cube);
    params.shading = Shading::kGouraud;
    const ReferenceImage gouraud = render_reference(params, cube);
    EXPECT_GT(rgb(phong, 100, 75).r, rgb(gouraud, 100, 75).r + 0.1);
}

TEST(ReferenceRenderer, MaskMarksSilhouetteBandOnly) {
    const ReferenceImage image = render_reference(SceneParams{}, make_cube());
    EXPECT_GT(image.masked_fraction(), 0.0);
    EXPECT_LT(image.masked_fraction(), 0.2);
    // Walk the middle row from the left edge to the first cube pixel: it and its left neighbour
    // straddle the silhouette, so both are masked; the image centre and corner are not.
    uint32_t x = 0;
    while (x < 800 && image.patch[pixel_index(image, x, 300)] == kBackgroundPatch) {
        ++x;
    }
    ASSERT_GT(x, 0u);
    ASSERT_LT(x, 400u);
    EXPECT_EQ(image.mask[pixel_index(image, x, 300)], 1);
    EXPECT_EQ(image.mask[pixel_index(image, x - 1, 300)], 1);
    EXPECT_EQ(image.mask[pixel_index(image, x - 2, 300)], 0);
    EXPECT_EQ(image.mask[pixel_index(image, 400, 300)], 0);
    EXPECT_EQ(image.mask[pixel_index(image, 0, 0)], 0);
}

TEST(ReferenceRenderer, LampAppearsWhereLightProjectsInFrontOfCube) {
    SceneParams params;
    params.light.position = {0.2, 0.1, 1.5};  // between the eye and the cube's front face
    const ReferenceImage image = render_reference(params, make_cube());
    const glm::ivec2 p = project_to_pixel(params, params.light.position);
    const auto x = static_cast<uint32_t>(p.x), y = static_cast<uint32_t>(p.y);
    EXPECT_EQ(image.patch[pixel_index(image, x, y)], kLampPatch);
    EXPECT_EQ(rgb(image, x, y), params.light.color);
}

TEST(ReferenceRenderer, LampBehindCubeIsHidden) {
    SceneParams params = centred_scene();
    params.light.position = {0.0, 0.0, -2.0};
    const ReferenceImage image = render_reference(params, make_cube());
    EXPECT_GE(image.patch[pixel_index(image, 100, 75)], 0);
    EXPECT_EQ(std::count(image.patch.begin(), image.patch.end(), kLampPatch), 0);
}

TEST(ReferenceRenderer, MovingLightFollowsTime) {
    SceneParams params;
    params.light.moving = true;
    const double t = 2.0;
    const ReferenceImage moved = render_reference(params, make_cube(), t);
    SceneParams fixed = params;
    fixed.light.moving = false;
    fixed.light.position = light_position_at(params.light, t);
    const ReferenceImage expected = render_reference(fixed, make_cube());
    EXPECT_EQ(compare_images(moved.color, expected.color, {}).max_abs, 0.0);
    // And time matters: the light at t = 2 is not the default position, so the picture changes.
    const ReferenceImage at_rest = render_reference(SceneParams{}, make_cube());
    EXPECT_GT(compare_images(moved.color, at_rest.color, {}).max_abs, 0.01);
}

TEST(ReferenceRenderer, MirroredCubeLooksLikeTheCube) {
    // The cube is symmetric under x → −x, so mirroring it must not change the picture: with the
    // winding flip ignored, every outward face would be culled and the inside would show instead.
    SceneParams params;
    params.light.draw_lamp = false;
    const Mesh cube = make_cube();
    const ReferenceImage plain = render_reference(params, cube);
    params.transform.scale = {-1.0, 1.0, 1.0};
    const ReferenceImage mirrored = render_reference(params, cube);
    EXPECT_GE(mirrored.patch[pixel_index(mirrored, 400, 300)], 0);
    const ImageErrorStats stats = compare_images(mirrored.color, plain.color, plain.mask);
    EXPECT_LT(stats.max_abs, 1e-5);
}

TEST(ReferenceRenderer, RotatedMirroredCubeHasNoSeamHoles) {
    // Pixel centres on the diagonal shared by a face's two triangles must hit one of them: a
    // background pixel surrounded by one face would be a hole (this transform once showed three).
    SceneParams params;
    params.transform.scale = {-1.0, 1.0, 1.0};
    params.transform.rotate_deg = 30.0;
    params.transform.rotate_axis = {1.0, 1.0, 0.0};
    const ReferenceImage image = render_reference(params, make_cube());
    int holes = 0;
    for (uint32_t y = 1; y + 1 < params.height; ++y) {
        for (uint32_t x = 1; x + 1 < params.width; ++x) {
            const int32_t left = image.patch[pixel_index(image, x - 1, y)];
            const bool surrounded = left >= 0 &&
                                    image.patch[pixel_index(image, x + 1, y)] == left &&
                                    image.patch[pixel_index(image, x, y - 1)] == left &&
                                    image.patch[pixel_index(image, x, y + 1)] == left;
            holes += surrounded && image.patch[pixel_index(image, x, y)] != left ? 1 : 0;
        }
    }
    EXPECT_EQ(holes, 0);
}

TEST(ReferenceRenderer, NearAndFarPlanesClip) {
    // The eye 0.05 in front of the front face, nearer than the near plane (0.1): that face is
    // clipped, and the inside of the cube is all back faces, so the centre shows the background.
    SceneParams params = centred_scene();
    params.light.draw_lamp = false;
    params.camera.eye = {0.0, 0.0, 0.55};
    ReferenceImage image = render_reference(params, make_cube());
    EXPECT_EQ(image.patch[pixel_index(image, 100, 75)], kBackgroundPatch);
    // The cube 2.5 away with the far plane at 2: nothing is drawn.
    params.camera.eye = {0.0, 0.0, 3.0};
    params.camera.far_plane = 2.0;
    image = render_reference(params, make_cube());
    EXPECT_EQ(std::count(image.patch.begin(), image.patch.end(), kBackgroundPatch),
              static_cast<std::ptrdiff_t>(image.patch.size()));
}

TEST(ReferenceRenderer, FloorCrossingTheNearPlaneFillsTheLowerHalf) {
    // A 100 × 100 floor under an eye looking at the horizon: its triangles reach behind the eye,
    // so their projected bounding boxes are meaningless and the whole image must be searched.
    SceneParams params = centred_scene();
    params.light.draw_lamp = false;
    params.transform.scale = {100.0, 1.0, 100.0};
    params.camera.eye = {0.0, 1.0, 0.0};
    params.camera.target = {0.0, 1.0, -10.0};
    const ReferenceImage image = render_reference(params, make_plane(1));
    EXPECT_EQ(image.patch[pixel_index(image, 100, 150)], 0);
    EXPECT_EQ(image.patch[pixel_index(image, 0, 100)], 0);
    EXPECT_EQ(image.patch[pixel_index(image, 100, 0)], kBackgroundPatch);
    EXPECT_EQ(image.patch[pixel_index(image, 100, 74)], kBackgroundPatch);
}

TEST(ReferenceRenderer, SphereRenderIsFinite) {
    SceneParams params;
    params.width = 200;
    params.height = 150;
    const Mesh sphere = make_sphere(64, 128);
    for (Shading shading : {Shading::kPhong, Shading::kGouraud}) {
        params.shading = shading;
        const ReferenceImage image = render_reference(params, sphere);
        EXPECT_EQ(count_non_finite(image.color), 0u);
        EXPECT_GE(image.patch[pixel_index(image, 100, 75)], 0);
    }
}

ImageRgba32f solid_image(uint32_t width, uint32_t height, glm::vec4 value) {
    return ImageRgba32f{width, height, std::vector<glm::vec4>(size_t{width} * height, value)};
}

TEST(ImageCompare, IdenticalImagesHaveZeroErrorAndInfinitePsnr) {
    const ImageRgba32f a = solid_image(3, 2, {0.2f, 0.4f, 0.6f, 1.0f});
    const ImageErrorStats stats = compare_images(a, a, {});
    EXPECT_EQ(stats.rmse, 0.0);
    EXPECT_EQ(stats.max_abs, 0.0);
    EXPECT_TRUE(std::isinf(stats.psnr_db));
    EXPECT_EQ(stats.compared, 6u);
    EXPECT_EQ(stats.masked, 0u);
}

TEST(ImageCompare, OneDifferentChannelGivesKnownRmseMaxAndPsnr) {
    const ImageRgba32f expected = solid_image(2, 2, {0.0f, 0.0f, 0.0f, 1.0f});
    ImageRgba32f actual = expected;
    actual.at(1, 0).r = 0.5f;
    actual.at(0, 1).a = 0.0f;  // alpha is not compared
    const ImageErrorStats stats = compare_images(actual, expected, {});
    // One squared difference of 0.25 over 4 pixels × 3 channels.
    const double rmse = std::sqrt(0.25 / 12.0);
    EXPECT_DOUBLE_EQ(stats.rmse, rmse);
    EXPECT_DOUBLE_EQ(stats.psnr_db, 20.0 * std::log10(1.0 / rmse));
    EXPECT_EQ(stats.max_abs, 0.5);
    EXPECT_EQ(stats.p999, 0.5);
    EXPECT_EQ(stats.worst_x, 1);
    EXPECT_EQ(stats.worst_y, 0);
    EXPECT_EQ(stats.frac_over_1lsb, 0.25);
}

TEST(ImageCompare, MaskedPixelsAreSkipped) {
    const ImageRgba32f expected = solid_image(2, 2, {0.0f, 0.0f, 0.0f, 1.0f});
    ImageRgba32f actual = expected;
    actual.at(1, 0).g = 1.0f;
    const std::vector<uint8_t> mask{0, 1, 0, 0};
    const ImageErrorStats stats = compare_images(actual, expected, mask);
    EXPECT_EQ(stats.rmse, 0.0);
    EXPECT_EQ(stats.compared, 3u);
    EXPECT_EQ(stats.masked, 1u);
}

TEST(ImageCompare, NonFiniteValuesAreCountedAndNeverCompareEqual) {
    ImageRgba32f image = solid_image(4, 1, {0.5f, 0.5f, 0.5f, 1.0f});
    image.at(1, 0).g = std::numeric_limits<float>::quiet_NaN();
    image.at(3, 0).a = std::numeric_limits<float>::infinity();
    EXPECT_EQ(count_non_finite(image), 2u);
    const ImageErrorStats stats = compare_images(image, image, {});
    EXPECT_TRUE(std::isinf(stats.max_abs));
    EXPECT_EQ(stats.worst_x, 1);
}

TEST(ImageCompare, ToRgba8ClampsAndRoundsToNearest) {
    ImageRgba32f image = solid_image(5, 1, {0.0f, 0.0f, 0.0f, 1.0f});
    image.at(0, 0) = {0.5f, 1.0f / 255.0f, 0.49f / 255.0f, 1.0f};
    image.at(1, 0) = {-1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f};
    const ImageRgba8 out = to_rgba8(image);
    EXPECT_EQ(out.bytes[0], 128);  // 127.5 rounds up
    EXPECT_EQ(out.bytes[1], 1);
    EXPECT_EQ(out.bytes[2], 0);
    EXPECT_EQ(out.bytes[3], 255);
    EXPECT_EQ(out.bytes[4], 0);
    EXPECT_EQ(out.bytes[5], 255);
    EXPECT_EQ(out.bytes[6], 0);  // NaN is written as black, not as garbage
    EXPECT_EQ(out.bytes[7], 0);
}

TEST(ImageCompare, ToRgba8SrgbEncodesColourButNotAlpha) {
    ImageRgba32f image = solid_image(1, 1, {0.5f, 0.002f, 1.0f, 0.5f});
    const ImageRgba8 out = to_rgba8(image, true);
    EXPECT_EQ(out.bytes[0], 188);  // 1.055·0.5^(1/2.4) − 0.055 = 0.7354 → 187.5
    EXPECT_EQ(out.bytes[1], 7);    // linear segment: 12.92 · 0.002 · 255 = 6.59
    EXPECT_EQ(out.bytes[2], 255);
    EXPECT_EQ(out.bytes[3], 128);
}

TEST(ImageCompare, HeatMapScalesDifferenceAndPaintsMaskBlue) {
    const ImageRgba32f a = solid_image(4, 1, {0.0f, 0.0f, 0.0f, 1.0f});
    ImageRgba32f b = a;
    b.at(1, 0).r = 0.05f;  // half of full scale
    b.at(2, 0).b = 0.1f;   // full scale
    const ImageRgba8 map = difference_heat_map(a, b, {0, 0, 0, 1}, 0.1);
    const auto pixel = [&](size_t i) {
        return std::vector<uint8_t>(map.bytes.begin() + static_cast<std::ptrdiff_t>(4 * i),
                                    map.bytes.begin() + static_cast<std::ptrdiff_t>(4 * i + 4));
    };
    EXPECT_EQ(pixel(0), (std::vector<uint8_t>{0, 0, 0, 255}));
    EXPECT_EQ(pixel(1)[0], 255);
    EXPECT_NEAR(pixel(1)[1], 128, 1);
    EXPECT_EQ(pixel(1)[2], 0);
    EXPECT_EQ(pixel(2), (std::vector<uint8_t>{255, 255, 255, 255}));
    EXPECT_EQ(pixel(3), (std::vector<uint8_t>{0, 0, 255, 255}));
}

ImageRgba8 test_pattern() {
    ImageRgba8 image{7, 5, {}};
    for (uint32_t i = 0; i < 7 * 5 * 4; ++i) {
        image.bytes.push_back(static_cast<uint8_t>((i * 37u + 11u) % 256u));
    }
    return image;
}

ImageRgba8 decode(const std::vector<uint8_t>& png) {
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &width,
                                            &height, &channels, 4);
    if (pixels == nullptr) {
        return {};
    }
    ImageRgba8 out{static_cast<uint32_t>(width), static_cast<uint32_t>(height), {}};
    out.bytes.assign(pixels, pixels + static_cast<ptrdiff_t>(width) * height * 4);
    stbi_image_free(pixels);
    return out;
}

// A fresh, empty folder for one test.
std::filesystem::path scratch_dir(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

TEST(Png, EncodeDecodeRoundTripsAtEveryCompressionLevel) {
    const ImageRgba8 image = test_pattern();
    for (int level : {0, 8, 9}) {
        const ImageRgba8 decoded = decode(encode_png(image, level));
        EXPECT_EQ(decoded.width, image.width) << "level " << level;
        EXPECT_EQ(decoded.height, image.height) << "level " << level;
        EXPECT_EQ(decoded.bytes, image.bytes) << "level " << level;
    }
}

TEST(Png, WritePngWritesDecodableFileWithoutTemporary) {
    const std::filesystem::path dir = scratch_dir("vkshade_png_write");
    const std::filesystem::path path = dir / "image.png";
    ASSERT_TRUE(write_png(path, test_pattern()).has_value());
    ASSERT_TRUE(write_png(path, test_pattern()).has_value());  // replaces an existing file
    std::ifstream in(path, std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    EXPECT_EQ(decode(bytes).bytes, test_pattern().bytes);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
    std::filesystem::remove_all(dir);
}

TEST(Png, WriteIntoMissingFolderFailsNamingThePath) {
    const std::filesystem::path dir = scratch_dir("vkshade_png_missing");
    const std::filesystem::path path = dir / "no_such_folder" / "image.png";
    const Result<void> result = write_file_atomic(path, {1, 2, 3});
    ASSERT_FALSE(result.has_value());
    EXPECT_EQ(result.error().kind, Error::Kind::kIo);
    EXPECT_NE(result.error().message.find(path.string()), std::string::npos)
        << result.error().message;
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 0);
    std::filesystem::remove_all(dir);
}

TEST(Png, FailedRenameRemovesTheTemporary) {
    // The target is a folder: the temporary is written, the rename onto the folder fails, and
    // the temporary must not be left behind.
    const std::filesystem::path dir = scratch_dir("vkshade_png_rename");
    const std::filesystem::path path = dir / "occupied";
    std::filesystem::create_directory(path);
    const Result<void> result = write_file_atomic(path, {1, 2, 3});
    ASSERT_FALSE(result.has_value());
    EXPECT_NE(result.error().message.find(path.string()), std::string::npos);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace engine
