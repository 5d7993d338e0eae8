// tests/viewer/test_viewer_present.cpp — the two ways the viewer's frames reach the window
// (`--present`, app/viewer/shm_present.h): a swapchain, and X11 MIT-SHM for a CPU device on a
// server without DRI3. Xvfb is such a server and lavapipe such a device, so here `auto` with
// --vsync off must choose MIT-SHM; both paths must show exactly the headless frame, survive a
// resize and a window destroyed from outside, keep the panel's pixels right across a popup, show
// the same window as the panel is resized and a popup spans panel and view, and the same window
// with `--shortcuts off` (no panel kept between frames), with validation on and no message.
#include <cstdio>
#include <map>

#include "tests/support/viewer_frames.h"
#include "tests/support/viewer_session.h"

namespace {

using namespace vkshade_viewer_test;

/// The MODE of the --quit-after summary "... in a WxH window, MODE present) | ...".
std::string present_mode_of(const std::string& summary) {
    const size_t at = summary.find(" window, ");
    const size_t end = summary.find(" present)", at);
    if (at == std::string::npos || end == std::string::npos) {
        return "";
    }
    return summary.substr(at + 9, end - at - 9);
}

class PresentPaths : public ViewerSession {
  protected:
    /// The viewer's --quit-after summary's present mode for `flags` (30 frames back to back).
    std::string quit_after_mode(const std::string& name, const std::vector<std::string>& flags) {
        std::vector<std::string> args{
            VKSHADE_BINARY, "--validation", "--quit-after",           "30",
            "--move-light", "--out",        (dir_ / "shots").string()};
        args.insert(args.end(), flags.begin(), flags.end());
        const fs::path out = dir_ / (name + ".out");
        const fs::path err = dir_ / (name + ".err");
        Child viewer(args, env(), out, err);
        EXPECT_TRUE(wait_until([&] { return !viewer.running(); }, 60000ms)) << name;
        EXPECT_EQ(viewer.exit_code(), 0) << name << ": " << read_file(err);
        EXPECT_EQ(read_file(err), "") << name << ": no X error, no validation message";
        return present_mode_of(read_file(out));
    }

