// tests/viewer/test_viewer_controls.cpp — every control of the viewer doing what a user expects,
// under Xvfb with real input (issue 11): the mesh list, Esc, the view beside the panel, the panel's
// edge and Tab, the light's motion, files, the stats, the content scale, --quit-after, and a window
// closed from outside. The harness is tests/support/viewer_session.h.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/support/viewer_frames.h"
#include "tests/support/viewer_session.h"

namespace {

using namespace vkshade_viewer_test;

TEST_F(ViewerSession, TheMeshListOpensListsEveryMeshAndChoosingSphereChangesTheImage) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const Image cube = view_image();
    click("mesh");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 1.0; }, 15000ms))
        << "the mesh list does not open";
    for (const char* mesh : {"cube", "sphere", "torus", "plane", "teapot"}) {
        EXPECT_TRUE(has_widget(std::string("mesh_item_") + mesh)) << mesh << " is not listed";
    }
    click("mesh_item_sphere");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms));
    // The cube's corner becomes background: the sphere is round.
    Image sphere;
    ASSERT_TRUE(wait_until(
        [&] {
            sphere = view_image();
            return sphere.width == cube.width && near(sphere.at(262, 162), 26, 26, 26, 2);
        },
        10000ms))
        << "choosing sphere did not change the image";
    EXPECT_FALSE(near(cube.at(262, 162), 26, 26, 26, 2));
    EXPECT_TRUE(coral_hue(sphere.at(400, 300)));
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, EscClosesAnOpenColourPickerFirstAndQuitsOnlyWhenNothingIsOpen) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    click("object_color_swatch");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 1.0; }, 15000ms))
        << "the colour picker did not open";
    key("Escape");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms))
        << "Esc did not close the picker";
    std::this_thread::sleep_for(1000ms);
    EXPECT_TRUE(viewer_.running()) << "Esc in the picker quit the viewer";
    expect_clean_exit("Escape");  // nothing open now: Esc quits
}

TEST_F(ViewerSession, AModelWiderThanTheViewIsNotCoveredByThePanel) {
    // Three units wide at the default camera: wider than the view, so it reaches both of its edges.
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--scale", "3,1,1"}));
    const auto check = [&](const std::string& size) {
        const Image view = view_image();
        ASSERT_GT(view.width, 0);
        EXPECT_TRUE(coral_hue(view.at(0, view.height / 2))) << size << ": the left edge";
        EXPECT_TRUE(coral_hue(view.at(view.width - 1, view.height / 2))) << size;
        // Every model pixel of the headless frame of the same scene and size is on screen.
        const Image frame = headless_frame(dir_ / size, {"--scale", "3,1,1", "--size", size});
        ASSERT_EQ(frame.width, view.width);
        EXPECT_EQ(model_pixels(view), model_pixels(frame)) << size;
        EXPECT_LE(max_diff(view, frame, 0, view.width), 1) << size;
    };
    check("800x600");
    // The window at 800x600: the view is what the panel leaves.
    sh("xdotool windowsize " + window_ + " 800 600");
    ASSERT_TRUE(
        wait_until([&] { return view_rect()[2] == 800 && window_image().width == 800; }, 10000ms));
    std::this_thread::sleep_for(500ms);
    const auto v = view_rect();
    check(std::to_string(v[2] - v[0]) + "x" + std::to_string(v[3] - v[1]));
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, FloatTargetsExistOnlyWhileSplitOrDifferenceIsShown) {
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--verbose"}));
    const int x0 = panel_right();
    Image before = window_image();
    key("c");  // split
    before = wait_for_change(before, x0);
    key("c");  // difference
    before = wait_for_change(before, x0);
    key("c");  // pair: the same compare view, its images remade at half the width
    before = wait_for_change(before, x0);
    key("c");  // terms: the same compare view, four images at half the width and height
    before = wait_for_change(before, x0);
    key("c");  // single again: the compare view and its targets go
    wait_for_change(before, x0);
    expect_clean_exit("Escape");
    const std::string out = read_file(dir_ / "viewer.out");
    const size_t at = out.find("vkshade: viewer made ");
    ASSERT_NE(at, std::string::npos) << out;
    int made = -1, freed = -1, targets = -1;
    ASSERT_EQ(std::sscanf(out.c_str() + at,
                          "vkshade: viewer made %d compare views (freed %d) with %d float targets",
                          &made, &freed, &targets),
              3)
        << out;
    EXPECT_EQ(made, 1) << "one compare view for split, difference and pair together";
    EXPECT_EQ(freed, 1) << "freed when single view came back";
    EXPECT_GE(targets, 2) << "Phong's and Gouraud's images";
}

