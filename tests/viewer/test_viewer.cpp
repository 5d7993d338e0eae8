// tests/viewer/test_viewer.cpp — the desktop viewer as a user meets it: a real window under Xvfb,
// driven with real input through xdotool, seen through screenshots of the X screen (the harness is
// tests/support/viewer_session.h). The controls one by one are in test_viewer_controls.cpp.
#include "tests/support/viewer_session.h"

// After the harness (which includes stb_image.h for its declarations): the implementation, once.
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

namespace {

using namespace vkshade_viewer_test;

// The steps below take what they need of the session as arguments: its members are protected, so
// a free function reaches them only through the test body (lambdas where they are read again).

/// The xdotool command that drags the slider `r` (a widget rectangle; the window's client area at
/// `wx`, `wy`) from inside it to past its left end. ImGui samples the cursor once per frame: each
/// step waits for the viewer to draw. The rectangle spans the slider's frame and its label; the
/// frame starts at the left.
std::string drag_past_left_end(int wx, int wy, const std::array<int, 4>& r) {
    const int y = wy + (r[1] + r[3]) / 2;
    const auto at = [&](int dx) {
        return std::to_string(wx + r[0] + dx) + " " + std::to_string(y);
    };
    return "xdotool mousemove " + at(100) + " sleep 0.3 mousedown 1 sleep 0.3 mousemove " + at(40) +
           " sleep 0.3 mousemove " + at(-30) + " sleep 0.3 mouseup 1";
}

/// The share of one core the viewer's CPU time (from `cpu_seconds`) grows by over `span`.
template <class CpuSeconds>
double cpu_share_over(const CpuSeconds& cpu_seconds, std::chrono::milliseconds span) {
    const double cpu0 = cpu_seconds();
    const auto t0 = Clock::now();
    std::this_thread::sleep_for(span);
    return (cpu_seconds() - cpu0) / std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Waits (5 s) for `geometry` to report a client area of `width`x`height`.
template <class GetGeometry>
bool wait_for_size(const GetGeometry& geometry, int width, int height) {
    return wait_until(
        [&] {
            const auto gg = geometry();
            return gg.width == width && gg.height == height;
        },
        5000ms);
}

/// A burst of resizes, as a user dragging the corner: it ends at 700x500.
template <class Shell>
void resize_burst(const Shell& sh, const std::string& window) {
    for (int i = 0; i < 6; ++i) {
        sh("xdotool windowsize " + window + " " + std::to_string(500 + 40 * i) + " " +
           std::to_string(400 + 20 * i));
    }
}

/// Waits (5 s) for xwininfo to report `state` ("IsUnMapped", "IsViewable") for the window.
template <class Shell>
bool wait_for_map_state(const Shell& sh, const std::string& window, const std::string& state) {
    return wait_until([&] { return sh("xwininfo -id " + window).find(state) != std::string::npos; },
                      5000ms);
}

/// Idle: no input, no animation — the viewer sleeps in glfwWaitEvents.
template <class CpuSeconds>
void expect_idle_costs_no_cpu(const CpuSeconds& cpu_seconds) {
    const double idle = cpu_share_over(cpu_seconds, 3000ms);
    ::testing::Test::RecordProperty("idle_cpu_percent", std::to_string(idle * 100.0));
    std::printf("idle viewer CPU: %.2f %% of one core\n", idle * 100.0);
    EXPECT_LT(idle, 0.03) << "idle CPU use must be near zero";
}

/// Minimises the window: once the window manager has unmapped it, the viewer draws nothing.
template <class Shell, class CpuSeconds>
void expect_minimised_draws_nothing(const Shell& sh, const CpuSeconds& cpu_seconds,
                                    const std::string& window) {
    sh("xdotool windowminimize " + window);
    ASSERT_TRUE(wait_for_map_state(sh, window, "IsUnMapped"))
        << "the window manager did not minimise the window";
    const double cpu1 = cpu_seconds();
    std::this_thread::sleep_for(1000ms);
    EXPECT_LT(cpu_seconds() - cpu1, 0.05) << "a minimised viewer must not draw";
}

/// Most of the panel's rectangle is not the clear colour (26, 26, 26): the ImGui panel is drawn.
void expect_panel_drawn(const Image& window, const std::array<int, 4>& panel) {
    int panel_pixels = 0, covered = 0;
    for (int y = panel[1]; y < panel[3]; y += 4) {
        for (int x = panel[0]; x < panel[2]; x += 4, ++panel_pixels) {
            covered += !near(window.at(x, y), 26, 26, 26, 2);
        }
    }
    EXPECT_GT(covered, panel_pixels / 2) << "the ImGui panel is not on screen";
}

/// The viewer's image is the capture's image for the same parameters: the single view draws
/// straight into the 8-bit UNORM swapchain image, as --frames into its RGBA8 UNORM target.
void expect_capture_equals_view(const fs::path& dir, const std::vector<std::string>& env,
                                const Image& phong, const Image& shot) {
    Child capture({VKSHADE_BINARY, "--frames", "1", "--quiet", "--out", (dir / "capture").string()},
                  env, dir / "capture.out", dir / "capture.err");
    ASSERT_TRUE(wait_until([&] { return !capture.running(); }, 30000ms));
    ASSERT_EQ(capture.exit_code(), 0) << read_file(dir / "capture.err");
    const Image headless = load_png(dir / "capture" / "frame_0000.png");
    ASSERT_EQ(headless.width, shot.width);
    EXPECT_LE(max_diff(headless, phong, 0, phong.width), 1);
}

/// White label pixels in the band [h, bottom) within 100 pixels of the split line at `mid`
/// (the line itself left out).
int label_pixels(const Image& split, int mid, int h) {
    int label = 0;
    for (int yy = h; yy < split.height; ++yy) {
        for (int xx = mid - 100; xx < mid + 100; ++xx) {
            label += near(split.at(xx, yy), 255, 255, 255, 0) && std::abs(xx - mid) > 2;
        }
    }
    return label;
}

/// Pixels of the difference view's middle half whose red is above 100 (red or brighter).
int hot_pixels(const Image& diff) {
    int hot = 0;
    for (int yy = diff.height / 4; yy < 3 * diff.height / 4; ++yy) {
        for (int xx = 0; xx < diff.width; ++xx) {
            hot += diff.at(xx, yy).r > 100;
        }
    }
    return hot;
}

/// The colour scale (`bar`, in the window as the view `v`): black at its left end, white at its
/// right end, inside the view.
void expect_scale_bar(const Image& diff, const std::array<int, 4>& bar,
                      const std::array<int, 4>& v) {
    ASSERT_GT(bar[2], bar[0]);
    EXPECT_GE(bar[0], v[0]);
    EXPECT_LE(bar[2], v[2]);
    const int bar_y = (bar[1] + bar[3]) / 2 - v[1];
    EXPECT_TRUE(near(diff.at(bar[0] - v[0] + 1, bar_y), 0, 0, 0, 12));
    EXPECT_TRUE(near(diff.at(bar[2] - v[0] - 2, bar_y), 255, 255, 255, 12));
}

TEST(ViewerWithoutDisplay, ExitsWithCode1AndOneLineSuggestingFrames) {
    const fs::path dir = vkshade_test::test_dir("no_display");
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
    const auto view = view_rect();
    // The view is --size (800x600 by default), beside the panel.
    EXPECT_EQ(view[2] - view[0], 800);
    EXPECT_EQ(view[3] - view[1], 600);
    EXPECT_GE(view[0], widget("panel")[2]);
    const Image window = window_image();
    expect_panel_drawn(window, widget("panel"));
    const Image phong = view_image();
    ASSERT_EQ(phong.width, 800);
    // Away from the cube: the clear colour.
    EXPECT_TRUE(near(phong.at(phong.width - 10, 10), 26, 26, 26, 1));

    key("g");
    ASSERT_TRUE(wait_until([&] { return title().find("Gouraud") != std::string::npos; }, 5000ms));
    const Image gouraud_window = wait_for_change(window, view[0]);
    const Image gouraud = gouraud_window.crop(view[0], 0, 800, 600);
    // Gouraud interpolates the vertex colours across the front face: its highlight changes.
    EXPECT_GT(changed_fraction(gouraud, phong, 0, phong.width, 8), 0.01);
    EXPECT_TRUE(coral(gouraud.at(gouraud.width / 2, gouraud.height / 2)));

    key("p");
    ASSERT_TRUE(wait_until([&] { return title().find("Phong") != std::string::npos; }, 5000ms));
    wait_for_change(gouraud_window, view[0]);
    // The same parameters draw the same pixels again.
    EXPECT_LE(max_diff(view_image(), phong, 0, phong.width), 1);

    key("F12");
    ASSERT_TRUE(wait_until(
        [&] { return read_file(dir_ / "viewer.out").find("saved") != std::string::npos; },
        10000ms));
    const Image shot = load_png(dir_ / "shots" / "screenshot_0000.png");
    // The view alone, as on screen: no panel in it.
    ASSERT_EQ(shot.width, phong.width);
    ASSERT_EQ(shot.height, phong.height);
    EXPECT_LE(max_diff(shot, phong, 0, phong.width), 1) << "the PNG is the view on screen";
    const auto doc = nlohmann::json::parse(read_file(dir_ / "shots" / "screenshot_0000.json"));
    EXPECT_EQ(doc["scene"]["shading"], "phong");
    EXPECT_EQ(doc["view"], "single");
    EXPECT_EQ(doc["scene"]["width"], phong.width);
    ASSERT_NO_FATAL_FAILURE(expect_capture_equals_view(dir_, base_env(), phong, shot));

    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, SliderLightResizeAndMinimiseWorkAndIdleCostsNoCpu) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const auto shell = [&](const std::string& command) { return sh(command); };
    const auto window_geometry = [&] { return geometry(); };
    const auto viewer_cpu = [&] { return cpu_seconds(); };
    const Image before = window_image();
    const int x0 = panel_right();
    const Rgb lit = view_centre();

    // Drag the diffuse slider's handle past its left end: diffuse 0 leaves ambient + specular.
    const auto g = geometry();
    sh(drag_past_left_end(g.x, g.y, widget("diffuse")));
    const Image dark = wait_for_change(before, x0);
    const Rgb unlit = view_centre();
    EXPECT_LT(unlit.r, lit.r - 80) << "diffuse 0 must darken the face";
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    const auto doc = nlohmann::json::parse(read_file(dir_ / "shots" / "screenshot_0000.json"));
    EXPECT_EQ(doc["scene"]["material"]["diffuse"], 0.0);

    // "reset to defaults" brings the lit face back.
    click("reset");
    EXPECT_TRUE(wait_until([&] { return coral(view_centre()); }, 10000ms))
        << "reset did not restore diffuse";

    // Space starts the light's motion: frames keep changing without input.
    move_to(g.width - 20, 20);
    key("space");
    Image first = wait_for_change(dark, x0);
    EXPECT_TRUE(wait_until(
        [&] { return changed_fraction(window_image(), first, x0, first.width, 8) > 0.001; },
        5000ms))
        << "the moving light does not animate";
    key("space");
    std::this_thread::sleep_for(500ms);

    expect_idle_costs_no_cpu(viewer_cpu);

    // Resize: the swapchain follows, the cube stays at the centre of the view beside the panel
    // (lit from where Space stopped the light, so not the default's bright face).
    sh("xdotool windowsize " + window_ + " 640 480");
    ASSERT_TRUE(wait_for_size(window_geometry, 640, 480));
    EXPECT_TRUE(wait_until([&] { return coral_hue(view_centre()); }, 10000ms));
    resize_burst(shell, window_);
    ASSERT_TRUE(wait_for_size(window_geometry, 700, 500));
    EXPECT_TRUE(wait_until(
        [&] { return view_rect()[2] == 700 && view_rect()[3] == 500 && coral_hue(view_centre()); },
        10000ms));

    // Minimise and restore.
    ASSERT_NO_FATAL_FAILURE(expect_minimised_draws_nothing(shell, viewer_cpu, window_));
    EXPECT_TRUE(viewer_.running());
    activate();
    ASSERT_TRUE(wait_for_map_state(shell, window_, "IsViewable"));
    // Restored: the window is its size again and the lit cube is drawn at the view's centre.
    EXPECT_TRUE(wait_until([&] { return window_image().width == 700 && coral_hue(view_centre()); },
                           10000ms))
        << "after restoring, the cube is not drawn";

    // The close request from the window manager (Alt+F4, as the title bar's close button).
    expect_clean_exit("alt+F4");
}

TEST_F(ViewerSession, CompareViewsShowPhongBesideGouraudAndTheirDifference) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const int x0 = panel_right();
    const Image phong_window = window_image();
    const Image phong = view_image();
    key("g");
    const Image gouraud_window = wait_for_change(phong_window, x0);
    const Image gouraud = view_image();
    key("p");
    wait_for_change(gouraud_window, x0);

