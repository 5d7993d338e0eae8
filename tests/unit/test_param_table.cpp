// tests/unit/test_param_table.cpp — the scene parameter table (app/params/scene_param_table.h):
// every entry is reachable by its flag and its key, each lands in the field the table names, and
// the panel's sliders span only values validation accepts.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "app/cli/input_names.h"
#include "app/cli/options.h"
#include "app/params/scene_param_table.h"
#include "app/scene_io/scene_schema.h"
#include "engine/scene/enum_names.h"

namespace {

using app::SceneParam;
using engine::Param;

engine::Result<app::Options> parse(const std::vector<std::string>& args) {
    std::vector<const char*> argv = {"vkshade"};
    for (const std::string& arg : args) {
        argv.push_back(arg.c_str());
    }
    return app::parse_options(static_cast<int>(argv.size()), argv.data());
}

TEST(ParamTable, EveryFlagAndEveryKeyIsDeclaredOnce) {
    std::set<std::string> flags;
    std::set<std::string> keys;
    std::set<Param> params;
    for (const SceneParam& entry : app::scene_params()) {
        EXPECT_TRUE(params.insert(entry.param).second) << engine::param_name(entry.param);
        if (*entry.flag != '\0') {
            EXPECT_TRUE(flags.insert(entry.flag).second) << entry.flag;
            EXPECT_FALSE(entry.help.empty()) << entry.flag << " has no --help text";
            EXPECT_NE(*entry.group, '\0') << entry.flag << " has no --help group";
        }
        if (*entry.key != '\0') {
            EXPECT_TRUE(keys.insert(entry.key).second) << entry.key;
            EXPECT_NE(app::find_scene_key(entry.key), nullptr) << entry.key;
        }
    }
    // Every scene input has an entry: from the first scene Param to the last (engine/core/param.h).
    for (int p = static_cast<int>(Param::kShading); p <= static_cast<int>(Param::kMistake); ++p) {
        const auto param = static_cast<Param>(p);
        if (param != Param::kImageSize) {  // width and height together: a device limit, no input
            EXPECT_TRUE(params.contains(param)) << engine::param_name(param) << " has no entry";
        }
    }
}

/// A value of the entry's type that differs from the default and that validation accepts.
std::string other_value(const SceneParam& entry) {
    return std::visit(
        [&](const auto& get) -> std::string {
            using F = std::remove_cvref_t<decltype(get)>;
            if constexpr (std::is_same_v<F, app::ChoiceField>) {
                return get.names.back();
            } else if constexpr (std::is_same_v<F, app::FieldOf<double>>) {
                return "0.75";
            } else if constexpr (std::is_same_v<F, app::FieldOf<int>>) {
                return "5";
            } else if constexpr (std::is_same_v<F, app::FieldOf<glm::dvec3>>) {
                return "0.25,0.5,0.75";
            } else {
                return "";
            }
        },
        entry.field);
}

TEST(ParamTable, EachOneFieldFlagSetsTheFieldItsEntryNames) {
    int checked = 0;
    for (const SceneParam& entry : app::scene_params()) {
        const std::string value = other_value(entry);
        if (*entry.flag == '\0' || entry.custom_flag || value.empty()) {
            continue;
        }
        const auto parsed = parse({entry.flag, value});
        ASSERT_TRUE(parsed.has_value())
            << entry.flag << " " << value << ": " << parsed.error().message;
        // The key writes what the flag set: both go through the entry's one field.
        const app::SceneKey* key = app::find_scene_key(entry.key);
        ASSERT_NE(key, nullptr) << entry.flag;
        const nlohmann::json written = key->write(parsed->scene);
        const nlohmann::json expected =
            std::holds_alternative<app::FieldOf<glm::dvec3>>(entry.field)
                ? nlohmann::json::array({0.25, 0.5, 0.75})
            : std::holds_alternative<app::ChoiceField>(entry.field)  ? nlohmann::json(value)
            : std::holds_alternative<app::FieldOf<int>>(entry.field) ? nlohmann::json(5)
                                                                     : nlohmann::json(0.75);
        EXPECT_EQ(written, expected) << entry.flag << " -> " << entry.key;
        ++checked;
    }
    EXPECT_GE(checked, 29);  // every one-field value flag of the table
}

TEST(ParamTable, EachSwitchSetsItsFieldAndItsKeyReadsItBack) {
    for (const SceneParam& entry : app::scene_params()) {
        if (*entry.flag == '\0' || !std::holds_alternative<app::FieldOf<bool>>(entry.field)) {
            continue;
        }
        const auto parsed = parse({entry.flag});
        ASSERT_TRUE(parsed.has_value()) << entry.flag;
        const bool set = app::field_in<bool>(entry, parsed->scene);
        EXPECT_EQ(set, !entry.switch_clears) << entry.flag;
        EXPECT_NE(set, app::field_in<bool>(entry, engine::SceneParams{}))
            << entry.flag << " changes nothing";
        engine::SceneParams read;
        const app::SceneKey* key = app::find_scene_key(entry.key);
        ASSERT_NE(key, nullptr) << entry.flag;
        EXPECT_EQ(key->read(nlohmann::json(set), read, "/"), std::nullopt);
        EXPECT_EQ(app::field_in<bool>(entry, read), set) << entry.key;
    }
}

TEST(ParamTable, ChoicesAreTheEnumTablesNames) {
    const auto& shading = std::get<app::ChoiceField>(app::scene_param(Param::kShading).field);
    ASSERT_EQ(shading.names.size(), std::size(engine::kShadingNames));
    EXPECT_EQ(app::value_name(app::scene_param(Param::kShading)), "phong|gouraud|flat");
    EXPECT_EQ(app::expected_names(shading), "phong, gouraud or flat");
    const auto& normals = std::get<app::ChoiceField>(app::scene_param(Param::kNormals).field);
    EXPECT_EQ(app::expected_names(normals), "file, smooth or flat");
    for (const auto& [mistake, name] : engine::enum_names<engine::Mistake>()) {
        EXPECT_STREQ(engine::to_string(mistake), name);
        EXPECT_EQ(engine::mistake_from_name(name), mistake);
    }
    EXPECT_EQ(engine::value_named<engine::MeshKind>("teapot"), engine::MeshKind::kTeapot);
    EXPECT_EQ(engine::value_named<engine::MeshKind>("Teapot"), std::nullopt);
}

TEST(ParamTable, SliderEndsAreValuesValidationAccepts) {
    // A slider drag cannot produce a refused value: both ends of every slider pass validate().
    int sliders = 0;
    for (const SceneParam& entry : app::scene_params()) {
        const app::PanelControl& c = entry.panel;
        if (c.widget != app::PanelControl::Widget::kSlider &&
            c.widget != app::PanelControl::Widget::kLogSlider) {
            continue;
        }
        for (const double end : {c.lo, c.hi}) {
            engine::SceneParams params;
            if (std::holds_alternative<app::FieldOf<int>>(entry.field)) {
                app::field_in<int>(entry, params) = static_cast<int>(end);
            } else {
                app::field_in<double>(entry, params) = end;
            }
            const auto valid = engine::validate(params);
            EXPECT_TRUE(valid.has_value()) << engine::param_name(entry.param) << " at " << end
                                           << ": " << valid.error().message;
        }
        ++sliders;
    }
    EXPECT_GE(sliders, 10);
}

TEST(ParamTable, EngineErrorsAreWordedWithTheEntrysFlag) {
    const auto parsed = parse({"--lamp-size", "0"});
    ASSERT_FALSE(parsed.has_value());
    EXPECT_EQ(parsed.error().message, "--lamp-size: must be a finite number in (0, 1e9], got 0");
    EXPECT_EQ(app::flag_of(Param::kTwoSided), "--two-sided");
    EXPECT_EQ(app::flag_of(Param::kDrawLamp), "--no-lamp");
    EXPECT_EQ(app::scene_key_of(Param::kLampSize), "light.lamp_size");
}

}  // namespace
