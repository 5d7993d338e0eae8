// tests/viewer/test_viewer_terms.cpp — the panel's "Terms" row under Xvfb (issue 23.1): each
// toggle removes its term from the picture and puts it back, the formulas are shown beside the
// sliders, and a screenshot's scene records the terms drawn. The harness is
// tests/support/viewer_session.h.
#include "tests/support/viewer_session.h"

namespace {

using namespace vkshade_viewer_test;

TEST_F(ViewerSession, TogglingATermChangesThePictureAndTheScene) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    for (const char* name : {"terms_ambient", "terms_diffuse", "terms_specular", "formulas"}) {
        ASSERT_TRUE(has_widget(name)) << name << " is not in the panel";
    }
    EXPECT_FALSE(has_widget("formula_ambient")) << "the formulas start closed";
    click("formulas");
    for (const char* name : {"formula_ambient", "formula_diffuse", "formula_specular"}) {
        ASSERT_TRUE(wait_until([&] { return has_widget(name); }, 15000ms))
            << name << " is not shown when the formulas are opened";
    }
    ASSERT_TRUE(coral(view_centre())) << "the lit front face at the centre";
    // Diffuse and specular off: the front face is the ambient term alone, k_a x light x object
    // colour = (0.1, 0.05, 0.031), 8 bits (26, 13, 8); the background is (26, 26, 26).
    Image before = window_image();
    click("terms_diffuse");
    before = wait_for_change(before, panel_right());
    const Rgb no_diffuse = view_centre();
    EXPECT_FALSE(coral(no_diffuse)) << "diffuse off still lights the centre: " << no_diffuse.r
                                    << "," << no_diffuse.g << "," << no_diffuse.b;
    click("terms_specular");
    ASSERT_TRUE(wait_until([&] { return near(view_centre(), 26, 13, 8, 2); }, 15000ms))
        << "the centre is not the ambient term alone: " << view_centre().r << "," << view_centre().g
        << "," << view_centre().b;
    // The last term drawn cannot be turned off: clicking it changes nothing.
    click("terms_ambient");
    std::this_thread::sleep_for(1000ms);
    EXPECT_TRUE(near(view_centre(), 26, 13, 8, 2)) << "ambient was turned off";
    // Diffuse back on: lit again.
    click("terms_diffuse");
    ASSERT_TRUE(wait_until([&] { return coral(view_centre()); }, 15000ms))
        << "turning diffuse back on did not light the face";
    key("F12");
    ASSERT_TRUE(
        wait_until([&] { return fs::exists(dir_ / "shots" / "screenshot_0000.json"); }, 10000ms));
    const auto doc = nlohmann::json::parse(read_file(dir_ / "shots" / "screenshot_0000.json"));
    EXPECT_EQ(doc["scene"]["terms"], nlohmann::json::array({"ambient", "diffuse"}))
        << doc["scene"]["terms"];
    expect_clean_exit("Escape");
}

}  // namespace
