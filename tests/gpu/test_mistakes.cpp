// tests/gpu/test_mistakes.cpp — the classic mistakes (--mistake): each renders on the GPU what the
// CPU reference makes of it, each visibly differs from the correct image, and without a mistake
// the shaders render byte for byte what they rendered before the mistakes existed.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "app/cli/options.h"
#include "engine/image/png.h"
#include "engine/scene/mesh.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/mistake_scenes.h"
#include "tests/support/scene_flags.h"

namespace vkshade_test {
namespace {

class Mistakes : public GpuTest, public ::testing::WithParamInterface<MistakeScene> {};

// The tolerance of the sphere in test_reference_match.cpp (float shaders against the double
// reference, the highlight amplifying v·r's rounding), 1e-4; gamma-twice's sRGB curve multiplies
// an error by up to 12.92 near black, hence its 2e-3.
TEST_P(Mistakes, GpuMatchesTheReferenceAndDiffersFromTheCorrectImage) {
    const MistakeScene& c = GetParam();
    engine::SceneParams params = scene_of(c.flags);
    const engine::SceneParams correct = params;
    params.mistake = *engine::mistake_from_name(c.mistake);

    auto mesh = engine::make_mesh(params.mesh);
    ASSERT_TRUE(mesh.has_value());
    const engine::ImageRgba32f actual = render_float(params);
    const engine::ReferenceImage expected = engine::render_reference(params, *mesh);
    const double tolerance = params.mistake == engine::Mistake::kGammaTwice ? 2e-3 : 1e-4;
    expect_images_near(actual, expected.color, expected.mask, tolerance, c.mistake);

    // Visible: somewhere off by more than 8 levels of 255 from the correct image (the compare
    // tests show the default rule fails each).
    const engine::ImageRgba32f right = render_float(correct);
    expect_images_differ(actual, right, 8.0 / 255.0, c.mistake);
}

INSTANTIATE_TEST_SUITE_P(EachMistake, Mistakes, ::testing::ValuesIn(mistake_scenes()),
                         [](const ::testing::TestParamInfo<MistakeScene>& param_info) {
                             std::string name = param_info.param.mistake;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

// The images tests/gpu/before_mistakes/NAME.png were written by `vkshade --frames 1 --size 64x48`
// with these flags, built from the commit before the mistakes (on lavapipe, Mesa 22.3): the
// correct pipelines (kMistake 0) compile every mistake branch away, so they are byte-identical.
// On another driver, write them again with the same commands from that commit.
struct BeforeCase {
    const char* name;
    std::vector<std::string> flags;
};

void PrintTo(const BeforeCase& c, std::ostream* os) {
    *os << c.name;
}

class BeforeMistakes : public GpuTest, public ::testing::WithParamInterface<BeforeCase> {};

TEST_P(BeforeMistakes, NoMistakeRendersByteForByteWhatTheBuildBeforeRendered) {
    const BeforeCase& c = GetParam();
    std::vector<std::string> flags = c.flags;
    flags.insert(flags.end(), {"--size", "64x48"});
    const engine::SceneParams params = scene_of(flags);
    ASSERT_EQ(params.mistake, engine::Mistake::kNone);

    const std::string path = std::string(VKSHADE_BEFORE_MISTAKES) + "/" + c.name + ".png";
    std::ifstream file(path, std::ios::binary);
    ASSERT_TRUE(file) << path;
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(file), {}};
    auto before = engine::decode_png(bytes, path);
    ASSERT_TRUE(before.has_value()) << before.error().message;
    expect_images_equal(render_8bit(params), before->image);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BeforeMistakes,
    ::testing::Values(
        BeforeCase{"phong_cube", {}}, BeforeCase{"gouraud_cube", {"--shading", "gouraud"}},
        BeforeCase{
            "phong_sphere_lamp",
            {"--mesh", "sphere", "--camera-pos", "1.5,1.8,2.6", "--light-pos", "0.6,0.5,1.5"}},
        // Enough triangles for the Phong shaders without flat lighting inputs.
        BeforeCase{"phong_fine_sphere_srgb",
                   {"--mesh", "sphere", "--sphere-rings", "128", "--sphere-segments", "256",
                    "--srgb", "--no-lamp"}},
        BeforeCase{"gouraud_torus_two_sided",
                   {"--mesh", "torus", "--shading", "gouraud", "--two-sided", "--scale",
                    "1.5,0.7,1", "--rotate", "30:1,1,0"}},
        BeforeCase{"phong_sphere_mirrored_diffuse_only",
                   {"--mesh", "sphere", "--ambient", "0", "--specular", "0", "--scale", "-1,1,1"}}),
    [](const ::testing::TestParamInfo<BeforeCase>& param_info) {
        return std::string(param_info.param.name);
    });

}  // namespace
}  // namespace vkshade_test
