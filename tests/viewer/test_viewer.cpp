// tests/viewer/test_viewer.cpp — the desktop viewer as a user meets it: a real window under Xvfb,
// driven with real input through xdotool, seen through screenshots of the X screen (the harness is
// tests/support/viewer_session.h).
#include "tests/support/viewer_session.h"

// After the harness (which includes stb_image.h for its declarations): the implementation, once.
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

namespace {

using namespace vkshade_viewer_test;

TEST(ViewerWithoutDisplay, ExitsWithCode1AndOneLineSuggestingFrames) {
    const fs::path dir = fs::path(VKSHADE_TEST_OUTPUT_DIR) / "no_display";
    fs::create_directories(dir);
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        if (entry.rfind("DISPLAY=", 0) != 0 && entry.rfind("WAYLAND_DISPLAY=", 0) != 0) {
            env.push_back(entry);
        }
    }
    Child viewer({VKSHADE_BINARY, "--out", (dir / "shots").string()}, env, dir / "out.txt",
                 dir / "err.txt");
    ASSERT_TRUE(wait_until([&] { return !viewer.running(); }, 10000ms));
    EXPECT_EQ(viewer.exit_code(), 1);
    const std::string err = read_file(dir / "err.txt");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("display"), std::string::npos) << err;
    EXPECT_NE(err.find("--frames"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "shots"));
}