    key("c");  // split view: Phong left of the line, Gouraud right of it
    ASSERT_TRUE(
        wait_until([&] { return title().find("Phong | Gouraud") != std::string::npos; }, 5000ms));
    const Image split_window = wait_for_change(phong_window, x0);
    const Image split = view_image();
    const int mid = split.width / 2;
    // Left of the line: Phong's pixels; right of it: Gouraud's (the line and the labels at the
    // bottom excluded: 12 font pixels of height / 150 each, 8 % of the height; docs/views.md).
    const int h = split.height - split.height / 10;
    EXPECT_LE(
        max_diff(split.crop(0, 0, split.width, h), phong.crop(0, 0, split.width, h), 0, mid - 3),
        1);
    EXPECT_LE(max_diff(split.crop(0, 0, split.width, h), gouraud.crop(0, 0, split.width, h),
                       mid + 3, split.width),
              1);
    // The line and the labels are drawn: bright pixels on the line, text near the bottom.
    EXPECT_GT(split.at(mid, split.height / 2).r, 200);
    EXPECT_GT(label_pixels(split, mid, h), 50) << "the Phong / Gouraud labels";
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    // The PNG is the view as on screen, line and labels included (the same composite, headless).
    EXPECT_LE(max_diff(load_png(dir_ / "shots" / "screenshot_0000.png"), split, 0, split.width), 1);

