// tests/viewer/test_viewer_overlays.cpp — the panel's overlay controls under Xvfb
// (docs/overlays.md): the wireframe checkbox and the normals combo draw their lines over
// the view, in their colours, and take them away again. The harness is
// tests/support/viewer_session.h.
#include <string>
#include <thread>

#include "tests/support/viewer_session.h"

namespace {

using namespace vkshade_viewer_test;

/// Pixels of `img` within 2 levels of (r, g, b).
size_t pixels_near(const Image& img, int r, int g, int b) {
    size_t n = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            n += near(img.at(x, y), r, g, b, 2);
        }
    }
    return n;
}

size_t cyan(const Image& img) {
    return pixels_near(img, 0, 255, 255);
}
size_t magenta(const Image& img) {
    return pixels_near(img, 255, 0, 255);
}

class OverlayControls : public ViewerSession {
  protected:
    /// Opens the normals combo and picks `item` (normals_0 none, _1 vertex, _2 face).
    void choose_normals(const std::string& item) {
        click("normals");
        ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 1.0; }, 15000ms))
            << "the normals list does not open";
        click(item);
        ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms));
        std::this_thread::sleep_for(300ms);  // a click in the frame the list closes is lost
    }
};

TEST_F(OverlayControls, TheOverlayTogglesDrawTheirLinesOverTheViewAndTakeThemAway) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    click("section_camera");  // the overlays' row is in the camera section, which starts closed
    ASSERT_TRUE(wait_until([&] { return has_widget("wireframe"); }, 15000ms));
    const Image before = view_image();
    ASSERT_GT(before.width, 0);
    ASSERT_EQ(cyan(before), 0u);
    ASSERT_EQ(magenta(before), 0u);

    click("wireframe");
    ASSERT_TRUE(wait_until([&] { return cyan(view_image()) > 400; }, 15000ms))
        << "the wireframe checkbox drew no wireframe";
    choose_normals("normals_2");  // face
    ASSERT_TRUE(wait_until([&] { return magenta(view_image()) > 10; }, 15000ms))
        << "the face normals button drew no normals";
    const size_t face = magenta(view_image());
    choose_normals("normals_1");  // vertex
    ASSERT_TRUE(wait_until([&] { return magenta(view_image()) != face; }, 15000ms))
        << "the vertex normals are the face normals";

    click("wireframe");
    ASSERT_TRUE(wait_until([&] { return cyan(view_image()) == 0; }, 15000ms))
        << "turned off, the wireframe is still drawn";
    choose_normals("normals_0");  // none
    ASSERT_TRUE(wait_until([&] { return magenta(view_image()) == 0; }, 15000ms))
        << "turned off, the normals are still drawn";
    expect_clean_exit("Escape");
}

}  // namespace