    /// The 3D view equals the headless frame of the same scene at the view's size: every pixel
    /// within 1 of 255 (the window pass and the capture draw the same pipelines; 1 allows for the
    /// swapchain's format conversion), the same model pixels.
    void expect_view_is_the_headless_frame(const std::string& what) {
        const auto v = view_rect();
        const std::string size = std::to_string(v[2] - v[0]) + "x" + std::to_string(v[3] - v[1]);
        const Image view = view_image();
        const Image frame = headless_frame(dir_ / (what + "_" + size), {"--size", size});
        ASSERT_EQ(frame.width, view.width) << what;
        ASSERT_EQ(frame.height, view.height) << what;
        EXPECT_GT(model_pixels(frame), 1000u) << what << ": the cube is in the frame";
        EXPECT_EQ(model_pixels(view), model_pixels(frame)) << what << " at " << size;
        EXPECT_LE(max_diff(view, frame, 0, view.width), 1) << what << " at " << size;
    }
};

TEST_F(PresentPaths, AutoChoosesMitShmForLavapipeOnXvfbOnlyWithVsyncOff) {
    EXPECT_EQ(quit_after_mode("auto_off", {"--vsync", "off"}), "mit-shm");
    const std::string fifo = quit_after_mode("auto_on", {"--vsync", "on"});
    EXPECT_NE(fifo, "mit-shm") << "only the swapchain waits for the monitor";
    EXPECT_FALSE(fifo.empty());
    const std::string swapchain =
        quit_after_mode("swapchain", {"--present", "swapchain", "--vsync", "off"});
    EXPECT_NE(swapchain, "mit-shm");
    EXPECT_FALSE(swapchain.empty());
    EXPECT_EQ(quit_after_mode("shm", {"--present", "shm"}), "mit-shm")
        << "asked for without --vsync, MIT-SHM is used (--vsync on is refused with it)";
}

TEST_F(PresentPaths, BothPathsShowTheHeadlessFrameBeforeAndAfterAResize) {
    for (const std::string path : {"shm", "swapchain"}) {
        SCOPED_TRACE(path);
        ASSERT_NO_FATAL_FAILURE(start_viewer({"--present", path, "--vsync", "off"}));
        expect_view_is_the_headless_frame(path);
        // New images of the new size (ShmPresenter's segments, or a new swapchain).
        sh("xdotool windowsize " + window_ + " 1000 520");
        ASSERT_TRUE(wait_until(
            [&] {
                const auto v = view_rect();
                return v[3] - v[1] == 520 && window_image().width == 1000 &&
                       coral_hue(view_centre());
            },
            15000ms));
        std::this_thread::sleep_for(500ms);  // the last frame of the new size is on screen
        expect_view_is_the_headless_frame(path + "_resized");
        expect_clean_exit("Escape");
    }
}

// The colour picker reaches over the view, so ImGui draws straight into the window while it is
// open; once it closes, the panel kept between frames (in the MIT-SHM image itself, or in the
// swapchain path's own image) must be the panel as it was, with nothing of the picker left in it.
TEST_F(PresentPaths, APopupOverThePanelAndTheViewLeavesNoTraceInThePanelOnEitherPath) {
    for (const std::string path : {"shm", "swapchain"}) {
        SCOPED_TRACE(path);
        ASSERT_NO_FATAL_FAILURE(start_viewer({"--present", path, "--vsync", "off"}));
        const auto panel = widget("panel");
        const auto view = view_rect();
        // From the panel's top to the camera header: the material and light sections, which
        // show no live numbers while the light stands still.
        const int rows = widget("section_camera")[1] - panel[1];
        ASSERT_GT(rows, 100);
        const auto panel_top = [&] {
            move_to(view[2] - 4, view[3] - 4);  // the pointer over no control
            std::this_thread::sleep_for(500ms);
            return window_image().crop(panel[0], panel[1], panel[2] - panel[0], rows);
        };
        const Image before = panel_top();
        const Image view_before = view_image();
        click("object_color_swatch");
        ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 1.0; }, 15000ms))
            << "the colour picker did not open";
        std::this_thread::sleep_for(500ms);
        const Image open_panel = window_image().crop(panel[0], panel[1], panel[2] - panel[0], rows);
        EXPECT_GT(max_diff(open_panel, before, 0, before.width), 0)
            << "the picker covers the panel";
        EXPECT_GT(max_diff(view_image(), view_before, 0, view_before.width), 0)
            << "the picker reaches over the view";
        key("Escape");
        ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms));
        const Image after = panel_top();
        ASSERT_EQ(after.width, before.width);
        EXPECT_EQ(max_diff(after, before, 0, before.width), 0) << "the picker left pixels behind";
        EXPECT_LE(max_diff(view_image(), view_before, 0, view_before.width), 0);
        expect_clean_exit("Escape");
    }
}