    key("c");  // difference view
    ASSERT_TRUE(
        wait_until([&] { return title().find("|Phong - Gouraud|") != std::string::npos; }, 5000ms));
    wait_for_change(split_window, x0);
    const Image diff = view_image();
    // Equal pixels are black; where the highlight differs the heat map is red or brighter.
    EXPECT_TRUE(near(diff.at(diff.width - 10, 10), 0, 0, 0, 0));
    EXPECT_GT(hot_pixels(diff), 200) << "the difference of Phong and Gouraud must show on the cube";
    ASSERT_NO_FATAL_FAILURE(expect_scale_bar(diff, widget("scale_bar"), view_rect()));
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0001.json"); }, 10000ms));
    const Image shot = load_png(dir_ / "shots" / "screenshot_0001.png");
    ASSERT_EQ(shot.width, diff.width);
    EXPECT_LE(max_diff(shot, diff, 0, shot.width), 1) << "scale and numbers included";

    expect_clean_exit("Escape");
}

// `vkshade --frames 1 --view split|diff|pair` writes what F12 saves in the viewer's split,
// difference and pair views of the same scene: the same pixels, line, labels and scale included.
// With a mistake drawn, both show the mistake against the correct image.
class HeadlessViews : public ViewerSession, public ::testing::WithParamInterface<bool> {};

