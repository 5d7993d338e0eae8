// tests/viewer/test_viewer_edges.cpp — the viewer's rough edges from a new user's trial (issue 26):
// a refused value shown at its field, the panel growing back with the window, an opaque mesh list,
// the torus's first view, Enter in the OBJ field with the loading message, and the imported
// model's settings. Each test has its own X server (tests/support/viewer_session.h).
#include <cmath>
#include <cstdio>
#include <fstream>

#include "tests/support/viewer_frames.h"
#include "tests/support/viewer_session.h"

namespace {

using namespace vkshade_viewer_test;

bool red(const Rgb& p) {
    return p.r > 200 && p.g < 140 && p.b < 140;
}

int count(const Image& img, bool (*test)(const Rgb&)) {
    int n = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            n += test(img.at(x, y));
        }
    }
    return n;
}

Image crop_rect(const Image& img, const std::array<int, 4>& r, int inset = 0) {
    return img.crop(r[0] + inset, r[1] + inset, r[2] - r[0] - 2 * inset, r[3] - r[1] - 2 * inset);
}

class EdgeSession : public ViewerSession {
  protected:
    /// Holds `k` down for a while: ImGui 1.86 reads a key's state once per frame, so a press and
    /// release within one frame of a busy viewer (xdotool key) would be missed by a text field.
    void press(const std::string& k) const { sh("xdotool keydown " + k + " sleep 0.3 keyup " + k); }
    /// The pointer over the view's lower right corner: it hovers no control.
    void park() const {
        const auto v = view_rect();
        move_to(v[2] - 10, v[3] - 10);
    }
    /// Scrolls the panel until the control `name` is inside the window.
    void scroll_to(const std::string& name) const {
        const auto panel = widget("panel");
        move_to(panel[0] + 20, (panel[1] + panel[3]) / 2);
        wait_until(
            [&] {
                if (widget(name)[3] < geometry().height - 4) {
                    return true;
                }
                sh("xdotool click 5");
                return false;
            },
            15000ms);
        std::this_thread::sleep_for(300ms);
    }
    nlohmann::json screenshot_scene() const {
        sh("xdotool key F12");
        const fs::path json = dir_ / "shots" / "screenshot_0000.json";
        EXPECT_TRUE(wait_until([&] { return fs::exists(json); }, 15000ms));
        return nlohmann::json::parse(read_file(json))["scene"];
    }
};

TEST_F(EdgeSession, ARefusedValueIsShownAtItsFieldWhichGetsItsLastGoodValueBack) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const auto field = widget("shininess");
    park();
    std::this_thread::sleep_for(500ms);
    const Image before = window_image();
    const Image view_before = view_image();
    const Geometry g = geometry();
    // Ctrl+click makes the slider a text field; -5 is refused (shininess >= 0).
    sh("xdotool mousemove " + std::to_string(g.x + field[0] + 40) + " " +
       std::to_string(g.y + (field[1] + field[3]) / 2) +
       " sleep 0.5 keydown Control_L sleep 0.5 click 1 sleep 0.5 keyup Control_L");
    std::this_thread::sleep_for(500ms);
    sh("xdotool type --delay 150 -- -5");
    press("Return");
    ASSERT_TRUE(wait_until([&] { return widget_value("refused_shown") == 1.0; }, 15000ms))
        << "no refusal shown";
    park();
    std::this_thread::sleep_for(800ms);
    EXPECT_EQ(widget("refused_field")[1], field[1]) << "the shininess field is framed";
    const auto message = widget("refused_message");
    EXPECT_GE(message[1], field[3]) << "the reason is right under the field";
    EXPECT_LE(message[1], field[3] + 8);
    const Image after = window_image();
    EXPECT_GT(count(crop_rect(after, message), red), 30) << "the reason is in red";
    const Image top_edge = after.crop(field[0] + 10, field[1] - 1, 60, 3);
    EXPECT_GE(count(top_edge, red), 50) << "the field is framed red";
    // Inside the frame the field shows what it showed before: 32.0, the value still drawn.
    EXPECT_EQ(max_diff(crop_rect(before, field, 4), crop_rect(after, field, 4), 0, 140), 0)
        << "the field does not show the last good value";
    EXPECT_EQ(max_diff(view_image(), view_before, 0, view_before.width), 0);
    EXPECT_DOUBLE_EQ(screenshot_scene()["material"]["shininess"].get<double>(), 32.0);
    // The next good edit clears it.
    key("g");
    ASSERT_TRUE(wait_until([&] { return widget_value("refused_shown") == 0.0; }, 15000ms));
    expect_clean_exit("Escape");
}