TEST_F(ViewerSession, KeysSwitchShadingAndF12SavesTheViewWithoutThePanel) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    EXPECT_NE(title().find("Phong"), std::string::npos) << title();
    const Image phong = window_image();
    const int x0 = panel_right();
    ASSERT_GT(phong.width, x0);
    // The panel is drawn: most of its rectangle is not the clear colour (26, 26, 26).
    const auto panel = widget("panel");
    int panel_pixels = 0, covered = 0;
    for (int y = panel[1]; y < panel[3]; y += 4) {
        for (int x = panel[0]; x < panel[2]; x += 4, ++panel_pixels) {
            covered += !near(phong.at(x, y), 26, 26, 26, 2);
        }
    }
    EXPECT_GT(covered, panel_pixels / 2) << "the ImGui panel is not on screen";
    // Away from the cube and the panel: the clear colour.
    EXPECT_TRUE(near(phong.at(phong.width - 10, 10), 26, 26, 26, 1));

    key("g");
    ASSERT_TRUE(wait_until([&] { return title().find("Gouraud") != std::string::npos; }, 5000ms));
    const Image gouraud = wait_for_change(phong, x0);
    // Gouraud interpolates the vertex colours across the front face: its highlight changes.
    EXPECT_GT(changed_fraction(gouraud, phong, x0, phong.width, 8), 0.01);
    EXPECT_TRUE(coral(gouraud.at(gouraud.width / 2, gouraud.height / 2)));

    key("p");
    ASSERT_TRUE(wait_until([&] { return title().find("Phong") != std::string::npos; }, 5000ms));
    const Image back = wait_for_change(gouraud, x0);
    // The same parameters draw the same pixels again (the panel's stats text excluded).
    EXPECT_LE(max_diff(back, phong, x0, phong.width), 1);

    key("F12");
    ASSERT_TRUE(wait_until(
        [&] { return read_file(dir_ / "viewer.out").find("saved") != std::string::npos; },
        10000ms));
    const Image shot = load_png(dir_ / "shots" / "screenshot_0000.png");
    ASSERT_EQ(shot.width, phong.width);
    ASSERT_EQ(shot.height, phong.height);
    // Without the overlay: where the panel is on screen, the PNG shows the clear colour.
    EXPECT_TRUE(near(shot.at(panel[0] + 20, panel[1] + 20), 26, 26, 26, 1));
    EXPECT_LE(max_diff(shot, phong, x0, phong.width), 1) << "the PNG is the view on screen";
    const auto doc = nlohmann::json::parse(read_file(dir_ / "shots" / "screenshot_0000.json"));
    EXPECT_EQ(doc["scene"]["shading"], "phong");
    EXPECT_EQ(doc["view"], "single");
    EXPECT_EQ(doc["scene"]["width"], phong.width);

    // The viewer's image is the capture's image for the same parameters (±1 LSB: both quantise
    // the same float values, one on the GPU, one on the CPU).
    const std::string size = std::to_string(phong.width) + "x" + std::to_string(phong.height);
    Child capture({VKSHADE_BINARY, "--frames", "1", "--quiet", "--size", size, "--out",
                   (dir_ / "capture").string()},
                  base_env(), dir_ / "capture.out", dir_ / "capture.err");
    ASSERT_TRUE(wait_until([&] { return !capture.running(); }, 30000ms));
    ASSERT_EQ(capture.exit_code(), 0) << read_file(dir_ / "capture.err");
    const Image headless = load_png(dir_ / "capture" / "frame_0000.png");
    ASSERT_EQ(headless.width, shot.width);
    EXPECT_LE(max_diff(headless, shot, 0, shot.width), 1);

    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, SliderLightResizeAndMinimiseWorkAndIdleCostsNoCpu) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const Image before = window_image();
    const int x0 = panel_right();
    const Rgb lit = before.at(before.width / 2, before.height / 2);

    // Drag the diffuse slider's handle past its left end: diffuse 0 leaves ambient + specular.
    const auto g = geometry();
    const auto diffuse = widget("diffuse");
    const int y = g.y + (diffuse[1] + diffuse[3]) / 2;
    // ImGui samples the cursor once per frame: each step waits for the viewer to draw.
    // The rectangle spans the slider's frame and its label; the frame starts at the left.
    const std::string at_right = std::to_string(g.x + diffuse[0] + 100) + " " + std::to_string(y);
    const std::string past_left = std::to_string(g.x + diffuse[0] - 30) + " " + std::to_string(y);
    sh("xdotool mousemove " + at_right + " sleep 0.3 mousedown 1 sleep 0.3 mousemove " +
       std::to_string(g.x + diffuse[0] + 40) + " " + std::to_string(y) + " sleep 0.3 mousemove " +
       past_left + " sleep 0.3 mouseup 1");
    const Image dark = wait_for_change(before, x0);
    const Rgb unlit = dark.at(dark.width / 2, dark.height / 2);
    EXPECT_LT(unlit.r, lit.r - 80) << "diffuse 0 must darken the face";
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    const auto doc = nlohmann::json::parse(read_file(dir_ / "shots" / "screenshot_0000.json"));
    EXPECT_EQ(doc["scene"]["material"]["diffuse"], 0.0);

    // "reset to defaults" brings the lit face back.
    const auto reset = widget("reset");
    sh("xdotool mousemove " + std::to_string(g.x + reset[0] + 20) + " " +
       std::to_string(g.y + (reset[1] + reset[3]) / 2) + " sleep 0.3 click 1");
    EXPECT_TRUE(wait_until([&] { return coral(centre()); }, 10000ms))
        << "reset did not restore diffuse";

    // Space starts the light's motion: frames keep changing without input.
    sh("xdotool mousemove " + std::to_string(g.x + g.width - 20) + " " + std::to_string(g.y + 20));
    key("space");
    Image first = wait_for_change(dark, x0);
    EXPECT_TRUE(wait_until(
        [&] { return changed_fraction(window_image(), first, x0, first.width, 8) > 0.001; },
        5000ms))
        << "the moving light does not animate";
    key("space");
    std::this_thread::sleep_for(500ms);

    // Idle: no input, no animation — the viewer sleeps in glfwWaitEvents.
    const double cpu0 = cpu_seconds();
    const auto t0 = Clock::now();
    std::this_thread::sleep_for(3000ms);
    const double idle =
        (cpu_seconds() - cpu0) / std::chrono::duration<double>(Clock::now() - t0).count();
    RecordProperty("idle_cpu_percent", std::to_string(idle * 100.0));
    std::printf("idle viewer CPU: %.2f %% of one core\n", idle * 100.0);
    EXPECT_LT(idle, 0.03) << "idle CPU use must be near zero";

    // Resize: the swapchain follows, the cube stays at the centre.
    sh("xdotool windowsize " + window_ + " 640 480");
    ASSERT_TRUE(wait_until(
        [&] {
            const auto gg = geometry();
            return gg.width == 640 && gg.height == 480;
        },
        5000ms));
    EXPECT_TRUE(wait_until([&] { return coral(centre()); }, 10000ms));
    for (int i = 0; i < 6; ++i) {  // a burst of resizes, as a user dragging the corner
        sh("xdotool windowsize " + window_ + " " + std::to_string(500 + 40 * i) + " " +
           std::to_string(400 + 20 * i));
    }
    ASSERT_TRUE(wait_until(
        [&] {
            const auto gg = geometry();
            return gg.width == 700 && gg.height == 500;
        },
        5000ms));
    EXPECT_TRUE(wait_until(
        [&] {
            const Image img = window_image();
            return img.width == 700 && coral(img.at(350, 250));
        },
        10000ms));

    // Minimise and restore.
    sh("xdotool windowminimize " + window_);
    ASSERT_TRUE(wait_until(
        [&] { return sh("xwininfo -id " + window_).find("IsUnMapped") != std::string::npos; },
        5000ms))
        << "the window manager did not minimise the window";
    const double cpu1 = cpu_seconds();
    std::this_thread::sleep_for(1000ms);
    EXPECT_LT(cpu_seconds() - cpu1, 0.05) << "a minimised viewer must not draw";
    EXPECT_TRUE(viewer_.running());
    activate();
    ASSERT_TRUE(wait_until(
        [&] { return sh("xwininfo -id " + window_).find("IsViewable") != std::string::npos; },
        5000ms));
    EXPECT_TRUE(wait_until([&] { return coral(centre()) || centre().r > 0; }, 10000ms));
    EXPECT_TRUE(wait_until(
        [&] {
            const Image img = window_image();
            return img.width == 700 && img.at(350, 250).r > 40;
        },
        10000ms));

    // The close request from the window manager (Alt+F4, as the title bar's close button).
    expect_clean_exit("alt+F4");
}