TEST_P(HeadlessViews, EqualTheViewersF12Screenshots) {
    std::vector<std::string> scene{"--mesh",  "sphere", "--shininess",  "20",
                                   "--split", "0.45",   "--diff-scale", "0.08"};
    const bool mistake = GetParam();
    if (mistake) {
        scene.insert(scene.end(), {"--mistake", "reflect-sign", "--shading", "gouraud"});
    }
    const std::string a = mistake ? "mistake" : "Phong", b = mistake ? "correct" : "Gouraud";
    std::vector<std::string> args = scene;
    args.insert(args.end(), {"--view", "split"});  // the viewer starts in the --view too
    ASSERT_NO_FATAL_FAILURE(start_viewer(args));
    ASSERT_TRUE(
        wait_until([&] { return title().find(a + " | " + b) != std::string::npos; }, 5000ms));
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    key("c");  // difference view
    ASSERT_TRUE(wait_until(
        [&] { return title().find("|" + a + " - " + b + "|") != std::string::npos; }, 5000ms));
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0001.json"); }, 10000ms));
    key("c");  // pair view
    ASSERT_TRUE(wait_until(
        [&] { return title().find(a + " and " + b + " side by side") != std::string::npos; },
        5000ms));
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0002.json"); }, 10000ms));
    for (const auto& [view, shot] :
         {std::pair<std::string, std::string>{"split", "screenshot_0000.png"},
          std::pair<std::string, std::string>{"diff", "screenshot_0001.png"},
          std::pair<std::string, std::string>{"pair", "screenshot_0002.png"}}) {
        std::vector<std::string> capture{VKSHADE_BINARY, "--frames", "1",
                                         "--validation", "--quiet",  "--view",
                                         view,           "--out",    (dir_ / view).string()};
        capture.insert(capture.end(), scene.begin(), scene.end());
        Child run(capture, base_env(), dir_ / (view + ".out"), dir_ / (view + ".err"));
        ASSERT_TRUE(wait_until([&] { return !run.running(); }, 60000ms));
        ASSERT_EQ(run.exit_code(), 0) << read_file(dir_ / (view + ".err"));
        const Image headless = load_png(dir_ / view / "frame_0000.png");
        const Image viewer = load_png(dir_ / "shots" / shot);
        ASSERT_EQ(headless.width, viewer.width) << view;
        ASSERT_EQ(headless.height, viewer.height) << view;
        ASSERT_EQ(headless.width, 800) << "the view is --size";
        EXPECT_EQ(max_diff(headless, viewer, 0, headless.width), 0) << view;
    }
    expect_clean_exit("Escape");
}

