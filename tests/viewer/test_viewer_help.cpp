// tests/viewer/test_viewer_help.cpp — the viewer's help (F1, the panel's "?"): it opens over the
// view and lists every row of the key table the input handler dispatches through
// (app/viewer/key_table.h), so no key is missing from it; the table and the manual agree.
#include <algorithm>
#include <set>
#include <string>

#include "app/viewer/key_table.h"
#include "tests/support/viewer_session.h"

namespace {

using namespace vkshade_viewer_test;

const fs::path kSource = VKSHADE_SOURCE_DIR;

TEST(KeyTable, TheInputHandlerBindsNoKeyOutsideTheTable) {
    // viewer_input.cpp names no key code: every key it handles comes from key_action().
    const std::string handler = read_file(kSource / "app/viewer/viewer_input.cpp");
    ASSERT_FALSE(handler.empty());
    EXPECT_EQ(handler.find("GLFW_KEY_"), std::string::npos)
        << "a key bound outside app/viewer/key_table.cpp would be missing from the help";
    EXPECT_NE(handler.find("key_action(key)"), std::string::npos);
}

TEST(KeyTable, EachKeyAndActionOnceAndEveryKeyInTheManual) {
    std::set<int> keys;
    std::set<viewer::KeyAction> actions;
    const std::string manual = read_file(kSource / "docs/viewer.md");
    for (const viewer::KeyBinding& k : viewer::key_bindings()) {
        EXPECT_TRUE(keys.insert(k.key).second) << k.name << " is bound twice";
        EXPECT_TRUE(actions.insert(k.action).second) << k.name << ": its action has two keys";
        EXPECT_EQ(viewer::key_action(k.key), k.action) << k.name;
        EXPECT_FALSE(k.what.empty()) << k.name;
        EXPECT_NE(manual.find("| `" + std::string(k.name) + "` |"), std::string::npos)
            << k.name << " has no row in docs/viewer.md";
    }
    EXPECT_EQ(actions.size(), size_t(viewer::KeyAction::kToggleHelp) + 1)
        << "an action with no key";
    for (const viewer::MouseBinding& m : viewer::mouse_bindings()) {
        EXPECT_NE(manual.find("| " + std::string(m.input) + " |"), std::string::npos)
            << m.input << " has no row in docs/viewer.md";
    }
    EXPECT_FALSE(viewer::key_action(0x41 + 25).has_value()) << "Z is not bound";
}

TEST_F(ViewerSession, F1AndTheQuestionButtonOpenTheHelpListingEveryKeyAndMouseAction) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const int x0 = panel_right();
    const Image before = window_image();
    EXPECT_EQ(widget_value("help_open"), 0.0);
    ASSERT_TRUE(has_widget("help_button"));

    key("F1");
    ASSERT_TRUE(wait_until([&] { return widget_value("help_open") == 1.0; }, 15000ms))
        << "F1 did not open the help";
    ASSERT_TRUE(wait_until([&] { return has_widget("help"); }, 10000ms));
    const Image shown = wait_for_change(before, x0);
    // The window is drawn over the view, and every row of the table is in it.
    const auto help = widget("help");
    const auto view = view_rect();
    EXPECT_GE(help[0], view[0]);
    EXPECT_LE(help[2], view[2]);
    EXPECT_GT(changed_fraction(shown, before, help[0], help[2], 8), 0.05)
        << "the help window is not on screen";
    for (const viewer::KeyBinding& k : viewer::key_bindings()) {
        const std::string name = "help_key_" + std::string(k.name);
        ASSERT_TRUE(has_widget(name)) << k.name << " is not in the help";
        const auto row = widget(name);
        EXPECT_TRUE(row[1] >= help[1] && row[3] <= help[3]) << k.name << " lies outside the window";
    }
    for (size_t i = 0; i < viewer::mouse_bindings().size(); ++i) {
        EXPECT_TRUE(has_widget("help_mouse_" + std::to_string(i)))
            << viewer::mouse_bindings()[i].input;
    }
    for (const std::string& name : clipped_widgets()) {
        EXPECT_FALSE(name.starts_with("help")) << name << " is cut off";
    }

    // Esc closes the help first and leaves the viewer running; "?" opens it again, and closes it.
    key("Escape");
    ASSERT_TRUE(wait_until([&] { return widget_value("help_open") == 0.0; }, 15000ms));
    std::this_thread::sleep_for(500ms);
    EXPECT_TRUE(viewer_.running()) << "Esc with the help open quit the viewer";
    click("help_button");
    ASSERT_TRUE(wait_until([&] { return widget_value("help_open") == 1.0; }, 15000ms))
        << "the ? button did not open the help";
    click("help_button");
    ASSERT_TRUE(wait_until([&] { return widget_value("help_open") == 0.0; }, 15000ms))
        << "the ? button did not close the help";
    expect_clean_exit("Escape");
}

}  // namespace
