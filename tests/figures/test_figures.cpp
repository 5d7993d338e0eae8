// tests/figures/test_figures.cpp — `vkshade figures`: one command writes every lecture figure, the
// contact sheet and the index, on lavapipe with validation on; each panel is what its scene file
// renders alone; ambient alone is k_a × light × object colour; bad flags are one line, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/figures/figure_list.h"
#include "app/scene_io/scene_file.h"
#include "engine/image/png.h"
#include "engine/reference/reference_renderer.h"
#include "engine/scene/mesh.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;

const fs::path kFigureScenes = VKSHADE_FIGURE_SCENES_DIR;
constexpr uint32_t kWidth = 320, kHeight = 240;

RunOutput run_vkshade(const std::vector<std::string>& args) {
    return run_child(VKSHADE_BINARY, args, test_dir("io"));
}

engine::ImageRgba8 read_png(const fs::path& path) {
    const std::string bytes = read_file(path);
    auto decoded = engine::decode_png(
        std::span(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), path.string());
    EXPECT_TRUE(decoded.has_value()) << (decoded ? "" : decoded.error().message);
    return decoded ? decoded->image : engine::ImageRgba8{};
}

/// The pixels of `box` ([x, y, width, height]) of `image`.
engine::ImageRgba8 crop(const engine::ImageRgba8& image, const nlohmann::json& box) {
    const auto x = box[0].get<uint32_t>(), y = box[1].get<uint32_t>();
    engine::ImageRgba8 out{box[2].get<uint32_t>(), box[3].get<uint32_t>(), {}};
    for (uint32_t row = 0; row < out.height; ++row) {
        const auto* from = &image.bytes[(size_t{y + row} * image.width + x) * 4];
        out.bytes.insert(out.bytes.end(), from, from + size_t{out.width} * 4);
    }
    return out;
}

/// A run of `vkshade figures` at 320×240 a panel into the test's own folder (ctest runs each test
/// in a process of its own, in parallel: a shared folder would be written by two runs at once).
class FiguresRun : public ::testing::Test {
  protected:
    void SetUp() override {
        out_ = fresh_dir("figures");
        result_ =
            run_child(VKSHADE_BINARY,
                      {"figures", "--out", out_.string(), "--size", "320x240", "--validation"},
                      test_dir("run"));
    }
    nlohmann::json index() const { return nlohmann::json::parse(read_file(out_ / "figures.json")); }
    /// The figure `name`'s entry in figures.json.
    nlohmann::json entry(const std::string& name) const {
        const nlohmann::json doc = index();  // held: a temporary's element would dangle
        for (const nlohmann::json& e : doc["figures"]) {
            if (e["name"] == name) {
                return e;
            }
        }
        ADD_FAILURE() << name << " is not in figures.json";
        return {};
    }
    fs::path out_;
    RunOutput result_;
};

TEST_F(FiguresRun, OneCommandWritesEveryFigureAndTheSheetWithValidationOn) {
    ASSERT_EQ(result_.exit_code, 0) << result_.err;
    EXPECT_TRUE(result_.err.empty()) << "validation or other messages: " << result_.err;
    EXPECT_EQ(std::ranges::count(result_.out, '\n'), 1) << result_.out;
    EXPECT_NE(result_.out.find("12 figures"), std::string::npos) << result_.out;

    const nlohmann::json doc = index();
    ASSERT_EQ(doc["figures"].size(), app::figures().size());
    EXPECT_EQ(doc["panel_size"], nlohmann::json({kWidth, kHeight}));
    for (size_t i = 0; i < app::figures().size(); ++i) {
        const app::Figure& figure = app::figures()[i];
        const nlohmann::json& e = doc["figures"][i];
        EXPECT_EQ(e["name"], figure.name);
        EXPECT_EQ(e["title"], figure.title);
        ASSERT_EQ(e["panels"].size(), figure.panels.size()) << figure.name;
        const engine::ImageRgba8 image = read_png(out_ / e["file"].get<std::string>());
        for (const app::FigurePanel& panel : figure.panels) {
            EXPECT_EQ(read_file(out_ / "scenes" / panel.scene),
                      read_file(kFigureScenes / panel.scene))
                << panel.scene << ": the panel's scene file is written beside the figures";
        }
        // The title strip above the panels; panels side by side inside the image.
        for (const nlohmann::json& panel : e["panels"]) {
            const nlohmann::json& box = panel["box"];
            EXPECT_EQ(box[2], kWidth);
            EXPECT_EQ(box[3], kHeight);
            EXPECT_GT(box[1].get<uint32_t>(), 20u) << figure.name << ": room for the title";
            EXPECT_LE(box[0].get<uint32_t>() + kWidth, image.width) << figure.name;
            EXPECT_LE(box[1].get<uint32_t>() + kHeight, image.height) << figure.name;
        }
    }
    // The sheet holds every panel at up to 320 px wide: four a row, five rows here.
    const engine::ImageRgba8 sheet = read_png(out_ / "sheet.png");
    EXPECT_GE(sheet.width, 4 * kWidth);
    EXPECT_GE(sheet.height, 5 * kHeight);
}

