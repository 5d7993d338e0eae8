// tests/unit/test_terms.cpp — `--terms LIST` (issue 23.1): the list's grammar, the flag, the
// scene-file key `terms`, validation, and the reference's terms adding up to its full lighting.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"
#include "app/scene_io/scene_file.h"
#include "app/scene_io/scene_json.h"
#include "app/viewer/term_formulas.h"
#include "engine/scene/lighting.h"
#include "engine/scene/scene_params.h"
#include "engine/scene/terms.h"

namespace {

using engine::Terms;

engine::Result<app::Options> parse(std::initializer_list<const char*> args) {
    std::vector<const char*> argv = {"vkshade"};
    argv.insert(argv.end(), args.begin(), args.end());
    return app::parse_options(static_cast<int>(argv.size()), argv.data());
}

TEST(TermsList, NamesAnySubsetInAnyOrder) {
    EXPECT_EQ(*engine::parse_terms("ambient"), (Terms{true, false, false}));
    EXPECT_EQ(*engine::parse_terms("specular,diffuse"), (Terms{false, true, true}));
    EXPECT_EQ(*engine::parse_terms("diffuse,specular,ambient"), Terms{});
    EXPECT_EQ(engine::to_string(Terms{true, false, true}), "ambient,specular");
    EXPECT_EQ(engine::to_string(Terms{}), "ambient,diffuse,specular");
}

TEST(TermsList, EmptyUnknownAndDuplicateNamesAreRefusedSayingWhich) {
    const auto message = [](const char* list) {
        auto terms = engine::parse_terms(list);
        EXPECT_FALSE(terms.has_value()) << list;
        return terms ? std::string() : terms.error().message;
    };
    EXPECT_EQ(message(""), "no term given (expected a comma list of ambient, diffuse, specular)");
    EXPECT_EQ(message("glow"), "unknown term 'glow' (expected ambient, diffuse or specular)");
    EXPECT_EQ(message("ambient,"), "unknown term '' (expected ambient, diffuse or specular)");
    EXPECT_EQ(message("Diffuse"), "unknown term 'Diffuse' (expected ambient, diffuse or specular)");
    EXPECT_EQ(message("diffuse,ambient,diffuse"), "term 'diffuse' given twice");
}

TEST(TermsFlag, SetsTheSceneAndDefaultsToAllThree) {
    auto all = parse({});
    ASSERT_TRUE(all.has_value());
    EXPECT_EQ(all->scene.terms, Terms{});
    auto two = parse({"--terms", "ambient,specular"});
    ASSERT_TRUE(two.has_value()) << two.error().message;
    EXPECT_EQ(two->scene.terms, (Terms{true, false, true}));
    auto joined = parse({"--terms=diffuse"});
    ASSERT_TRUE(joined.has_value()) << joined.error().message;
    EXPECT_EQ(joined->scene.terms, (Terms{false, true, false}));
}

TEST(TermsFlag, BadListsAreOneLineErrorsNamingTheFlag) {
    for (const auto& [list, message] : std::vector<std::pair<const char*, std::string>>{
             {"", "--terms: no term given (expected a comma list of ambient, diffuse, specular)"},
             {"shadow", "--terms: unknown term 'shadow' (expected ambient, diffuse or specular)"},
             {"specular,specular", "--terms: term 'specular' given twice"}}) {
        auto result = parse({"--terms", list});
        ASSERT_FALSE(result.has_value()) << "accepted '" << list << "'";
        EXPECT_EQ(result.error().kind, engine::Error::Kind::kInvalidInput);
        EXPECT_EQ(result.error().message, message);
    }
}

TEST(TermsKey, IsAnArrayOfNamesInTheSceneFile) {
    engine::SceneParams p;
    p.terms = {false, true, true};
    const nlohmann::json written = app::scene_to_json(p);
    EXPECT_EQ(written.at("terms"), nlohmann::json::array({"diffuse", "specular"}));
    auto read =
        app::parse_scene_json(R"({"terms": ["specular", "ambient"]})", "scene.json", "/scenes", {});
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(read->terms, (Terms{true, false, true}));
}

TEST(TermsKey, EmptyUnknownDuplicateOrNotAnArrayIsRefusedNamingTheKey) {
    for (const char* text :
         {R"({"terms": []})", R"({"terms": ["ambient", "ambient"]})", R"({"terms": ["glow"]})",
          R"({"terms": "ambient"})", R"({"terms": [1]})"}) {
        auto read = app::parse_scene_json(text, "scene.json", "/scenes", {});
        ASSERT_FALSE(read.has_value()) << "accepted " << text;
        EXPECT_NE(read.error().message.find("'terms' must be a non-empty array of distinct names"),
                  std::string::npos)
            << read.error().message;
        EXPECT_EQ(read.error().message.find('\n'), std::string::npos) << "one line";
    }
}

TEST(TermsValidation, NoTermAtAllIsRefused) {
    engine::SceneParams p;
    p.terms = {false, false, false};
    auto valid = engine::validate(p);
    ASSERT_FALSE(valid.has_value());
    EXPECT_EQ(valid.error().param, engine::Param::kTerms);
    EXPECT_EQ(valid.error().message,
              "terms: must name at least one of ambient, diffuse, specular, got none");
}

TEST(TermsReference, EachTermAloneAddsUpToTheFullModelUnclamped) {
    // Lit and unlit sides, on and off the highlight: a sum of unclamped terms is exact up to
    // double rounding.
    engine::LightingInputs in{};
    in.light_pos = {1.2, 1.0, 2.0};
    in.view_pos = {0.0, 0.0, 3.0};
    in.light_color = {0.9, 1.0, 0.8};
    in.object_color = {1.0, 0.5, 0.31};
    for (const glm::dvec3 normal : {glm::dvec3(0, 0, 1), glm::dvec3(0.3, 0.4, 0.8),
                                    glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0.2)}) {
        in.normal = normal;
        const glm::dvec3 sum = engine::phong_reflection(in, {true, false, false}) +
                               engine::phong_reflection(in, {false, true, false}) +
                               engine::phong_reflection(in, {false, false, true});
        const glm::dvec3 full = engine::phong_reflection(in);
        for (int c = 0; c < 3; ++c) {
            EXPECT_NEAR(sum[c], full[c], 1e-15);
        }
    }
    in.normal = {0.0, 0.0, 1.0};
    const glm::dvec3 ambient = engine::phong_reflection(in, {true, false, false});
    for (int c = 0; c < 3; ++c) {
        EXPECT_DOUBLE_EQ(ambient[c], 0.1 * in.light_color[c] * in.object_color[c])
            << "ambient alone is ka x light x object colour";
    }
}

