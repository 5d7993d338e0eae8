// app/figures/figures.cpp — `vkshade figures --out DIR [--size WxH]`: every lecture figure of
// app/figures/figure_list.h rendered on the GPU, one PNG each, the contact sheet, the scene file
// of each panel (DIR/scenes/, to open or change), and figures.json (each figure's file, title,
// scene files and the box of each panel in it).
//
// Each panel is exactly what `vkshade --scene scenes/figures/NAME.json --size WxH --frames 1`
// writes; a figure adds its title and labels around the panels without touching their pixels.
// Every input is checked, and every scene read, before the device is asked for anything.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/input_names.h"
#include "app/common/command.h"
#include "app/common/out_folder.h"
#include "app/common/text.h"
#include "app/figures/figure_canvas.h"
#include "app/figures/figure_layout.h"
#include "app/figures/figure_list.h"
#include "app/scene_io/scene_file.h"
#include "engine/core/atomic_file.h"
#include "engine/core/context.h"
#include "engine/image/png.h"
#include "engine/rendering/offscreen.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using engine::Result;

constexpr uint32_t kMinWidth = 160, kMinHeight = 120, kMaxSide = 4096;
constexpr uint32_t kSheetPanelWidth = 320;  // a panel on the contact sheet, at most
constexpr int kSheetSlots = 4;              // panels in a row of the sheet
constexpr int kSheetTextScale = 2;

struct FiguresOptions {
    fs::path out_dir = "figures";
    uint32_t width = 640;  ///< one panel; a pair is two side by side
    uint32_t height = 480;
    bool validation = false;
    bool help = false;
};

constexpr const char* kUsage =
    "usage: vkshade figures [--out DIR] [--size WxH] [--validation]\n"
    "  Renders the lecture figures of scenes/figures/ (each term alone, the factor pairs,\n"
    "  Gouraud against Phong, Mach bands): DIR/NN-NAME.png each, DIR/sheet.png (all of them,\n"
    "  labelled), DIR/scenes/*.json (each panel's scene file) and DIR/figures.json (each\n"
    "  figure's title, scene files and panel boxes).\n"
    "  --out DIR      folder for the figures (default figures; created)\n"
    "  --size WxH     size of one panel (default 640x480; W 160..4096, H 120..4096)\n"
    "  --validation   enable the Vulkan validation layer; any message fails the command\n";

Result<std::pair<uint32_t, uint32_t>> parse_panel_size(std::string_view text) {
    const size_t x = text.find('x');
    const auto refuse = [&] {
        return engine::invalid_input("--size: must be WxH with W in " + std::to_string(kMinWidth) +
                                     ".." + std::to_string(kMaxSide) + " and H in " +
                                     std::to_string(kMinHeight) + ".." + std::to_string(kMaxSide) +
                                     ", got '" + one_line(text) + "'");
    };
    if (x == std::string_view::npos) {
        return refuse();
    }
    auto w = parse_integer("--size", text.substr(0, x), kMinWidth, kMaxSide);
    auto h = parse_integer("--size", text.substr(x + 1), kMinHeight, kMaxSide);
    if (!w || !h) {
        return refuse();
    }
    return std::pair{static_cast<uint32_t>(*w), static_cast<uint32_t>(*h)};
}

Result<FiguresOptions> parse_figures_options(int argc, const char* const* argv) {
    FiguresOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            o.help = true;
        } else if (arg == "--validation") {
            o.validation = true;
        } else if (arg == "--out" || arg == "--size") {
            if (i + 1 >= argc || std::string_view(argv[i + 1]).empty()) {
                return engine::invalid_input(std::string(arg) + ": needs a value");
            }
            const std::string_view value = argv[++i];
            if (arg == "--out") {
                o.out_dir = value;
                continue;
            }
            auto size = parse_panel_size(value);
            if (!size) {
                return std::unexpected(size.error());
            }
            std::tie(o.width, o.height) = *size;
        } else {
            return engine::invalid_input("figures: unknown argument '" + one_line(arg) +
                                         "' (see vkshade figures --help)");
        }
    }
    return o;
}

/// The built-in scene `file` at the panel size.
Result<engine::SceneParams> figure_scene(std::string_view file, const FiguresOptions& o) {
    const auto text = figure_scene_text(file);
    const std::string name = "scenes/figures/" + std::string(file);
    if (!text) {
        return engine::invalid_input(name + ": not a built-in figure scene");
    }
    auto scene = parse_scene_json(*text, name, fs::path());
    if (!scene) {
        return std::unexpected(scene.error());
    }
    scene->width = o.width;
    scene->height = o.height;
    if (auto valid = engine::validate(*scene); !valid) {
        return std::unexpected(valid.error());
    }
    return scene;
}

/// A figure's panels, rendered.
struct RenderedFigure {
    const Figure* figure = nullptr;
    std::vector<engine::ImageRgba8> panels;
};

/// Each figure's panels as scenes, in the order of figures().
using FigureScenes = std::vector<std::vector<engine::SceneParams>>;

Result<FigureScenes> figure_scenes(const FiguresOptions& o) {
    FigureScenes scenes;
    for (const Figure& figure : figures()) {
        scenes.emplace_back();
        for (const FigurePanel& panel : figure.panels) {
            auto scene = figure_scene(panel.scene, o);
            if (!scene) {
                return std::unexpected(scene.error());
            }
            scenes.back().push_back(*scene);
        }
    }
    return scenes;
}