TEST_F(EdgeSession, ThePanelGrowsBackWhenATinyWindowGrowsAgainAndNothingClips) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    const auto panel = widget("panel");
    const int width = panel[2] - panel[0];
    const Geometry g = geometry();
    sh("xdotool windowsize " + window_ + " 320 300");
    ASSERT_TRUE(
        wait_until([&] { return widget("panel")[2] - widget("panel")[0] < width - 40; }, 15000ms))
        << "the panel did not make room in a small window";
    sh("xdotool windowsize " + window_ + " " + std::to_string(g.width) + " " +
       std::to_string(g.height));
    EXPECT_TRUE(
        wait_until([&] { return widget("panel")[2] - widget("panel")[0] == width; }, 15000ms))
        << "the panel stayed " << widget("panel")[2] - widget("panel")[0] << " px wide, not "
        << width;
    std::this_thread::sleep_for(500ms);
    EXPECT_EQ(clipped_widgets(), std::vector<std::string>{});
    expect_clean_exit("Escape");
}

TEST_F(EdgeSession, TheMeshListIsOpaqueAndTheTorusIsFirstSeenFromAbove) {
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    click("mesh");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 1.0; }, 15000ms));
    std::this_thread::sleep_for(500ms);
    const Image img = window_image();
    // Right of the names the list is its own grey, whatever lies behind (the OBJ field, the
    // scene section's header, both blue).
    const Rgb bg = img.at(widget("mesh_item_plane")[2] - 3, widget("mesh_item_plane")[1] + 2);
    EXPECT_EQ(bg.r, bg.g);
    EXPECT_EQ(bg.g, bg.b);
    for (const char* item : {"mesh_item_plane", "mesh_item_teapot"}) {
        const auto r = widget(item);
        for (int y = r[1] + 1; y < r[3] - 1; ++y) {
            for (int x = (r[0] + r[2]) / 2; x < r[2] - 2; ++x) {
                ASSERT_TRUE(near(img.at(x, y), bg.r, bg.g, bg.b, 0))
                    << item << " at " << x << "," << y << " shows what is behind the list";
            }
        }
    }
    click("mesh_item_torus");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms));
    // Seen from above, the torus is a ring: its hole is at the view's centre (edge-on, the tube
    // was there).
    EXPECT_TRUE(wait_until(
        [&] {
            const Image v = view_image();
            return v.width > 0 && near(v.at(v.width / 2, v.height / 2), 26, 26, 26, 2) &&
                   model_pixels(v) > 5000;
        },
        15000ms))
        << "the torus is not seen from above";
    const auto eye = screenshot_scene()["camera"]["eye"];
    EXPECT_NEAR(eye[1].get<double>(), 3.0 * std::sin(35.0 * M_PI / 180.0), 1e-6);
    expect_clean_exit("Escape");
}

/// A flat grid of n x n quads in the XZ plane: about 49 n² bytes.
void write_grid(const fs::path& path, int n) {
    std::ofstream out(path);
    char line[96];
    for (int i = 0; i <= n; ++i) {
        for (int k = 0; k <= n; ++k) {
            std::snprintf(line, sizeof line, "v %.5f 0 %.5f\n", double(i) / n - 0.5,
                          double(k) / n - 0.5);
            out << line;
        }
    }
    for (int i = 0; i < n; ++i) {
        for (int k = 0; k < n; ++k) {
            const int a = i * (n + 1) + k + 1;
            std::snprintf(line, sizeof line, "f %d %d %d %d\n", a, a + 1, a + n + 2, a + n + 1);
            out << line;
        }
    }
}