INSTANTIATE_TEST_SUITE_P(PhongAndGouraudOrAMistake, HeadlessViews, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "Mistake" : "Shadings"; });

// The view selector's "pair": two whole views of the cube, Phong left and Gouraud right, each at
// the view's aspect in half its width between black bars, labelled below; F12 saves them.
TEST_F(ViewerSession, ThePairButtonShowsAWholePhongViewBesideAWholeGouraudView) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const int x0 = panel_right();
    const Image single_window = window_image();
    click("view_mode");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 1.0; }, 15000ms))
        << "the view list does not open";
    click("view_item_pair");
    ASSERT_TRUE(
        wait_until([&] { return title().find("side by side") != std::string::npos; }, 5000ms))
        << title();
    wait_for_change(single_window, x0);
    const Image pair = view_image();
    ASSERT_GT(pair.width, 100);
    // engine/view/pair_layout.h: half the width, the view's aspect, centred vertically.
    const int w = pair.width / 2;
    const int h = int(std::lround(double(w) * pair.height / pair.width));
    const int y0 = (pair.height - h) / 2;
    const Image left = pair.crop(0, y0, w, h), right = pair.crop(pair.width - w, y0, w, h);
    EXPECT_TRUE(coral(left.at(w / 2, h / 2))) << "the cube at the centre of the Phong view";
    EXPECT_TRUE(coral(right.at(w / 2, h / 2))) << "the cube at the centre of the Gouraud view";
    EXPECT_GT(max_diff(left, right, 0, w), 20) << "Phong and Gouraud differ on the front face";
    EXPECT_TRUE(near(pair.at(pair.width / 4, y0 / 2), 0, 0, 0, 0)) << "the bar above";
    int label = 0;  // white text in the bar below the images
    for (int y = y0 + h; y < pair.height; ++y) {
        for (int x = 0; x < pair.width; ++x) {
            label += near(pair.at(x, y), 255, 255, 255, 0);
        }
    }
    EXPECT_GT(label, 100) << "the Phong and Gouraud labels";
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    EXPECT_LE(max_diff(load_png(dir_ / "shots" / "screenshot_0000.png"), pair, 0, pair.width), 1);
    EXPECT_NE(read_file(dir_ / "shots" / "screenshot_0000.json").find("\"view\": \"pair\""),
              std::string::npos);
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
    const auto view = view_rect();
    EXPECT_EQ(doc["width"], view[2] - view[0]) << "the saved scene is the one drawn";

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
    EXPECT_TRUE(coral(view_centre()));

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
    EXPECT_TRUE(coral(view_centre())) << "the closed cube looks the same from outside";
    expect_clean_exit("Escape");
}

TEST_F(ViewerSession, TheMistakeComboListsEveryMistakeAndTheChoiceReachesTheDrawnScene) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const Rgb before = view_centre();
    click("mistake");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 1.0; }, 15000ms))
        << "the mistake list does not open";
    for (const char* mistake :
         {"none", "model-matrix-normals", "no-renormalize", "unclamped-diffuse", "specular-behind",
          "reflect-sign", "gouraud-specular-only-vertices", "gamma-twice", "view-space-mix"}) {
        EXPECT_TRUE(has_widget(std::string("mistake_item_") + mistake)) << mistake;
    }
    // view-space-mix shows in the default scene: the light seems 3 units further along +Z, so
    // the front face is lit more head-on, brighter.
    click("mistake_item_view-space-mix");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms));
    EXPECT_TRUE(
        wait_until([&] { return !near(view_centre(), before.r, before.g, before.b, 4); }, 10000ms))
        << "choosing view-space-mix did not change the image";
    const fs::path scene = dir_ / "shots" / "scene.json";
    click("scene_save");
    ASSERT_TRUE(wait_until([&] { return fs::exists(scene); }, 10000ms))
        << read_file(dir_ / "viewer.err");
    EXPECT_EQ(nlohmann::json::parse(read_file(scene))["mistake"], "view-space-mix");
    expect_clean_exit("Escape");
}

}  // namespace