TEST_F(ViewerSession, TheSingleViewMakesNoFloatTarget) {
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--verbose"}));
    key("g");
    wait_for_change(window_image(), panel_right());
    expect_clean_exit("Escape");
    const std::string out = read_file(dir_ / "viewer.out");
    EXPECT_NE(out.find("made 0 compare views (freed 0) with 0 float targets"), std::string::npos)
        << out;
}

// --shortcuts reaches the viewer: on (the default) its Phong cube takes the flat inputs, off it
// draws the plain pipeline; --verbose names the pipeline drawn last.
TEST_F(ViewerSession, ShortcutsOffDrawsThePlainPipeline) {
    for (const char* shortcuts : {"on", "off"}) {
        const fs::path out = dir_ / (std::string("shortcuts_") + shortcuts + ".out");
        const fs::path err = dir_ / (std::string("shortcuts_") + shortcuts + ".err");
        Child viewer({VKSHADE_BINARY, "--validation", "--quit-after", "20", "--vsync", "off",
                      "--move-light", "--verbose", "--shortcuts", shortcuts},
                     env(), out, err);
        ASSERT_TRUE(wait_until([&] { return !viewer.running(); }, 60000ms));
        EXPECT_EQ(viewer.exit_code(), 0) << read_file(err);
        const std::string want =
            std::string("vkshade: viewer drew with ") +
            (shortcuts == std::string("on") ? "phong[ambient+diffuse+specular, ccw, flat inputs]\n"
                                            : "phong[ambient+diffuse+specular, ccw]\n");
        EXPECT_NE(read_file(out).find(want), std::string::npos) << read_file(out);
        EXPECT_EQ(read_file(err), "");
    }
}

TEST_F(ViewerSession, QuitAfterDrawsNFramesAndPrintsTheCaptureSummary) {
    const fs::path out = dir_ / "quit.out";
    Child viewer({VKSHADE_BINARY, "--validation", "--quit-after", "120", "--vsync", "off",
                  "--move-light", "--verbose", "--out", (dir_ / "shots").string()},
                 env(), out, dir_ / "quit.err");
    ASSERT_TRUE(wait_until([&] { return !viewer.running(); }, 60000ms));
    EXPECT_EQ(viewer.exit_code(), 0) << read_file(dir_ / "quit.err");
    const std::string text = read_file(out);
    // "vkshade: 120 frames (phong, single view 800x600 in a WxH window, MODE present) | frame ms
    // median M, p95 P (GPU median G) | F frames/s" (sscanf, not std::regex: GCC 12's regex
    // warns under the sanitizer build's -O1).
    const size_t at = text.find("vkshade: 120 frames (phong, single view 800x600 in a ");
    ASSERT_NE(at, std::string::npos) << text;
    unsigned window_w = 0, window_h = 0;
    char mode[32] = {};
    double median = -1, p95 = -1, gpu = -1, rate = -1;
    ASSERT_EQ(std::sscanf(text.c_str() + at,
                          "vkshade: 120 frames (phong, single view 800x600 in a %ux%u window, "
                          "%31s present) | frame ms median %lf, p95 %lf (GPU median %lf) | %lf "
                          "frames/s",
                          &window_w, &window_h, mode, &median, &p95, &gpu, &rate),
              7)
        << text;
    EXPECT_EQ(window_h, 600u);
    EXPECT_GT(window_w, 800u) << "the view plus the panel";
    EXPECT_GT(median, 0.0);
    EXPECT_GE(p95, median);
    EXPECT_GT(gpu, 0.0);
    EXPECT_GT(rate, 0.0);
    EXPECT_EQ(read_file(dir_ / "quit.err"), "");
    // Frames drawn back to back refresh the panel's numbers 4 times a second, so its pixels are
    // reused in between (the panel cache's counter): far fewer redraws than frames.
    const size_t drawn_at = text.find("panel drawn ");
    ASSERT_NE(drawn_at, std::string::npos) << text;
    int drawn = -1, frames = -1;
    ASSERT_EQ(
        std::sscanf(text.c_str() + drawn_at, "panel drawn %d times in %d frames", &drawn, &frames),
        2);
    EXPECT_EQ(frames, 120);
    EXPECT_LE(drawn, 30) << text;
}

TEST_F(ViewerSession, AWindowClosedByAnotherClientEndsTheViewerWithExitCode0) {
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--move-light"}));
    sh("xdotool windowclose " + window_);
    ASSERT_TRUE(wait_until([&] { return !viewer_.running(); }, 15000ms));
    const std::string err = read_file(dir_ / "viewer.err");
    EXPECT_EQ(viewer_.exit_code(), 0) << err;
    EXPECT_EQ(err, "") << "no X error, no validation message";
}