/// The title is drawn: the strip above the panels holds white text pixels on the dark background.
TEST_F(FiguresRun, EachFigureHasItsTitleDrawnAboveThePanels) {
    ASSERT_EQ(result_.exit_code, 0) << result_.err;
    const nlohmann::json doc = index();
    for (const nlohmann::json& e : doc["figures"]) {
        const engine::ImageRgba8 image = read_png(out_ / e["file"].get<std::string>());
        const uint32_t strip = e["panels"][0]["box"][1].get<uint32_t>();
        size_t white = 0;
        for (size_t i = 0; i < size_t{strip} * image.width * 4; i += 4) {
            white +=
                image.bytes[i] == 255 && image.bytes[i + 1] == 255 && image.bytes[i + 2] == 255;
        }
        EXPECT_GT(white, 100u) << e["name"];
    }
}

/// A panel is the capture of its scene file, byte for byte: the figure adds only what lies around
/// it. Two panels of different figures: a factor pair's second panel and Gouraud's vertex
/// highlight.
TEST_F(FiguresRun, EachPanelIsWhatItsSceneFileRendersAlone) {
    ASSERT_EQ(result_.exit_code, 0) << result_.err;
    for (const auto& [name, panel_index] : std::vector<std::pair<std::string, size_t>>{
             {"05-diffuse-pair", 1}, {"10-vertex-highlight", 0}}) {
        const nlohmann::json e = entry(name);
        const nlohmann::json& panel = e["panels"][panel_index];
        const fs::path scene =
            kFigureScenes / fs::path(panel["scene"].get<std::string>()).filename();
        const fs::path capture = fresh_dir("capture_" + name);
        const RunOutput r =
            run_vkshade({"--scene", scene.string(), "--size", "320x240", "--frames", "1", "--quiet",
                         "--validation", "--out", capture.string()});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const engine::ImageRgba8 alone = read_png(capture / "frame_0000.png");
        const engine::ImageRgba8 figure = read_png(out_ / e["file"].get<std::string>());
        const engine::ImageRgba8 cut = crop(figure, panel["box"]);
        ASSERT_EQ(cut.width, alone.width);
        ASSERT_EQ(cut.height, alone.height);
        EXPECT_TRUE(cut.bytes == alone.bytes) << name << " panel " << panel_index;
    }
}