TEST_F(EdgeSession, EnterInTheObjFieldLoadsTheFileAndABigModelSaysLoadingFirst) {
    const fs::path model = dir_ / "big grid.obj";
    write_grid(model, 450);  // 9.4 MiB
    ASSERT_GT(fs::file_size(model), 8u << 20);
    ASSERT_NO_FATAL_FAILURE(start_viewer());
    click("obj_path");
    std::this_thread::sleep_for(300ms);
    sh("xdotool type --delay 25 '" + model.string() + "'");  // quick typing drops keys under load
    press("Return");
    const bool announced =
        wait_until([&] { return widget_value("loading_shown") == 1.0; }, 20000ms);
    if (!announced) {
        sh("xwd -root -silent | convert xwd:- " + (dir_ / "not_announced.png").string());
    }
    ASSERT_TRUE(announced) << "no loading message: " << read_file(dir_ / "viewer.out");
    // On screen while the model loads: the message's text (white) over the cube, which is still
    // drawn above and below it (the flat grid, once loaded, is edge-on: background there).
    const auto box = widget("loading");
    const auto on_screen = [&] {
        const Image img = window_image();
        if (img.width == 0) {
            return false;
        }
        const auto white = [](const Rgb& p) { return p.r > 180 && p.g > 180 && p.b > 180; };
        return count(crop_rect(img, box), white) > 50 &&
               coral(img.at((box[0] + box[2]) / 2, box[1] - 60)) &&
               coral(img.at((box[0] + box[2]) / 2, box[3] + 60));
    };
    EXPECT_TRUE(wait_until(on_screen, 10000ms))
        << "the message is not on screen while the model loads";
    ASSERT_TRUE(wait_until([&] { return widget_value("loading_shown") == 0.0; }, 30000ms));
    const std::string out = read_file(dir_ / "viewer.out");
    char size[32];
    std::snprintf(size, sizeof size, " (%.1f MiB)\n", double(fs::file_size(model)) / 1048576.0);
    EXPECT_NE(out.find("vkshade: loading " + model.string() + size), std::string::npos) << out;
    const auto mesh = screenshot_scene()["mesh"];
    EXPECT_EQ(mesh["kind"], "obj") << mesh;
    EXPECT_EQ(fs::path(mesh["obj_path"].get<std::string>()), model);
    expect_clean_exit("Escape");
}

TEST_F(EdgeSession, AnImportedModelsUpAxisNormalsAndFramingAreInThePanelAndUsemtlAloneWarns) {
    // A post along +Z (a Z-up file), with a usemtl but no mtllib on line 10.
    const fs::path model = dir_ / "post.obj";
    std::ofstream(model) << "v -0.1 -0.1 0\nv 0.1 -0.1 0\nv 0.1 0.1 0\nv -0.1 0.1 0\n"
                            "v -0.1 -0.1 1\nv 0.1 -0.1 1\nv 0.1 0.1 1\nv -0.1 0.1 1\n"
                            "# sides\nusemtl red\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"
                            "f 5 6 7 8\nf 1 4 3 2\n";
    ASSERT_NO_FATAL_FAILURE(start_viewer({"--mesh", model.string()}));
    const std::string err = read_file(dir_ / "viewer.err");
    EXPECT_NE(err.find("vkshade: warning: " + model.string() + ":10: usemtl without any mtllib"),
              std::string::npos)
        << err;
    EXPECT_TRUE(has_widget("panel_message")) << "the warning is not in the panel";
    scroll_to("frame_model");
    click("obj_up");
    ASSERT_TRUE(wait_until([&] { return has_widget("obj_up_1"); }, 15000ms));
    click("obj_up_1");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms));
    std::this_thread::sleep_for(300ms);
    click("obj_normals");
    ASSERT_TRUE(wait_until([&] { return has_widget("obj_normals_2"); }, 15000ms));
    click("obj_normals_2");
    ASSERT_TRUE(wait_until([&] { return widget_value("popup_open") == 0.0; }, 15000ms));
    std::this_thread::sleep_for(300ms);
    click("frame_model");
    std::this_thread::sleep_for(1000ms);
    const auto scene = screenshot_scene();
    EXPECT_EQ(scene["mesh"]["up"], "z") << scene["mesh"];
    EXPECT_EQ(scene["mesh"]["normals"], "flat") << scene["mesh"];
    // Turned to +Y and fitted: 0.2 x 1 x 0.2. Its bounding sphere (radius sqrt(1.08) / 2) fills
    // the 45 degree field of view from straight ahead.
    const auto eye = scene["camera"]["eye"];
    const double distance = std::sqrt(1.08) / 2.0 / std::sin(22.5 * M_PI / 180.0);
    EXPECT_NEAR(eye[0].get<double>(), 0.0, 1e-3) << eye;
    EXPECT_NEAR(eye[1].get<double>(), 0.0, 1e-3) << eye;
    EXPECT_NEAR(eye[2].get<double>(), distance, 1e-3) << eye;
    expect_clean_exit("Escape");
}

}  // namespace