TEST_F(ViewerSession, StoppingTheMovingLightLeavesItWhereItIs) {
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--move-light"}));
    std::this_thread::sleep_for(1500ms);  // well away from its start, t = 0
    key("space");
    std::this_thread::sleep_for(500ms);
    const Image stopped = window_image();
    std::this_thread::sleep_for(1000ms);
    EXPECT_LE(max_diff(window_image(), stopped, view_rect()[0], stopped.width), 0)
        << "the light still moves";
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    const auto doc = nlohmann::json::parse(read_file(dir_ / "shots" / "screenshot_0000.json"));
    const auto light = doc["scene"]["light"];
    EXPECT_FALSE(light["moving"].get<bool>());
    const double x = light["position"][0], y = light["position"][1], z = light["position"][2];
    // On the seed's orbit (x = 1 + 2 sin s, y = 1, z = 2 sin(s/2)), not back at (1.2, 1, 2).
    EXPECT_DOUBLE_EQ(y, 1.0);
    const double half = std::asin(std::clamp(z / 2.0, -1.0, 1.0));
    const double on_orbit =
        std::min(std::abs(x - (1.0 + 2.0 * std::sin(2.0 * half))),
                 std::abs(x - (1.0 + 2.0 * std::sin(2.0 * (std::numbers::pi - half)))));
    EXPECT_LT(on_orbit, 1e-6) << x << ", " << y << ", " << z;
    EXPECT_GT(std::abs(x - 1.2) + std::abs(z - 2.0), 0.01) << "it snapped back";
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, TheShadingComboDoesNothingInTheCompareViews) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const int x0 = panel_right();
    key("c");
    ASSERT_TRUE(
        wait_until([&] { return title().find("Phong | Gouraud") != std::string::npos; }, 15000ms));
    wait_for_change(window_image(), x0);
    click("shading");  // disabled: both modes are shown already
    std::this_thread::sleep_for(500ms);
    key("c");
    key("c");
    key("c");
    key("c");  // difference, pair, terms, single
    ASSERT_TRUE(wait_until([&] { return title() == "vkshade - Phong\n"; }, 15000ms)) << title();
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, AMovingLightAtSpeedZeroCostsNoCpu) {
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--move-light", "--light-speed", "0"}));
    std::this_thread::sleep_for(1000ms);
    const double cpu0 = cpu_seconds();
    const auto t0 = Clock::now();
    std::this_thread::sleep_for(3000ms);
    const double idle =
        (cpu_seconds() - cpu0) / std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("viewer CPU with the light moving at speed 0: %.2f %% of one core\n", idle * 100.0);
    EXPECT_LT(idle, 0.03) << "nothing changes, so nothing should be drawn";
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, LoadingASceneFileLeavesOutWhatItLeavesOutAsSceneDoes) {
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--specular", "0.9"}));
    const fs::path scene = dir_ / "shots" / "scene.json";
    fs::create_directories(scene.parent_path());
    std::ofstream(scene) << R"({"shading": "gouraud"})";
    click("scene_load");
    ASSERT_TRUE(wait_until([&] { return title().find("Gouraud") != std::string::npos; }, 15000ms))
        << read_file(dir_ / "viewer.err");
    click("scene_save");
    ASSERT_TRUE(wait_until(
        [&] { return read_file(dir_ / "viewer.out").find("saved scene") != std::string::npos; },
        5000ms));
    const auto doc = nlohmann::json::parse(read_file(scene));
    EXPECT_EQ(doc["material"]["specular"], 0.5) << "the default, not the 0.9 on screen before";
    EXPECT_EQ(doc["shading"], "gouraud");
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, TheStatsShowAGpuTimeAndNoStartUpOnceIdle) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    std::this_thread::sleep_for(1000ms);  // settled and asleep
    const double gpu = widget_value("shown_gpu_ms");
    const double cpu = widget_value("shown_cpu_ms");
    EXPECT_GT(gpu, 0.0) << "the GPU time of a finished frame, not 0.00 or '-'";
    EXPECT_LT(gpu, 1000.0);
    // A frame's own work: tens of milliseconds at most on a loaded machine, while start-up (device,
    // pipelines, fonts) takes hundreds.
    EXPECT_GT(cpu, 0.0);
    EXPECT_LT(cpu, 100.0);
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, NoControlIsClippedInAn800x600Window) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    sh("xdotool windowsize " + window_ + " 800 600");
    ASSERT_TRUE(wait_until([&] { return view_rect()[2] == 800; }, 10000ms));
    click("section_camera");  // the one section that starts closed
    ASSERT_TRUE(wait_until([&] { return has_widget("camera_pos"); }, 15000ms));
    std::this_thread::sleep_for(500ms);
    EXPECT_EQ(clipped_widgets(), std::vector<std::string>{});
    EXPECT_TRUE(coral(view_centre()));
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, ThePanelFollowsTheMonitorsContentScale) {
    // GLFW reads the content scale from Xft.dpi (the X resources); 144 dpi is a scale of 1.5.
    sh("xprop -root -f RESOURCE_MANAGER 8s -set RESOURCE_MANAGER 'Xft.dpi:\t144\n'");
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    EXPECT_DOUBLE_EQ(widget_value("ui_scale"), 1.5);
    const auto panel = widget("panel");
    EXPECT_NEAR(panel[2] - panel[0], 448, 2) << "1.5 times the 299 px panel";
    const auto view = view_rect();
    EXPECT_EQ(view[2] - view[0], 800) << "the view keeps the scene's size";
    EXPECT_EQ(clipped_widgets(), std::vector<std::string>{});
    expect_clean_exit("Escape");
}

