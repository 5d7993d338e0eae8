// tests/viewer/test_viewer_probe.cpp — the viewer's probe mode (key I, app/viewer/probe_window.h):
// a click on the object opens the probe window over the view and draws the arrows N, L, V and R
// from the clicked point, each in its colour; Esc leaves probe mode.
#include <cstdlib>
#include <string>

#include "tests/support/viewer_session.h"

namespace {

using namespace vkshade_viewer_test;

// The arrows' colours (app/viewer/probe_window.cpp).
struct ArrowColour {
    const char* label;
    Rgb rgb;
};
const ArrowColour kArrows[] = {{"N", {80, 255, 80}}, {"L", {255, 230, 60}}, {"R", {255, 90, 255}}};

bool near(const Rgb& a, const Rgb& b) {
    return std::abs(int(a.r) - int(b.r)) <= 40 && std::abs(int(a.g) - int(b.g)) <= 40 &&
           std::abs(int(a.b) - int(b.b)) <= 40;
}

TEST_F(ViewerSession, ProbeModeClickOpensTheProbeWindowAndDrawsTheArrows) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    EXPECT_EQ(widget_value("probe_mode"), 0.0);
    key("i");
    ASSERT_TRUE(wait_until([&] { return widget_value("probe_mode") == 1.0; }, 15000ms))
        << "I did not start probe mode";
    EXPECT_EQ(widget_value("probe_open"), 0.0) << "nothing probed yet";
    const Image before = window_image();
    // Left of the view's centre, on the cube's front face: N leans outwards on screen, L to the
    // light (up, right), R mirrored; V points at the eye, so it is drawn as the point itself.
    const auto view = view_rect();
    const int x = (view[0] + view[2]) / 2 - 100, y = (view[1] + view[3]) / 2 + 30;
    const Geometry g = geometry();
    sh("xdotool mousemove " + std::to_string(g.x + x) + " " + std::to_string(g.y + y) +
       " sleep 0.3 click 1");
    ASSERT_TRUE(wait_until(
        [&] { return widget_value("probe_open") == 1.0 && widget_value("probe_arrows") == 4.0; },
        20000ms))
        << "the click did not probe: " << read_file(dir_ / "viewer.err");
    ASSERT_TRUE(wait_until([&] { return has_widget("probe"); }, 10000ms));
    const Image shown = wait_for_change(before, panel_right());
    const auto window = widget("probe");
    EXPECT_GE(window[0], view[0]);
    EXPECT_LE(window[2], view[2]);
    EXPECT_GT(changed_fraction(shown, before, window[0], window[2], 8), 0.05)
        << "the probe window is not on screen";
    for (const ArrowColour& a : kArrows) {
        const auto tip = widget(std::string("probe_arrow_") + a.label);
        const int tx = (tip[0] + tip[2]) / 2, ty = (tip[1] + tip[3]) / 2;
        ASSERT_TRUE(tx > view[0] && tx < view[2] && ty > view[1] && ty < view[3]) << a.label;
        ASSERT_FALSE(tx >= window[0] && tx <= window[2] && ty >= window[1] && ty <= window[3])
            << a.label << "'s tip is under the window";
        const Rgb c = shown.at(tx, ty);
        EXPECT_TRUE(near(c, a.rgb)) << a.label << " at (" << tx << ", " << ty << ") is ("
                                    << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ")";
    }
    EXPECT_TRUE(has_widget("probe_arrow_V"));
    // Esc leaves probe mode and closes the window; the viewer keeps running.
    key("Escape");
    ASSERT_TRUE(wait_until(
        [&] { return widget_value("probe_mode") == 0.0 && widget_value("probe_open") == 0.0; },
        15000ms));
    ASSERT_NO_FATAL_FAILURE(expect_clean_exit("Escape"));
}

}  // namespace