TEST(TermFormulas, ShowEachTermWithItsCurrentValues) {
    engine::SceneParams p;
    auto lines = viewer::term_formulas(p);
    EXPECT_EQ(lines[0].text, "ambient = k_a * light = 0.10 * (1.00,1.00,1.00)");
    EXPECT_EQ(lines[1].text,
              "diffuse = k_d * max(n.l,0) * light = 1.00 * max(n.l,0) * (1.00,1.00,1.00)");
    EXPECT_EQ(lines[2].text,
              "specular = k_s * max(r.v,0)^n * light = 0.50 * max(r.v,0)^32 * (1.00,1.00,1.00)");
    EXPECT_EQ(lines[3].text,
              "colour = (ambient + diffuse + specular) \xc3\x97 object colour (1.00,0.50,0.31)");
    p.material = {0.25, 0.8, 1.0, 7.5};
    p.light.color = {0.0, 1.0, 0.5};
    p.terms = {false, true, true};
    lines = viewer::term_formulas(p);
    EXPECT_EQ(lines[0].text, "ambient = k_a * light = 0.25 * (0.00,1.00,0.50)");
    EXPECT_FALSE(lines[0].drawn) << "a term left out is shown greyed";
    EXPECT_TRUE(lines[1].drawn);
    EXPECT_EQ(lines[2].text,
              "specular = k_s * max(r.v,0)^n * light = 1.00 * max(r.v,0)^7.5 * (0.00,1.00,0.50)");
    EXPECT_EQ(lines[3].text,
              "colour = (diffuse + specular) \xc3\x97 object colour (1.00,0.50,0.31)");
    // Blinn-Phong's lobe is n.h; the light tint adds the highlight after the object colour.
    p.lighting = engine::LightingModel::kBlinnPhong;
    p.specular_tint = engine::SpecularTint::kLight;
    lines = viewer::term_formulas(p);
    EXPECT_EQ(lines[2].text,
              "specular = k_s * max(n.h,0)^n * light = 1.00 * max(n.h,0)^7.5 * (0.00,1.00,0.50)");
    EXPECT_EQ(lines[3].text,
              "colour = (diffuse) \xc3\x97 object colour (1.00,0.50,0.31) + specular");
}

}  // namespace