// MIT-SHM keeps the panel in the window's image and redraws only the view while the panel is
// unchanged; the swapchain path copies the panel from an image of its own. What the window shows
// must not tell the paths apart: the same pixels (within 1, the swapchain's conversion) at the
// start, after the panel's edge is dragged (a narrower view), and with the colour picker open
// across the panel's edge (ImGui drawing over panel and view at once).
TEST_F(PresentPaths, BothPathsShowTheSameWindowAsThePanelWidensAndAPopupSpansPanelAndView) {
    std::map<std::string, std::vector<Image>> shown;
    for (const std::string path : {"shm", "swapchain"}) {
        SCOPED_TRACE(path);
        ASSERT_NO_FATAL_FAILURE(start_viewer({"--present", path, "--vsync", "off"}));
        const auto settled = [&] {
            std::this_thread::sleep_for(700ms);
            return window_image();
        };
        const auto view = view_rect();
        move_to(view[2] - 4, view[3] - 4);  // the pointer over no control
        shown[path].push_back(settled());
        const auto panel = widget("panel");
        drag_panel_edge(120);
        ASSERT_TRUE(wait_until([&] { return view_rect()[0] > panel[2] + 60; }, 15000ms))
            << "dragging the panel's edge did not widen it";
        move_to(view[2] - 4, view[3] - 4);
        shown[path].push_back(settled());
        click("object_color_swatch");
        ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 1.0; }, 15000ms))
            << "the colour picker did not open";
        shown[path].push_back(settled());
        const std::vector<Image>& steps = shown[path];
        EXPECT_GT(max_diff(steps[2], steps[1], view_rect()[0], steps[1].width), 0)
            << "the picker reaches over the view";
        key("Escape");  // closes the picker; the next one quits
        ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms));
        expect_clean_exit("Escape");
    }
    const char* steps[] = {"at the start", "the panel widened", "the picker open"};
    for (size_t i = 0; i < 3; ++i) {
        const Image& shm = shown["shm"].at(i);
        const Image& swapchain = shown["swapchain"].at(i);
        ASSERT_EQ(shm.width, swapchain.width) << steps[i];
        ASSERT_EQ(shm.height, swapchain.height) << steps[i];
        EXPECT_LE(max_diff(shm, swapchain, 0, shm.width), 1) << steps[i];
    }
}

// Keeping the panel's pixels between frames is one of the throughput shortcuts: with
// `--shortcuts off` ImGui draws the panel into every frame (the kept panel is never drawn, as
// --verbose counts), and the window is the same, pixel for pixel, on both paths. (Gouraud: the
// flat inputs, the other shortcut the window takes, are Phong's, and the panel names the
// pipeline drawn, so a Phong window differs in that label.)
TEST_F(PresentPaths, ShortcutsOffDrawsThePanelIntoEveryFrameToTheSameWindow) {
    std::map<std::string, Image> shown;
    for (const std::string path : {"shm", "swapchain"}) {
        for (const std::string shortcuts : {"on", "off"}) {
            SCOPED_TRACE(path + ", --shortcuts " + shortcuts);
            ASSERT_NO_FATAL_FAILURE(
                start_viewer({"--present", path, "--vsync", "off", "--shortcuts", shortcuts,
                              "--verbose", "--shading", "gouraud"}));
            const auto view = view_rect();
            move_to(view[2] - 4, view[3] - 4);  // the pointer over no control
            std::this_thread::sleep_for(700ms);
            shown[path + shortcuts] = window_image();
            expect_clean_exit("Escape");
            // "vkshade: viewer made ...; panel drawn N times in M frames"
            const std::string out = read_file(dir_ / "viewer.out");
            const size_t at = out.find("panel drawn ");
            ASSERT_NE(at, std::string::npos) << out;
            unsigned long long kept = 0;
            ASSERT_EQ(std::sscanf(out.c_str() + at, "panel drawn %llu times", &kept), 1) << out;
            if (shortcuts == "on") {
                EXPECT_GE(kept, 1u) << "the panel is kept between frames";
            } else {
                EXPECT_EQ(kept, 0u) << "no panel is kept with --shortcuts off";
            }
        }
        const Image& on = shown[path + "on"];
        const Image& off = shown[path + "off"];
        ASSERT_EQ(on.width, off.width) << path;
        ASSERT_EQ(on.height, off.height) << path;
        EXPECT_EQ(max_diff(on, off, 0, on.width), 0) << path;
    }
}

TEST_F(PresentPaths, AWindowClosedByAnotherClientWhilePresentingThroughMitShmExitsWith0) {
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--present", "shm", "--vsync", "off", "--move-light"}));
    sh("xdotool windowclose " + window_);
    ASSERT_TRUE(wait_until([&] { return !viewer_.running(); }, 15000ms));
    const std::string err = read_file(dir_ / "viewer.err");
    EXPECT_EQ(viewer_.exit_code(), 0) << err;
    EXPECT_EQ(err, "") << "no X error (the put into the destroyed window), no validation message";
}

}  // namespace