Result<std::vector<RenderedFigure>> render_figures(const FiguresOptions& o,
                                                   const FigureScenes& scenes,
                                                   const engine::Context& context) {
    auto renderer = engine::OffscreenRenderer::create(context, engine::ColorFormat::kRgba8Unorm,
                                                      o.width, o.height, 1);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    std::vector<RenderedFigure> rendered;
    for (size_t f = 0; f < scenes.size(); ++f) {
        rendered.push_back({&figures()[f], {}});
        for (const engine::SceneParams& scene : scenes[f]) {
            auto image = renderer->render_rgba8(scene, 0.0);
            if (!image) {
                return std::unexpected(image.error());
            }
            rendered.back().panels.push_back(std::move(*image));
        }
    }
    return rendered;
}

/// Writes each figure's PNG and the sheet; returns the index (figures.json's object).
Result<nlohmann::json> write_figures(const FiguresOptions& o,
                                     const std::vector<RenderedFigure>& rendered) {
    const uint32_t sheet_w = std::min(o.width, kSheetPanelWidth);
    const uint32_t sheet_h = std::max(1u, o.height * sheet_w / o.width);
    nlohmann::json list = nlohmann::json::array();
    std::vector<SheetFigure> sheet;
    for (const RenderedFigure& r : rendered) {
        std::vector<PanelImage> panels;
        SheetFigure small{std::string(r.figure->title), {}, {}};
        for (size_t i = 0; i < r.panels.size(); ++i) {
            panels.push_back({&r.panels[i], r.figure->panels[i].label});
            small.panels.push_back(shrink(r.panels[i], sheet_w, sheet_h));
            small.labels.emplace_back(r.figure->panels[i].label);
        }
        const ComposedFigure composed =
            compose_figure(r.figure->title, panels, text_scale_for(o.height));
        const std::string file = std::string(r.figure->name) + ".png";
        if (auto written = engine::write_png(o.out_dir / file, composed.image); !written) {
            return std::unexpected(written.error());
        }
        nlohmann::json entry = {{"name", r.figure->name},
                                {"title", r.figure->title},
                                {"file", file},
                                {"panels", nlohmann::json::array()}};
        for (size_t i = 0; i < r.panels.size(); ++i) {
            const PixelBox& b = composed.panels[i];
            entry["panels"].push_back(
                {{"scene", "scenes/" + std::string(r.figure->panels[i].scene)},
                 {"label", r.figure->panels[i].label},
                 {"box", {b.x, b.y, b.width, b.height}}});
        }
        list.push_back(std::move(entry));
        sheet.push_back(std::move(small));
    }
    const engine::ImageRgba8 sheet_image =
        compose_sheet("The Phong reflection model, term by term (vkshade figures)", sheet,
                      kSheetSlots, kSheetTextScale);
    if (auto written = engine::write_png(o.out_dir / "sheet.png", sheet_image); !written) {
        return std::unexpected(written.error());
    }
    return nlohmann::json{
        {"panel_size", {o.width, o.height}}, {"sheet", "sheet.png"}, {"figures", std::move(list)}};
}

/// Each panel's scene file, as built in, into `dir`.
Result<void> write_scene_files(const fs::path& dir) {
    for (const Figure& figure : figures()) {
        for (const FigurePanel& panel : figure.panels) {
            const auto text = figure_scene_text(panel.scene);
            if (auto written = engine::write_bytes_atomic(dir / panel.scene, text.value_or(""),
                                                          engine::SyncFolder::kNo);
                !written) {
                return written;
            }
        }
    }
    return engine::sync_folder(dir);
}

Result<size_t> run_figures(const FiguresOptions& o) {
    if (auto out = check_out_dir(o.out_dir); !out) {
        return std::unexpected(out.error());
    }
    auto scenes = figure_scenes(o);
    if (!scenes) {
        return std::unexpected(scenes.error());
    }
    engine::ContextOptions context_options;
    context_options.validation = o.validation;
    auto context = engine::Context::create(context_options);
    if (!context) {
        return std::unexpected(for_command_line(context.error()));
    }
    auto rendered = render_figures(o, *scenes, *context);
    if (!rendered) {
        return std::unexpected(rendered.error());
    }
    std::error_code ec;
    fs::create_directories(o.out_dir / "scenes", ec);
    if (ec) {
        return engine::fail(
            engine::Error::Kind::kIo,
            "--out " + o.out_dir.string() + ": cannot create it (" + ec.message() + ")");
    }
    if (auto written = write_scene_files(o.out_dir / "scenes"); !written) {
        return std::unexpected(written.error());
    }
    auto index = write_figures(o, *rendered);
    if (!index) {
        return std::unexpected(index.error());
    }
    if (auto written =
            engine::write_bytes_atomic(o.out_dir / "figures.json", index->dump(2) + "\n");
        !written) {
        return std::unexpected(written.error());
    }
    if (const uint32_t messages = context->validation_counts().total();
        o.validation && messages > 0) {
        return engine::fail(
            engine::Error::Kind::kVulkan,
            "the validation layer reported " + std::to_string(messages) + " messages");
    }
    return rendered->size();
}

}  // namespace

int run_figures_command(int argc, const char* const* argv) {
    const auto options = parse_figures_options(argc, argv);
    if (const auto done = exit_before_running(
            options, [](const FiguresOptions& o) { return o.help ? kUsage : nullptr; })) {
        return *done;
    }
    const auto start = std::chrono::steady_clock::now();
    auto count = run_figures(*options);
    if (!count) {
        return report_error(count.error());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("vkshade figures: %zu figures at %ux%u a panel in %.1f s; wrote %s\n", *count,
                options->width, options->height, seconds, (options->out_dir / "sheet.png").c_str());
    return 0;
}

}  // namespace app
