// tests/unit/test_options.cpp — the command line: every flag lands in Options, every bad value is
// refused with one line that names the flag, and --help documents every flag.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "app/cli/input_names.h"
#include "app/cli/options.h"
#include "app/common/text.h"

namespace {

using app::Mode;
using app::Options;

engine::Result<Options> parse(std::initializer_list<const char*> args) {
    std::vector<const char*> argv = {"vkshade"};
    argv.insert(argv.end(), args.begin(), args.end());
    return app::parse_options(static_cast<int>(argv.size()), argv.data());
}

Options parse_ok(std::initializer_list<const char*> args) {
    auto result = parse(args);
    EXPECT_TRUE(result.has_value()) << result.error().message;
    return result.has_value() ? *result : Options{};
}

/// Expects `args` to be refused with a one-line kInvalidInput message containing `needle`
/// (usually the flag's name).
void expect_refused(std::initializer_list<const char*> args, const std::string& needle) {
    const auto result = parse(args);
    ASSERT_FALSE(result.has_value()) << "accepted: " << *args.begin();
    const std::string& message = result.error().message;
    EXPECT_EQ(result.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_NE(message.find(needle), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(ParseOptions, NoFlagsGiveTheDefaultSceneInTheViewer) {
    const Options o = parse_ok({});
    const engine::SceneParams d;
    EXPECT_EQ(o.mode, Mode::kViewer);
    EXPECT_EQ(o.frames, 0);
    EXPECT_EQ(o.out_dir, "frames");
    EXPECT_FALSE(o.gpu_index.has_value());
    EXPECT_FALSE(o.validation);
    EXPECT_FALSE(o.quiet);
    EXPECT_EQ(o.scene.shading, d.shading);
    EXPECT_EQ(o.scene.mesh.kind, d.mesh.kind);
    EXPECT_EQ(o.scene.mesh.sphere_rings, d.mesh.sphere_rings);
    EXPECT_EQ(o.scene.mesh.torus_major, d.mesh.torus_major);
    EXPECT_EQ(o.scene.material.ambient, d.material.ambient);
    EXPECT_EQ(o.scene.material.shininess, d.material.shininess);
    EXPECT_EQ(o.scene.object_color, d.object_color);
    EXPECT_EQ(o.scene.light.position, d.light.position);
    EXPECT_EQ(o.scene.light.color, d.light.color);
    EXPECT_EQ(o.scene.light.moving, d.light.moving);
    EXPECT_EQ(o.scene.light.draw_lamp, d.light.draw_lamp);
    EXPECT_EQ(o.scene.camera.eye, d.camera.eye);
    EXPECT_EQ(o.scene.camera.fov_deg, d.camera.fov_deg);
    EXPECT_EQ(o.scene.transform.scale, d.transform.scale);
    EXPECT_EQ(o.scene.clear_color, d.clear_color);
    EXPECT_EQ(o.scene.width, d.width);
    EXPECT_EQ(o.scene.height, d.height);
    EXPECT_EQ(o.scene.srgb, d.srgb);
    EXPECT_EQ(o.scene.fps, d.fps);
}

TEST(ParseOptions, OutputFlagsLandInOptions) {
    const Options o =
        parse_ok({"--frames", "5", "--out", "shots", "--size", "640x480", "--clear-color",
                  "0,0.25,1", "--srgb", "--fps", "30", "--gpu", "1", "--validation", "--quiet"});
    EXPECT_EQ(o.mode, Mode::kCapture);
    EXPECT_EQ(o.frames, 5);
    EXPECT_EQ(o.out_dir, "shots");
    EXPECT_EQ(o.scene.width, 640u);
    EXPECT_EQ(o.scene.height, 480u);
    EXPECT_EQ(o.scene.clear_color, glm::dvec3(0.0, 0.25, 1.0));
    EXPECT_TRUE(o.scene.srgb);
    EXPECT_EQ(o.scene.fps, 30.0);
    EXPECT_EQ(o.gpu_index, 1u);
    EXPECT_TRUE(o.validation);
    EXPECT_TRUE(o.quiet);
}

TEST(ParseOptions, GpuTimeEveryDefaultsTo8AndRefusesCountsBelow1) {
    EXPECT_EQ(parse_ok({"--frames", "5"}).gpu_time_every, 8);
    EXPECT_EQ(parse_ok({"--frames", "5", "--gpu-time-every", "1"}).gpu_time_every, 1);
    for (const char* bad : {"0", "-2", "abc", "1.5", ""}) {
        expect_refused({"--frames", "5", "--gpu-time-every", bad}, "--gpu-time-every");
    }
}

TEST(ParseOptions, ViewFlagsLandInOptionsAndDefaultToTheViewersDefaults) {
    using engine::view::ViewMode;
    const Options d = parse_ok({});
    EXPECT_EQ(d.view.mode, ViewMode::kSingle);
    EXPECT_EQ(d.view.split, engine::view::ViewSettings{}.split);
    EXPECT_EQ(d.view.diff_scale, engine::view::ViewSettings{}.diff_scale);
    const Options split = parse_ok({"--view", "split", "--split", "0.25"});
    EXPECT_EQ(split.view.mode, ViewMode::kSplit);
    EXPECT_EQ(split.view.split, 0.25f);
    for (const char* name : {"diff", "difference", "DIFF"}) {
        const Options diff = parse_ok({"--view", name, "--diff-scale", "0.05"});
        EXPECT_EQ(diff.view.mode, ViewMode::kDifference) << name;
        EXPECT_EQ(diff.view.diff_scale, 0.05f);
    }
    EXPECT_EQ(parse_ok({"--split", "0"}).view.split, 0.0f);
    EXPECT_EQ(parse_ok({"--split", "1"}).view.split, 1.0f);
    for (const char* name : {"pair", "Pair"}) {
        EXPECT_EQ(parse_ok({"--view", name}).view.mode, ViewMode::kPair) << name;
    }
    EXPECT_STREQ(engine::view::to_string(ViewMode::kPair), "pair");
}

TEST(ParseOptions, RefusesBadViewsSplitsAndDiffScalesNamingTheFlag) {
    expect_refused({"--view", "both"},
                   "--view: unknown view 'both' (expected single, split, diff, pair or terms)");
    expect_refused({"--split", "1.5"}, "--split: must be in [0, 1], got 1.5");
    expect_refused({"--split", "-0.1"}, "--split: must be in [0, 1]");
    expect_refused({"--split", "nan"}, "--split");
    expect_refused({"--diff-scale", "0"}, "--diff-scale: must be in [1e-6, 1e6], got 0");
    expect_refused({"--diff-scale", "2e6"}, "--diff-scale: must be in [1e-6, 1e6]");
    expect_refused({"--diff-scale", "inf"}, "--diff-scale");
}

TEST(ParseOptions, MeshFlagsLandInOptions) {
    const Options o = parse_ok({"--shading", "gouraud", "--mesh", "torus", "--sphere-rings", "8",
                                "--sphere-segments", "9", "--torus-rings", "10", "--torus-segments",
                                "11", "--torus-radii", "0.5,0.2"});
    EXPECT_EQ(o.scene.shading, engine::Shading::kGouraud);
    EXPECT_EQ(o.scene.mesh.kind, engine::MeshKind::kTorus);
    EXPECT_EQ(o.scene.mesh.sphere_rings, 8);
    EXPECT_EQ(o.scene.mesh.sphere_segments, 9);
    EXPECT_EQ(o.scene.mesh.torus_rings, 10);
    EXPECT_EQ(o.scene.mesh.torus_segments, 11);
    EXPECT_EQ(o.scene.mesh.torus_major, 0.5);
    EXPECT_EQ(o.scene.mesh.torus_minor, 0.2);
    EXPECT_EQ(parse_ok({"--mesh", "sphere"}).scene.mesh.kind, engine::MeshKind::kSphere);
    EXPECT_EQ(parse_ok({"--mesh", "plane"}).scene.mesh.kind, engine::MeshKind::kPlane);
    EXPECT_EQ(parse_ok({"--mesh", "cube"}).scene.mesh.kind, engine::MeshKind::kCube);
    EXPECT_EQ(parse_ok({"--shading", "phong"}).scene.shading, engine::Shading::kPhong);
}

TEST(ParseOptions, ObjFileIsAnObjMesh) {
    const Options o = parse_ok({"--mesh", "models/model.obj"});
    EXPECT_EQ(o.scene.mesh.kind, engine::MeshKind::kObj);
    EXPECT_EQ(o.scene.mesh.obj_path, "models/model.obj");
}

TEST(ParseOptions, MaterialAndLightFlagsLandInOptions) {
    const Options o = parse_ok({"--ambient",
                                "0.2",
                                "--diffuse",
                                "0.7",
                                "--specular",
                                "0.9",
                                "--shininess",
                                "64",
                                "--object-color",
                                "0.1,0.2,0.3",
                                "--light-color",
                                "1,0.5,0",
                                "--light-pos",
                                "-1,2.5,3",
                                "--move-light",
                                "--light-speed",
                                "2",
                                "--no-lamp",
                                "--lamp-size",
                                "0.5"});
    EXPECT_EQ(o.scene.material.ambient, 0.2);
    EXPECT_EQ(o.scene.material.diffuse, 0.7);
    EXPECT_EQ(o.scene.material.specular, 0.9);
    EXPECT_EQ(o.scene.material.shininess, 64.0);
    EXPECT_EQ(o.scene.object_color, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(o.scene.light.color, glm::dvec3(1.0, 0.5, 0.0));
    EXPECT_EQ(o.scene.light.position, glm::dvec3(-1.0, 2.5, 3.0));
    EXPECT_TRUE(o.scene.light.moving);
    EXPECT_EQ(o.scene.light.speed, 2.0);
    EXPECT_FALSE(o.scene.light.draw_lamp);
    EXPECT_EQ(o.scene.light.lamp_size, 0.5);
}

TEST(ParseOptions, CameraAndTransformFlagsLandInOptions) {
    const Options o =
        parse_ok({"--camera-pos", "1,2,5", "--camera-target", "0,1,0", "--camera-up", "0,0,1",
                  "--fov", "60", "--near", "0.5", "--far", "50", "--translate", "1,-2,3",
                  "--rotate", "30:1,0,0", "--scale", "2,-1,0"});
    EXPECT_EQ(o.scene.camera.eye, glm::dvec3(1.0, 2.0, 5.0));
    EXPECT_EQ(o.scene.camera.target, glm::dvec3(0.0, 1.0, 0.0));
    EXPECT_EQ(o.scene.camera.up, glm::dvec3(0.0, 0.0, 1.0));
    EXPECT_EQ(o.scene.camera.fov_deg, 60.0);
    EXPECT_EQ(o.scene.camera.near_plane, 0.5);
    EXPECT_EQ(o.scene.camera.far_plane, 50.0);
    EXPECT_EQ(o.scene.transform.translate, glm::dvec3(1.0, -2.0, 3.0));
    EXPECT_EQ(o.scene.transform.rotate_deg, 30.0);
    EXPECT_EQ(o.scene.transform.rotate_axis, glm::dvec3(1.0, 0.0, 0.0));
    EXPECT_EQ(o.scene.transform.scale, glm::dvec3(2.0, -1.0, 0.0));  // singular, mirrored: legal
}

TEST(ParseOptions, SingleScaleIsUniform) {
    EXPECT_EQ(parse_ok({"--scale", "1.5"}).scene.transform.scale, glm::dvec3(1.5));
}

TEST(ParseOptions, EqualsFormAndLastRepeatWin) {
    EXPECT_EQ(parse_ok({"--ambient=0.3"}).scene.material.ambient, 0.3);
    EXPECT_EQ(parse_ok({"--ambient", "0.3", "--ambient", "0.4"}).scene.material.ambient, 0.4);
}

TEST(ParseOptions, ListGpusWinsOverFrames) {
    EXPECT_EQ(parse_ok({"--list-gpus"}).mode, Mode::kListGpus);
    EXPECT_EQ(parse_ok({"--frames", "3", "--list-gpus"}).mode, Mode::kListGpus);
}

TEST(ParseOptions, RefusesBadFrameCounts) {
    expect_refused({"--frames", "0"}, "--frames");
    expect_refused({"--frames", "-1"}, "--frames");
    expect_refused({"--frames", "abc"}, "--frames");
    expect_refused({"--frames", "2.5"}, "--frames");
    expect_refused({"--frames", "99999999999999999999"}, "--frames");
}

TEST(ParseOptions, RefusesUnknownFlagsAndArguments) {
    expect_refused({"--bogus"}, "unknown option '--bogus'");
    expect_refused({"-x"}, "unknown option '-x'");
    expect_refused({"stray"}, "unexpected argument 'stray'");
    expect_refused({"--ambient"}, "--ambient");  // missing value
    // CLI11 takes "--diffuse" as --ambient's value; the message must say so.
    expect_refused({"--ambient", "--diffuse", "1"}, "--ambient: '--diffuse' is not a number");
}

TEST(ParseOptions, RefusesMalformedVectorsNamingTheFlag) {
    for (const char* bad : {"1,2", "1,2,3,4", "a,b,c", "1,,2", "", "1,2,3,", "1;2;3"}) {
        expect_refused({"--light-color", bad}, "--light-color");
        expect_refused({"--camera-pos", bad}, "--camera-pos");
    }
    expect_refused({"--rotate", "30"}, "--rotate");
    expect_refused({"--rotate", "x:0,1,0"}, "--rotate");
    expect_refused({"--torus-radii", "0.3"}, "--torus-radii");
    expect_refused({"--scale", "1,2"}, "--scale");
}

TEST(ParseOptions, RefusesNumbersThatAreNotWhollyFiniteNumbers) {
    for (const char* bad : {"1.5x", "", "nan", "NaN", "inf", "-inf", "1e999", " 1", "0x10"}) {
        expect_refused({"--ambient", bad}, "--ambient");
    }
    expect_refused({"--light-pos", "1,nan,0"}, "--light-pos");
    expect_refused({"--translate", "inf,0,0"}, "--translate");
    expect_refused({"--ambient", "1.5x"}, "--ambient: '1.5x' is not a number");
}

TEST(ParseOptions, RefusesValuesThatValidateRejects) {
    expect_refused({"--shininess", "-1"}, "--shininess");
    expect_refused({"--ambient", "-0.5"}, "--ambient");
    expect_refused({"--light-color", "1,-1,1"}, "--light-color");
    expect_refused({"--fov", "180"}, "--fov");
    expect_refused({"--near", "0"}, "--near");
    expect_refused({"--far", "0.01"}, "--far");
    expect_refused({"--camera-target", "0,0,3"}, "--camera-target");
    expect_refused({"--camera-up", "0,0,1"}, "--camera-up");
    expect_refused({"--rotate", "45:0,0,0"}, "--rotate");
    expect_refused({"--fps", "0"}, "--fps");
    expect_refused({"--sphere-rings", "1"}, "--sphere-rings");
    expect_refused({"--torus-segments", "2"}, "--torus-segments");
    expect_refused({"--torus-radii", "0.3,0"}, "--torus-radii");
    expect_refused({"--lamp-size", "0"}, "--lamp-size");
    expect_refused({"--gpu", "-1"}, "--gpu");
}

TEST(ParseOptions, EngineErrorsAreWordedWithTheFlag) {
    // The engine says which parameter and which bound; the command line names its flag.
    const auto message = [](std::initializer_list<const char*> args) {
        const auto r = parse(args);
        return r ? std::string("accepted") : r.error().message;
    };
    EXPECT_EQ(message({"--shininess", "-1"}), "--shininess: must be a finite number >= 0, got -1");
    EXPECT_EQ(message({"--specular", "1e300", "--shininess", "4096"}),
              "--specular: must be a finite number in [0, 1e6], got 1e300");
    EXPECT_EQ(message({"--scale", "1e20"}),
              "--scale: must be three finite numbers in [-1e9, 1e9], got 1e20,1e20,1e20");
    // A flag that sets several parameters says which one the rule is about.
    EXPECT_EQ(message({"--size", "0x600"}), "--size: width must be an integer in 1..16384, got 0");
    EXPECT_EQ(message({"--torus-radii", "0.3,0"}),
              "--torus-radii: torus minor radius must be a finite number in (0, 1e6], got 0");
    EXPECT_EQ(message({"--rotate", "45:0,0,0"}),
              "--rotate: rotation axis must be non-zero, got 0,0,0");
    const auto r = parse({"--light-color", "1,2e6,1"});
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().param, engine::Param::kLightColor);
    EXPECT_EQ(r.error().limit, engine::limits::kMaxColor);
}

TEST(ParseOptions, EveryParameterTheEngineCanRefuseHasAFlag) {
    // Each scene parameter validate() can name, and the device ones, map to a flag.
    for (int i = static_cast<int>(engine::Param::kShading);
         i <= static_cast<int>(engine::Param::kValidation); ++i) {
        const auto param = static_cast<engine::Param>(i);
        EXPECT_TRUE(app::flag_of(param).starts_with("--")) << engine::param_name(param);
    }
}

TEST(ParseOptions, RefusesBadSizes) {
    for (const char* bad : {"0x600", "800x0", "800", "99999x1", "-1x600", "800x600x2", "axb"}) {
        expect_refused({"--size", bad}, "--size");
    }
    EXPECT_EQ(parse_ok({"--size", "16384x1"}).scene.width, 16384u);
}

TEST(ParseOptions, RefusesUnknownMeshAndShading) {
    expect_refused({"--mesh", "bogus"},
                   "--mesh: unknown mesh 'bogus' (expected cube, sphere, torus, plane, teapot or "
                   "a .obj file)");
    expect_refused({"--mesh", ".obj"}, "--mesh");
    expect_refused({"--shading", "facet"}, "--shading");
    expect_refused({"--out", ""}, "--out");
}

TEST(ParseOptions, PresentChoosesHowTheViewerReachesTheWindow) {
    EXPECT_EQ(parse_ok({}).present, app::PresentChoice::kAuto);
    EXPECT_EQ(parse_ok({"--present", "shm"}).present, app::PresentChoice::kShm);
    EXPECT_EQ(parse_ok({"--present", "SWAPCHAIN"}).present, app::PresentChoice::kSwapchain);
    EXPECT_EQ(parse_ok({"--present", "auto"}).present, app::PresentChoice::kAuto);
    expect_refused({"--present", "xshm"}, "--present: expected auto, swapchain or shm, got 'xshm'");
}

TEST(ParseOptions, VsyncOnIsRefusedWithMitShmWhichCannotWaitForTheMonitor) {
    EXPECT_FALSE(parse_ok({}).vsync.has_value()) << "unset: on for the swapchain";
    EXPECT_EQ(parse_ok({"--vsync", "off"}).vsync, false);
    EXPECT_EQ(parse_ok({"--present", "shm", "--vsync", "off"}).present, app::PresentChoice::kShm);
    EXPECT_EQ(parse_ok({"--present", "shm"}).present, app::PresentChoice::kShm);
    EXPECT_EQ(parse_ok({"--present", "swapchain", "--vsync", "on"}).vsync, true);
    expect_refused({"--present", "shm", "--vsync", "on"},
                   "--vsync: on needs --present swapchain or auto (MIT-SHM does not wait for the "
                   "monitor)");
    expect_refused({"--vsync", "on", "--present", "shm"}, "--vsync: on needs --present");
}

TEST(ParseOptions, HelpDocumentsEveryFlag) {
    const Options o = parse_ok({"--help"});
    EXPECT_EQ(o.mode, Mode::kHelp);
    for (const char* flag : {"--frames",       "--out",
                             "--shading",      "--mesh",
                             "--sphere-rings", "--sphere-segments",
                             "--torus-rings",  "--torus-segments",
                             "--torus-radii",  "--ambient",
                             "--diffuse",      "--specular",
                             "--shininess",    "--light-color",
                             "--object-color", "--light-pos",
                             "--move-light",   "--light-speed",
                             "--no-lamp",      "--lamp-size",
                             "--camera-pos",   "--camera-target",
                             "--camera-up",    "--fov",
                             "--near",         "--far",
                             "--translate",    "--rotate",
                             "--scale",        "--size",
                             "--clear-color",  "--srgb",
                             "--fps",          "--gpu",
                             "--list-gpus",    "--validation",
                             "--quiet",        "--help"}) {
        EXPECT_NE(o.help_text.find(flag), std::string::npos) << flag;
    }
    // Defaults are shown next to their flags.
    EXPECT_NE(o.help_text.find("800x600"), std::string::npos);
    EXPECT_NE(o.help_text.find("1,0.5,0.31"), std::string::npos);
    EXPECT_EQ(parse_ok({"-h"}).mode, Mode::kHelp);
}

TEST(ParseVec3, ParsesThreeFiniteNumbers) {
    const auto v = app::parse_vec3("--light-pos", "1,-2.5,3e2");
    ASSERT_TRUE(v.has_value()) << v.error().message;
    EXPECT_EQ(*v, glm::dvec3(1.0, -2.5, 300.0));
    const auto bad = app::parse_vec3("--light-pos", "1,2");
    ASSERT_FALSE(bad.has_value());
    EXPECT_TRUE(bad.error().message.starts_with("--light-pos: ")) << bad.error().message;
}

}  // namespace