TEST_F(ViewerSession, CompareViewsShowPhongBesideGouraudAndTheirDifference) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const int x0 = panel_right();
    const Image phong = window_image();
    key("g");
    const Image gouraud = wait_for_change(phong, x0);
    key("p");
    wait_for_change(gouraud, x0);

    key("c");  // split view: Phong left of the line, Gouraud right of it
    ASSERT_TRUE(
        wait_until([&] { return title().find("Phong | Gouraud") != std::string::npos; }, 5000ms));
    const Image split = wait_for_change(phong, x0);
    const int mid = split.width / 2;
    // Left of the line: Phong's pixels; right of it: Gouraud's (the line and labels excluded).
    EXPECT_LE(max_diff(split.crop(0, 0, split.width, split.height - 40),
                       phong.crop(0, 0, split.width, split.height - 40), x0, mid - 3),
              1);
    EXPECT_LE(max_diff(split.crop(0, 0, split.width, split.height - 40),
                       gouraud.crop(0, 0, split.width, split.height - 40), mid + 3, split.width),
              1);

    key("c");  // difference view
    ASSERT_TRUE(
        wait_until([&] { return title().find("|Phong - Gouraud|") != std::string::npos; }, 5000ms));
    const Image diff = wait_for_change(split, x0);
    // Equal pixels are black; where the highlight differs the heat map is red or brighter.
    EXPECT_TRUE(near(diff.at(diff.width - 10, 10), 0, 0, 0, 0));
    int hot = 0;
    for (int yy = diff.height / 4; yy < 3 * diff.height / 4; ++yy) {
        for (int xx = x0; xx < diff.width; ++xx) {
            hot += diff.at(xx, yy).r > 100;
        }
    }
    EXPECT_GT(hot, 200) << "the difference of Phong and Gouraud must show on the cube";
    // The colour scale: black at its left end, white at its right end (bottom right corner).
    EXPECT_TRUE(near(diff.at(diff.width - 234, diff.height - 36), 0, 0, 0, 12));
    EXPECT_TRUE(near(diff.at(diff.width - 18, diff.height - 36), 255, 255, 255, 12));
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    const Image shot = load_png(dir_ / "shots" / "screenshot_0000.png");
    ASSERT_EQ(shot.width, diff.width);
    EXPECT_LE(max_diff(shot.crop(0, 0, shot.width, shot.height - 70),
                       diff.crop(0, 0, shot.width, shot.height - 70), x0, shot.width),
              1);

    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, SaveSceneWritesTheDrawnSceneAndLoadSceneReadsItBackOrShowsTheError) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    key("g");
    ASSERT_TRUE(wait_until([&] { return title().find("Gouraud") != std::string::npos; }, 5000ms));

    // The scene field starts at <--out>/scene.json.
    const fs::path scene = dir_ / "shots" / "scene.json";
    click("scene_save");
    ASSERT_TRUE(wait_until([&] { return fs::exists(scene); }, 10000ms))
        << read_file(dir_ / "viewer.err");
    auto doc = nlohmann::json::parse(read_file(scene));
    EXPECT_EQ(doc["shading"], "gouraud");
    EXPECT_EQ(doc["width"], geometry().width) << "the saved scene is the one drawn";

    // The same file, edited to Phong, comes back through "load scene".
    doc["shading"] = "phong";
    std::ofstream(scene) << doc.dump(2);
    click("scene_load");
    ASSERT_TRUE(wait_until([&] { return title().find("Phong") != std::string::npos; }, 5000ms))
        << read_file(dir_ / "viewer.err");

    // A file the reader refuses: its one-line error shows in red, the scene stays Phong.
    const auto panel = widget("panel");
    auto red_pixels = [&] {
        const Image img = window_image();
        int red = 0;
        for (int y = panel[1]; y < std::min(panel[3], img.height); ++y) {
            for (int x = panel[0]; x < std::min(panel[2], img.width); ++x) {
                red += near(img.at(x, y), 255, 89, 77, 40);  // ImVec4(1, 0.35, 0.3): the error
            }
        }
        return red;
    };
    const int red_before = red_pixels();
    std::ofstream(scene) << R"({"material": {"shinyness": 8}})";
    click("scene_load");
    ASSERT_TRUE(wait_until(
        [&] { return read_file(dir_ / "viewer.err").find("unknown key") != std::string::npos; },
        5000ms));
    EXPECT_TRUE(wait_until([&] { return red_pixels() > red_before + 500; }, 5000ms))
        << "the error is not shown in red in the panel";
    EXPECT_NE(title().find("Phong"), std::string::npos) << title();
    EXPECT_TRUE(coral(centre()));

    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, TheTwoSidedCheckboxReachesTheDrawnScene) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    click("two_sided");
    const fs::path scene = dir_ / "shots" / "scene.json";
    click("scene_save");
    ASSERT_TRUE(wait_until([&] { return fs::exists(scene); }, 10000ms))
        << read_file(dir_ / "viewer.err");
    EXPECT_EQ(nlohmann::json::parse(read_file(scene))["two_sided"], true);
    EXPECT_TRUE(coral(centre())) << "the closed cube looks the same from outside";
    expect_clean_exit("Escape");
}

}  // namespace