int white_pixels(const Image& img) {
    int n = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            n += near(img.at(x, y), 255, 255, 255, 0);
        }
    }
    return n;
}

TEST_F(ViewerSession, TheLampCheckboxHidesTheLampAndTheCameraFieldsMoveTheCamera) {
    // The light between the camera and the cube: its lamp (white, the light's colour) in view.
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--light-pos", "0.6,0.5,1.6"}));
    Image before = view_image();
    ASSERT_GT(white_pixels(before), 100) << "the lamp is not in view";
    click("lamp");
    ASSERT_TRUE(wait_until([&] { return white_pixels(view_image()) == 0; }, 15000ms))
        << "the lamp checkbox did not hide the lamp";
    before = window_image();

    click("section_camera");
    ASSERT_TRUE(wait_until([&] { return has_widget("camera_pos"); }, 15000ms));
    std::this_thread::sleep_for(300ms);
    // Drag the eye's x field to the right: 0.01 per pixel.
    const auto eye = widget("camera_pos");
    const Geometry g = geometry();
    const int x = g.x + eye[0] + 20, y = g.y + (eye[1] + eye[3]) / 2;
    sh("xdotool mousemove " + std::to_string(x) + " " + std::to_string(y) +
       " sleep 0.3 mousedown 1 sleep 0.3 mousemove " + std::to_string(x + 60) + " " +
       std::to_string(y) + " sleep 0.3 mousemove " + std::to_string(x + 120) + " " +
       std::to_string(y) + " sleep 0.3 mouseup 1");
    wait_for_change(before, view_rect()[0]);
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    const auto doc = nlohmann::json::parse(read_file(dir_ / "shots" / "screenshot_0000.json"));
    EXPECT_GT(doc["scene"]["camera"]["eye"][0].get<double>(), 0.3) << doc["scene"]["camera"];
    EXPECT_FALSE(doc["scene"]["light"]["draw_lamp"].get<bool>());
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, ThePanelResizesByItsEdgeAndTabCollapsesIt) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const auto panel = widget("panel");
    drag_panel_edge(100);
    ASSERT_TRUE(wait_until([&] { return view_rect()[0] > panel[2] + 60; }, 15000ms))
        << "dragging the panel's edge did not widen it";
    EXPECT_TRUE(wait_until([&] { return coral(view_centre()); }, 15000ms))
        << "the cube follows the view's centre";
    move_to(view_rect()[2] - 20, 20);
    key("Tab");
    ASSERT_TRUE(wait_until([&] { return widget_value("panel_collapsed") == 1.0; }, 15000ms));
    ASSERT_TRUE(wait_until([&] { return view_rect()[0] < 60; }, 15000ms)) << view_rect()[0];
    EXPECT_TRUE(wait_until([&] { return coral(view_centre()); }, 15000ms));
    key("Tab");
    ASSERT_TRUE(wait_until([&] { return widget_value("panel_collapsed") == 0.0; }, 15000ms));
    expect_clean_exit("Escape");
}

}  // namespace

namespace {

using namespace vkshade_viewer_test;

TEST_F(ViewerSession, ValidationIsOnWithSynchronizationChecksWhenTheRunAsksForThem) {
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--verbose"}));
    expect_clean_exit("Escape");
    const std::string out = read_file(dir_ / "viewer.out");
    const char* sync = std::getenv("VKSHADE_SYNC_VALIDATION");
    // ctest's viewer_tests_sync_validation entry sets it; the plain entries do not.
    const std::string expected = sync != nullptr && std::string(sync) == "1"
                                     ? "vkshade: validation layer on, with synchronization "
                                       "validation\n"
                                     : "vkshade: validation layer on\n";
    EXPECT_NE(out.find(expected), std::string::npos) << out;
}

}  // namespace
