// tests/compare/test_compare_diagnose.cpp — `vkshade compare --diagnose`: for an image made with
// one parameter slip (the CPU reference of the slipped scene), the diagnosis names that slip; for
// an image no slip explains, it says so; on a match it does nothing.
#include "app/compare/compare_diagnose.h"
#include "tests/compare/compare_run.h"
#include "tests/support/mistake_scenes.h"

namespace vkshade_test {
namespace {

const std::vector<std::string> kSize{"--size", "400x300"};
const std::vector<std::string> kDiagnose{"--diagnose"};

std::vector<std::string> ids(const std::vector<app::Slip>& slips) {
    std::vector<std::string> out;
    for (const app::Slip& s : slips) {
        out.push_back(s.id);
    }
    return out;
}

bool has(const std::vector<std::string>& list, const std::string& id) {
    return std::find(list.begin(), list.end(), id) != list.end();
}

TEST(CompareDiagnose, OnlySlipsThatChangeTheSceneAreTried) {
    const std::vector<std::string> all = ids(app::parameter_slips(scene_of({})));
    EXPECT_EQ(all.size(), 14u + 8u) << "14 parameter slips and the 8 classic mistakes";
    EXPECT_TRUE(has(all, "gouraud-for-phong"));
    EXPECT_FALSE(has(all, "phong-for-gouraud"));
    EXPECT_FALSE(has(all, "light-color-forgotten")) << "the light is white already";
    const std::vector<std::string> few = ids(app::parameter_slips(scene_of(
        {"--ambient", "0", "--no-lamp", "--shading", "gouraud", "--light-color", "1,0.5,0.5"})));
    EXPECT_FALSE(has(few, "ambient-missing"));
    EXPECT_FALSE(has(few, "ambient-x2"));
    EXPECT_FALSE(has(few, "lamp-missing"));
    EXPECT_TRUE(has(few, "phong-for-gouraud"));
    EXPECT_TRUE(has(few, "light-color-forgotten"));
}

struct Case {
    std::vector<std::string> scene;  ///< what compare is asked about
    std::vector<std::string> slip;   ///< the flags that make the wrong image
    const char* id;
    const char* name;
};

TEST(CompareDiagnose, EachSlipIsNamedForTheImageItMakes) {
    // A quarter of the other tests' pixels: each diagnosis renders all 22 slips on the CPU (the
    // slowest test under the sanitizers), and at this size the slips are told apart as well.
    const std::vector<std::string> small{"--size", "200x150"};
    const auto lamp = kLampScene + small;
    const std::vector<std::string> sphere{"--mesh",    "sphere", "--shininess", "256",
                                          "--no-lamp", "--size", "200x150"};
    const Case cases[] = {
        {sphere, {"--specular", "0"}, "specular-missing", "specular term missing"},
        {sphere, {"--shininess", "128"}, "shininess-x0.5", "shininess x0.5"},
        {small, {"--ambient", "0"}, "ambient-missing", "ambient term missing"},
        {small, {"--diffuse", "0"}, "diffuse-missing", "diffuse term missing"},
        {small, {"--specular", "0"}, "specular-missing", "specular term missing"},
        {small, {"--ambient", "0.2"}, "ambient-x2", "ambient x2"},
        {small, {"--ambient", "0.05"}, "ambient-x0.5", "ambient x0.5"},
        {small, {"--diffuse", "0.5"}, "diffuse-x0.5", "diffuse x0.5"},
        {small, {"--specular", "1"}, "specular-x2", "specular x2"},
        {small, {"--specular", "0.25"}, "specular-x0.5", "specular x0.5"},
        {small, {"--shininess", "64"}, "shininess-x2", "shininess x2"},
        {small, {"--shininess", "16"}, "shininess-x0.5", "shininess x0.5"},
        {lamp, {"--shading", "gouraud"}, "gouraud-for-phong", "Gouraud for Phong"},
        {lamp + std::vector<std::string>{"--shading", "gouraud"},
         {"--shading", "phong"},
         "phong-for-gouraud",
         "Phong for Gouraud"},
        {lamp, {"--object-color", "1,1,1"}, "object-color-forgotten", "object colour forgotten"},
        {lamp + std::vector<std::string>{"--light-color", "1,0.8,0.6"},
         {"--light-color", "1,1,1"},
         "light-color-forgotten",
         "light colour forgotten"},
        {lamp, {"--no-lamp"}, "lamp-missing", "lamp missing"},
    };
    for (const Case& c : cases) {
        const fs::path image = save(reference_png(c.scene + c.slip), "slip.png");
        const Outcome o = compare(image, c.scene + kDiagnose);
        EXPECT_EQ(o.exit_code, 3) << c.id << ": " << o.line << o.err;
        ASSERT_TRUE(o.record["diagnosis"].is_object()) << c.id << ": " << o.line;
        EXPECT_EQ(o.record["diagnosis"]["closest"], c.id) << o.line;
        EXPECT_NE(o.line.find(std::string("closest: ") + c.name), std::string::npos) << o.line;
        EXPECT_NE(o.line.find("a match by the rule"), std::string::npos)
            << c.id << ": the CPU reference of the slipped scene matches its rendering: " << o.line;
    }
}

TEST(CompareDiagnose, ThePeersSphereIsShininessHalvedWhenSixtyFourWasAsked) {
    const Outcome o = compare(fs::path(VKSHADE_PEER_IMAGES) / "peer_sphere_400x300.png",
                              {"--mesh", "sphere", "--shininess", "64", "--diagnose"});
    EXPECT_EQ(o.exit_code, 3) << o.line;
    EXPECT_EQ(o.record["diagnosis"]["closest"], "shininess-x0.5") << o.line;
    EXPECT_NE(o.line.find("closest: shininess x0.5, mean "), std::string::npos) << o.line;
    EXPECT_NE(o.line.find("a match by the rule"), std::string::npos) << o.line;
}

// The CPU reference of each mistake's scene, as a student's wrong image: the default rule fails
// it against the correct scene, and --diagnose names the mistake, whose GPU rendering matches it.
TEST(CompareDiagnose, EachMistakeFailsAndIsNamedForTheImageItMakes) {
    for (const MistakeScene& c : mistake_scenes()) {
        const std::string id = std::string("mistake-") + c.mistake;
        const fs::path image = save(
            reference_png(c.flags + std::vector<std::string>{"--mistake", c.mistake}), id + ".png");
        const Outcome o = compare(image, c.flags + kDiagnose);
        EXPECT_EQ(o.exit_code, 3) << id << ": " << o.line << o.err;
        ASSERT_TRUE(o.record["diagnosis"].is_object()) << id << ": " << o.line;
        EXPECT_EQ(o.record["diagnosis"]["closest"], id) << o.line;
        EXPECT_NE(o.line.find("closest: mistake " + std::string(c.mistake) + ", mean "),
                  std::string::npos)
            << o.line;
        EXPECT_NE(o.line.find("a match by the rule"), std::string::npos)
            << id << ": the CPU reference of the mistake matches its GPU rendering: " << o.line;
    }
}

TEST(CompareDiagnose, ABlemishIsExplainedByNoSlipAndAMatchIsNotDiagnosed) {
    ImageRgba8 image = reference_png(kSize);
    for (uint32_t y = 140; y < 146; ++y) {
        for (uint32_t x = 190; x < 196; ++x) {
            image.bytes[(size_t{y} * image.width + x) * 4 + 1] = 255;
        }
    }
    const Outcome blemish = compare(save(image, "blemish.png"), kSize + kDiagnose);
    EXPECT_EQ(blemish.exit_code, 3) << blemish.line;
    EXPECT_TRUE(blemish.record["diagnosis"]["closest"].is_null()) << blemish.line;
    EXPECT_EQ(blemish.record["diagnosis"]["slips"].size(), 22u);
    EXPECT_NE(
        blemish.line.find("no slip or mistake of 22 explains the image better than the scene"),
        std::string::npos)
        << blemish.line;
    const Outcome match = compare(save(reference_png(kSize), "match.png"), kSize + kDiagnose);
    EXPECT_EQ(match.exit_code, 0) << match.line;
    EXPECT_TRUE(match.record["diagnosis"].is_null());
    EXPECT_EQ(match.line.find("slip"), std::string::npos) << match.line;
}

}  // namespace
}  // namespace vkshade_test