/// Ambient alone at k_a = 0.15: every cube pixel the CPU reference shades is 0.15 × light (1, 1, 1)
/// × coral (1, 0.5, 0.31), and the figure's panel holds that value (±1 level of 8-bit rounding,
/// the 1-pixel band at the cube's edges left out).
TEST_F(FiguresRun, AmbientAloneIsKaTimesLightTimesObjectColourOnTheCube) {
    ASSERT_EQ(result_.exit_code, 0) << result_.err;
    auto scene = app::read_scene_file(kFigureScenes / "ambient_015.json");
    ASSERT_TRUE(scene.has_value()) << scene.error().message;
    scene->width = kWidth;
    scene->height = kHeight;
    auto mesh = engine::make_mesh(scene->mesh);
    ASSERT_TRUE(mesh.has_value()) << mesh.error().message;
    const engine::ReferenceImage reference = engine::render_reference(*scene, *mesh);
    const glm::dvec3 expected = 0.15 * scene->light.color * scene->object_color;
    EXPECT_NEAR(expected.g, 0.075, 1e-12);

    const nlohmann::json e = entry("01-ambient-0.15");
    const engine::ImageRgba8 panel =
        crop(read_png(out_ / e["file"].get<std::string>()), e["panels"][0]["box"]);
    size_t checked = 0;
    for (uint32_t y = 0; y < kHeight; ++y) {
        for (uint32_t x = 0; x < kWidth; ++x) {
            const size_t i = size_t{y} * kWidth + x;
            if (reference.patch[i] < 0 || reference.mask[i] != 0) {
                continue;  // background, lamp, or the band at an edge
            }
            const glm::vec4 ref = reference.color.pixels[i];
            for (int c = 0; c < 3; ++c) {
                ASSERT_NEAR(ref[c], expected[c], 1e-6) << "reference at " << x << "," << y;
                const double level = 255.0 * expected[c];
                ASSERT_LE(std::abs(double(panel.bytes[i * 4 + size_t(c)]) - level), 1.0)
                    << "panel at " << x << "," << y << " channel " << c;
            }
            ++checked;
        }
    }
    // The cube seen from the lower left covers about a seventh of the image.
    EXPECT_GT(checked, size_t{kWidth} * kHeight / 20);
}

TEST(Figures, TheBuiltInScenesAreTheFilesOfScenesFigures) {
    std::set<std::string> used;
    for (const app::Figure& figure : app::figures()) {
        EXPECT_FALSE(figure.title.empty());
        EXPECT_TRUE(figure.panels.size() == 1 || figure.panels.size() == 2) << figure.name;
        for (const app::FigurePanel& panel : figure.panels) {
            const auto text = app::figure_scene_text(panel.scene);
            ASSERT_TRUE(text.has_value()) << panel.scene;
            EXPECT_EQ(*text, read_file(kFigureScenes / panel.scene)) << panel.scene;
            used.insert(std::string(panel.scene));
        }
    }
    std::set<std::string> files;
    for (const auto& e : fs::directory_iterator(kFigureScenes)) {
        files.insert(e.path().filename().string());
    }
    EXPECT_EQ(files, used) << "every file of scenes/figures/ belongs to a figure";
}

TEST(Figures, BadOutAndSizeAreOneLineErrorsWithExitCode2AndNothingWritten) {
    const fs::path dir = fresh_dir("bad");
    fs::create_directories(dir);
    const fs::path file = dir / "a_file";
    std::ofstream(file) << "x";
    const fs::path unused = dir / "unused";
    struct Case {
        std::vector<std::string> args;
        std::string starts;
    };
    const std::vector<Case> cases = {
        {{"--out", file.string()}, "vkshade: error: --out " + file.string() + ": not a folder"},
        {{"--out", (file / "sub").string()}, "vkshade: error: --out "},
        {{"--out"}, "vkshade: error: --out: needs a value"},
        // access(2) tells root it may write /proc; creating anything there fails.
        {{"--out", "/proc/vkshade_figures"}, "vkshade: error: --out /proc/vkshade_figures: "},
        {{"--out", unused.string(), "--size", "100x100"}, "vkshade: error: --size: "},
        {{"--out", unused.string(), "--size", "640"}, "vkshade: error: --size: "},
        {{"--out", unused.string(), "--size", "axb"}, "vkshade: error: --size: "},
        {{"--out", unused.string(), "--size", "5000x480"}, "vkshade: error: --size: "},
        {{"--out", unused.string(), "--size", "640x-480"}, "vkshade: error: --size: "},
        {{"--out", unused.string(), "--size"}, "vkshade: error: --size: needs a value"},
        {{"--out", unused.string(), "--frames", "3"}, "vkshade: error: figures: unknown argument"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args = {"figures"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const RunOutput r = run_vkshade(args);
        EXPECT_EQ(r.exit_code, 2) << c.starts;
        EXPECT_TRUE(r.err.starts_with(c.starts)) << r.err;
        EXPECT_EQ(std::ranges::count(r.err, '\n'), 1) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
    EXPECT_FALSE(fs::exists(unused));
    EXPECT_TRUE(fs::is_regular_file(file));
}

}  // namespace
}  // namespace vkshade_test
