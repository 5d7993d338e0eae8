// tests/unit/test_scene_file.cpp — scene files: every key round-trips, capture.json is a scene
// file, flags override the file, and typos, wrong types and missing files are refused naming the
// key and the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"
#include "app/scene_io/scene_file.h"
#include "app/scene_io/scene_json.h"
#include "app/scene_io/scene_schema.h"

namespace {

namespace fs = std::filesystem;
using engine::SceneParams;
using nlohmann::json;

/// A scene where every field differs from the default, so reading back the defaults' value for
/// any key would show.
SceneParams every_field_changed() {
    SceneParams p;
    p.shading = engine::Shading::kGouraud;
    p.lighting = engine::LightingModel::kBlinnPhong;
    p.specular_tint = engine::SpecularTint::kLight;
    p.mesh.kind = engine::MeshKind::kTeapot;
    p.mesh.obj_path = "/models/bunny.obj";
    p.mesh.sphere_rings = 7;
    p.mesh.sphere_segments = 9;
    p.mesh.torus_rings = 11;
    p.mesh.torus_segments = 13;
    p.mesh.torus_major = 0.4;
    p.mesh.torus_minor = 0.1;
    p.mesh.teapot_segments = 5;
    p.mesh.normals = engine::NormalsMode::kFlat;
    p.mesh.crease_angle_deg = 33.5;
    p.mesh.fit = false;
    p.mesh.up = engine::UpAxis::kZ;
    p.transform = {{0.1, 0.2, 0.3}, 12.5, {1.0, 0.0, 0.0}, {2.0, 3.0, 4.0}};
    p.material = {0.2, 0.7, 0.9, 64.0};
    p.object_color = {0.3, 0.6, 0.9};
    p.light = {{-1.0, 2.0, 3.0}, {0.9, 0.8, 0.7}, true, 2.5, false, 0.3};
    p.camera = {{0.5, 1.5, 4.0}, {0.1, 0.0, 0.0}, {0.0, 1.0, 0.1}, 50.0, 0.2, 50.0};
    p.clear_color = {0.2, 0.3, 0.4};
    p.width = 321;
    p.height = 123;
    p.srgb = true;
    p.two_sided = true;
    p.mtl = {engine::MaterialsMode::kNone, true, true, true};
    p.fps = 24.0;
    p.mistake = engine::Mistake::kReflectSign;
    p.overlays = {true, engine::NormalsOverlay::kFace};
    p.terms = {.ambient = true, .diffuse = false, .specular = true};
    return p;
}

engine::Result<SceneParams> parse(const std::string& text, const SceneParams& base = {}) {
    return app::parse_scene_json(text, "scene.json", "/scenes", base);
}

std::string refusal(const std::string& text) {
    const auto result = parse(text);
    EXPECT_FALSE(result.has_value()) << "accepted: " << text;
    if (result.has_value()) {
        return {};
    }
    EXPECT_EQ(result.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_EQ(result.error().message.find('\n'), std::string::npos) << "one line";
    EXPECT_EQ(result.error().message.rfind("scene.json: ", 0), 0u) << result.error().message;
    return result.error().message;
}

fs::path temp_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::temp_directory_path() / "vkshade_scene_file_tests" / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void write(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

TEST(SceneFile, EveryKeyThatSceneToJsonWritesIsReadBack) {
    const SceneParams changed = every_field_changed();
    const json written = app::scene_to_json(changed);
    const auto read = parse(written.dump());
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(app::scene_to_json(*read), written);
    // Each key is compared to the default too, so a key the reader ignored could not pass above.
    const json defaults = app::scene_to_json(SceneParams{});
    for (const auto& [key, value] : written.items()) {
        EXPECT_NE(value, defaults.at(key)) << key << " must differ from its default in this test";
    }
    EXPECT_EQ(read->mesh, changed.mesh);
}

TEST(SceneFile, DoublesRoundTripBitExactly) {
    SceneParams p;
    p.material.shininess = 0.1 + 0.2;  // 0.30000000000000004
    p.light.position = {1.0 / 3.0, -2.0e-300, 6.02214076e8};
    const auto read = parse(app::scene_to_json(p).dump());
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(read->material.shininess, p.material.shininess);
    EXPECT_EQ(read->light.position, p.light.position);
}

TEST(SceneFile, ACaptureJsonIsReadThroughItsSceneObject) {
    const json capture = {{"vkshade_version", "0.1.0"},
                          {"scene", app::scene_to_json(every_field_changed())},
                          {"device", {{"name", "llvmpipe"}}},
                          {"frames", json::array({{{"frame", 0}, {"cpu_ms", 1.5}}})}};
    const auto read = parse(capture.dump());
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(app::scene_to_json(*read), capture["scene"]);
}

TEST(SceneFile, KeysLeftOutKeepTheBaseValues) {
    SceneParams base;
    base.width = 99;
    const auto read = parse(R"({"material": {"shininess": 64}, "description": "a note"})", base);
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(read->material.shininess, 64.0);
    EXPECT_EQ(read->material.ambient, 0.1);
    EXPECT_EQ(read->width, 99u);
}

TEST(SceneFile, UnknownKeysAreRefusedWithTheirFullName) {
    EXPECT_NE(refusal(R"({"material": {"shinyness": 64}})").find("'material.shinyness'"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"widht": 64})").find("unknown key 'widht'"), std::string::npos);
    EXPECT_NE(refusal(R"({"scene": {"camera": {"fov": 30}}})").find("'scene.camera.fov'"),
              std::string::npos);
}

struct WrongType {
    std::string text;
    std::string key;
};

class SceneFileWrongType : public ::testing::TestWithParam<WrongType> {};

TEST_P(SceneFileWrongType, IsRefusedNamingTheKey) {
    const std::string message = refusal(GetParam().text);
    EXPECT_NE(message.find("'" + GetParam().key + "' must be"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Keys, SceneFileWrongType,
    ::testing::Values(
        WrongType{R"({"width": 1.5})", "width"}, WrongType{R"({"height": -3})", "height"},
        WrongType{R"({"material": {"ambient": "0.1"}})", "material.ambient"},
        WrongType{R"({"light": {"position": [1, 2]}})", "light.position"},
        WrongType{R"({"object_color": [1, "a", 2]})", "object_color"},
        WrongType{R"({"srgb": 1})", "srgb"}, WrongType{R"({"shading": "facet"})", "shading"},
        WrongType{R"({"mesh": {"kind": 3}})", "mesh.kind"},
        WrongType{R"({"mesh": {"sphere_rings": 2.5}})", "mesh.sphere_rings"},
        WrongType{R"({"mesh": {"normals": "wobbly"}})", "mesh.normals"},
        WrongType{R"({"mesh": {"up": "x"}})", "mesh.up"},
        WrongType{R"({"two_sided": "yes"})", "two_sided"}, WrongType{R"({"camera": 5})", "camera"},
        WrongType{R"({"light": {"moving": null}})", "light.moving"}));

TEST(SceneFile, TheTopLevelMustBeAnObject) {
    // Said in words, whatever the top level is.
    EXPECT_NE(refusal("[1, 2, 3]").find("the top level is an array, not an object"),
              std::string::npos);
    EXPECT_NE(refusal("42").find("the top level is a number, not an object"), std::string::npos);
    EXPECT_NE(refusal(R"("scene")").find("the top level is a string, not an object"),
              std::string::npos);
    EXPECT_NE(refusal("null").find("the top level is null, not an object"), std::string::npos);
}

TEST(SceneFile, MalformedJsonNamesTheFileAndLine) {
    const std::string message = refusal("{\n  \"width\": 64,\n  \"height\": \n}");
    EXPECT_NE(message.find("not valid JSON"), std::string::npos) << message;
    EXPECT_NE(message.find("line 4"), std::string::npos) << message;
}

TEST(SceneFile, ValuesThatFailValidationNameTheFile) {
    // Worded with the file's key, not a flag: the user wrote the key.
    const std::string message = refusal(R"({"material": {"shininess": -1}})");
    EXPECT_EQ(message, "scene.json: material.shininess: must be a finite number >= 0, got -1");
}

TEST(SceneFile, ADuplicateKeyIsRefusedNamingIt) {
    // nlohmann keeps the last of two equal keys silently; which one the user meant is unknown.
    EXPECT_NE(refusal(R"({"width": 64, "width": 32})").find("duplicate key 'width'"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"camera": {"eye": [0, 0, 3], "fov_deg": 30, "eye": [0, 0, 4]}})")
                  .find("duplicate key 'camera.eye'"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scene": {"srgb": true}, "scene": {}})").find("duplicate key 'scene'"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"scene": {"material": {"ambient": 0.1, "ambient": 0.2}}})")
                  .find("duplicate key 'scene.material.ambient'"),
              std::string::npos);
}

TEST(SceneFile, ALargeCaptureJsonIsReadWithoutBuildingItsTimings) {
    // A capture.json's frames are streamed past; only the scene is kept, so a 60 MB file costs
    // its text, not a 1.8 GB document (issue 13). 16 MB here keeps the test quick.
    std::string text = R"({"frames": [)";
    while (text.size() < (size_t{16} << 20)) {
        text += R"({"frame": 1, "cpu_ms": 1.25, "gpu_ms": 0.5},)";
    }
    text += R"({"frame": 0}], "scene": {"width": 77}})";
    const auto read = parse(text);
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(read->width, 77u);
}

TEST(SceneFile, TooManyValuesInTheSceneAreRefused) {
    std::string many = R"({"description": "x", "object_color": [)";
    for (int i = 0; i < 5000; ++i) {
        many += "1,";
    }
    many += "1]}";
    EXPECT_NE(refusal(many).find("the scene holds more than 4096 values"), std::string::npos);
}

TEST(SceneFile, EveryKeyOfTheTableIsWrittenAndReadBackByTheSameEntry) {
    // One table drives both directions (issue 14.2): every written key is in it, and each
    // entry's read of its own written value gives back the field.
    const SceneParams changed = every_field_changed();
    const json written = app::scene_to_json(changed);
    size_t leaves_written = 0;  // an array (a vec3) flattens to one leaf per element
    for (const app::SceneKey& key : app::scene_keys()) {
        if (!key.write) {
            continue;
        }
        leaves_written += key.write(changed).is_array() ? key.write(changed).size() : 1;
        SceneParams read;
        EXPECT_EQ(key.read(key.write(changed), read, "/"), std::nullopt) << key.path;
        EXPECT_EQ(key.write(read), key.write(changed)) << key.path;
        EXPECT_NE(key.write(SceneParams{}), key.write(changed))
            << key.path << " must differ from its default in this test";
    }
    EXPECT_EQ(written.flatten().size(), leaves_written) << "scene_to_json writes the table only";
}

TEST(SceneFile, AMissingFileIsRefusedNamingIt) {
    const auto result = app::read_scene_file("/nonexistent/vkshade/scene.json");
    ASSERT_FALSE(result.has_value());
    EXPECT_EQ(result.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_NE(result.error().message.find("/nonexistent/vkshade/scene.json"), std::string::npos);
}

TEST(SceneFile, ARelativeObjPathIsTakenFromTheFilesFolder) {
    const auto read = parse(R"({"mesh": {"kind": "obj", "obj_path": "models/a.obj"}})");
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(read->mesh.obj_path, "/scenes/models/a.obj");
}

TEST(SceneFile, WriteThenReadGivesTheSameScene) {
    const fs::path path = temp_dir() / "saved.json";
    ASSERT_TRUE(app::write_scene_file(path, every_field_changed()).has_value());
    const auto read = app::read_scene_file(path);
    ASSERT_TRUE(read.has_value()) << read.error().message;
    EXPECT_EQ(app::scene_to_json(*read), app::scene_to_json(every_field_changed()));
}

TEST(SceneFile, WritingToAMissingFolderIsRefusedNamingThePath) {
    const auto written = app::write_scene_file("/nonexistent/vkshade/out.json", SceneParams{});
    ASSERT_FALSE(written.has_value());
    EXPECT_EQ(written.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_NE(written.error().message.find("--save-scene /nonexistent/vkshade/out.json"),
              std::string::npos)
        << written.error().message;
}

engine::Result<app::Options> parse_args(std::vector<std::string> args) {
    args.insert(args.begin(), "vkshade");
    std::vector<const char*> argv;
    for (const std::string& a : args) {
        argv.push_back(a.c_str());
    }
    return app::parse_options(static_cast<int>(argv.size()), argv.data());
}

TEST(SceneFileOptions, FlagsOverrideTheSceneFileWhateverTheirOrder) {
    const fs::path path = temp_dir() / "scene.json";
    write(path, R"({"material": {"shininess": 8, "ambient": 0.3},
                    "light": {"moving": false, "draw_lamp": true}, "srgb": false,
                    "mesh": {"fit": true}, "two_sided": false})");
    const auto o = parse_args({"--shininess", "64", "--move-light", "--no-lamp", "--srgb",
                               "--no-fit", "--two-sided", "--scene", path.string()});
    ASSERT_TRUE(o.has_value()) << o.error().message;
    EXPECT_EQ(o->scene.material.shininess, 64.0) << "the flag wins";
    EXPECT_EQ(o->scene.material.ambient, 0.3) << "the file wins over the default";
    EXPECT_TRUE(o->scene.light.moving);
    EXPECT_FALSE(o->scene.light.draw_lamp);
    EXPECT_TRUE(o->scene.srgb);
    EXPECT_FALSE(o->scene.mesh.fit);
    EXPECT_TRUE(o->scene.two_sided);
}

TEST(SceneFileOptions, MeshFlagsReachTheScene) {
    const auto defaults = parse_args({"--mesh", "model.obj"});
    ASSERT_TRUE(defaults.has_value()) << defaults.error().message;
    EXPECT_EQ(defaults->scene.mesh.crease_angle_deg, 60.0) << "the OBJ default crease angle";
    EXPECT_EQ(defaults->scene.mesh.up, engine::UpAxis::kY);
    EXPECT_FALSE(defaults->scene.two_sided) << "one-sided, as the seed's cube needs";
    const auto o = parse_args({"--mesh", "model.obj", "--normals", "flat", "--crease-angle", "40",
                               "--teapot-segments", "3", "--up", "z", "--two-sided"});
    ASSERT_TRUE(o.has_value()) << o.error().message;
    EXPECT_EQ(o->scene.mesh.kind, engine::MeshKind::kObj);
    EXPECT_EQ(o->scene.mesh.normals, engine::NormalsMode::kFlat);
    EXPECT_EQ(o->scene.mesh.crease_angle_deg, 40.0);
    EXPECT_EQ(o->scene.mesh.up, engine::UpAxis::kZ);
    EXPECT_TRUE(o->scene.two_sided);
    EXPECT_EQ(o->scene.mesh.teapot_segments, 3);
    const auto teapot = parse_args({"--mesh", "teapot"});
    ASSERT_TRUE(teapot.has_value()) << teapot.error().message;
    EXPECT_EQ(teapot->scene.mesh.kind, engine::MeshKind::kTeapot);
}

TEST(SceneFileOptions, BadMeshFlagValuesAreRefusedNamingTheFlag) {
    for (const auto& [args, flag] : std::vector<std::pair<std::vector<std::string>, std::string>>{
             {{"--normals", "bumpy"}, "--normals"},
             {{"--crease-angle", "181"}, "--crease-angle"},
             {{"--crease-angle", "-1"}, "--crease-angle"},
             {{"--up", "x"}, "--up: unknown up axis 'x' (expected y or z)"},
             {{"--teapot-segments", "0"}, "--teapot-segments"}}) {
        const auto o = parse_args(args);
        ASSERT_FALSE(o.has_value()) << args[0];
        EXPECT_NE(o.error().message.find(flag), std::string::npos) << o.error().message;
    }
}

TEST(SceneFileOptions, AnErrorNamesTheFileKeyOrTheFlagThatSetTheValue) {
    const fs::path path = temp_dir() / "camera.json";
    write(path, R"({"camera": {"near": 1, "far": 10}})");
    // The far plane came from the file, so the file and its key are named...
    const auto from_file = parse_args({"--scene", path.string(), "--near", "50"});
    ASSERT_FALSE(from_file.has_value());
    EXPECT_EQ(from_file.error().message,
              path.string() +
                  ": camera.far: must be a finite number (beyond the near plane) in "
                  "(50, 1e9], got 10");
    // ... unless a flag overrode it.
    const auto from_flag = parse_args({"--scene", path.string(), "--near", "50", "--far", "20"});
    ASSERT_FALSE(from_flag.has_value());
    EXPECT_TRUE(from_flag.error().message.starts_with("--far: ")) << from_flag.error().message;
}

TEST(SceneFileOptions, ASceneFileErrorIsAParseError) {
    const fs::path path = temp_dir() / "typo.json";
    write(path, R"({"light": {"colour": [1, 1, 1]}})");
    const auto o = parse_args({"--scene", path.string()});
    ASSERT_FALSE(o.has_value());
    EXPECT_NE(o.error().message.find(path.string()), std::string::npos) << o.error().message;
    EXPECT_NE(o.error().message.find("'light.colour'"), std::string::npos) << o.error().message;
}

}  // namespace
