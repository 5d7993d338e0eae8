// app/compare/compare_output.cpp — the summary line, compare.json and the files of --out.
#include "app/compare/compare_output.h"

#include <cmath>
#include <cstdio>
#include <system_error>

#include "app/common/json_text.h"
#include "app/common/text.h"
#include "app/scene_io/scene_json.h"
#include "engine/core/atomic_file.h"
#include "engine/image/heat_legend.h"
#include "engine/image/image_compare.h"

namespace app {
namespace {

std::string fixed(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string three_digits(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

std::string size_text(uint32_t width, uint32_t height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

std::string summary_line(const CompareRecord& r) {
    const Verdict& v = r.verdict;
    const Thresholds& t = r.options->thresholds;
    std::string line = std::string("vkshade compare: ") + (v.match() ? "match" : "mismatch");
    if (!v.same_size) {
        return line + " | " + r.options->image.string() + " is " +
               size_text(r.image->width, r.image->height) + ", the scene is rendered at " +
               size_text(r.scene->width, r.scene->height) + " (--size)";
    }
    line += " | mean |diff| " + fixed(v.stats.mean_abs, 3) + "/255 " + (v.mean_ok ? "<= " : "> ") +
            show(t.max_mean) + "/255";
    line += " | " + fixed(v.within_percent, 3) + "% of pixels within " + show(t.tolerance) +
            "/255 " + (v.within_ok ? ">= " : "< ") + show(t.min_within) + "%";
    line += " | largest " + fixed(v.stats.max_abs, 0) + "/255 at (" +
            std::to_string(v.stats.worst_x) + ", " + std::to_string(v.stats.worst_y) + ")";
    if (std::isfinite(t.max_abs)) {
        line += std::string(v.max_ok ? " <= " : " > ") + show(t.max_abs) + "/255";
    }
    line += " | " + size_text(r.scene->width, r.scene->height) + ", " +
            fixed(100.0 * v.masked_fraction, 2) + "% masked";
    return line + " | " + r.options->image.string();
}

nlohmann::json compare_json(const CompareRecord& r, const engine::DeviceInfo& d) {
    const Verdict& v = r.verdict;
    const Thresholds& t = r.options->thresholds;
    nlohmann::json figures = nullptr;
    if (v.same_size) {
        figures = {{"mean_abs", v.stats.mean_abs},
                   {"rmse", v.stats.rmse},
                   {"max_abs", v.stats.max_abs},
                   {"worst_pixel", {v.stats.worst_x, v.stats.worst_y}},
                   {"p999", v.stats.p999},
                   {"within_percent", v.within_percent},
                   {"over_tolerance", v.stats.over_tolerance},
                   {"compared", v.stats.compared},
                   {"masked", v.stats.masked},
                   {"masked_fraction", v.masked_fraction}};
    }
    return {{"result", v.match() ? "match" : "mismatch"},
            {"same_size", v.same_size},
            {"mean_ok", v.mean_ok},
            {"within_ok", v.within_ok},
            {"max_ok", v.max_ok},
            {"units",
             "8-bit levels (1 = 1/255), over the RGB channels of the pixels outside the "
             "1-pixel band at silhouettes and edges"},
            {"figures", figures},
            {"thresholds",
             {{"max_mean", t.max_mean},
              {"tolerance", t.tolerance},
              {"min_within_percent", t.min_within},
              {"max_abs", std::isfinite(t.max_abs) ? nlohmann::json(t.max_abs) : nullptr}}},
            {"image",
             {{"path", r.options->image.string()},
              {"width", r.image->width},
              {"height", r.image->height},
              {"format", r.image->describe()}}},
            {"frame", r.options->frame},
            {"t", r.t},
            {"scene", scene_to_json(*r.scene)},
            // The same keys as capture.json's "device".
            {"device",
             {{"name", d.name},
              {"type", engine::to_string(d.type)},
              {"driver", d.driver_name},
              {"driver_info", d.driver_info},
              {"api_version", engine::version_string(d.api_version)},
              {"driver_version", d.driver_version}}},
            {"command", r.command}};
}

engine::ImageRgba8 difference_image(const engine::ImageRgba8& candidate,
                                    const engine::ImageRgba8& expected,
                                    const std::vector<uint8_t>& mask, const CompareOptions& o) {
    const double scale = o.diff_scale;
    const engine::ImageRgba8 map = engine::difference_heat_map(
        engine::to_levels(candidate), engine::to_levels(expected), mask, scale);
    engine::HeatLegend legend;
    legend.full_scale = scale;
    legend.lines = {"|image - vkshade|, max of R,G,B, in levels of 1/255"};
    for (int i = 0; i <= 3; ++i) {
        legend.tick_labels.push_back(three_digits(scale * i / 3.0) + (i == 3 ? "+" : ""));
    }
    legend.marker = std::pair{o.thresholds.tolerance, "tolerance " + show(o.thresholds.tolerance)};
    return engine::with_heat_legend(map, legend);
}

engine::Result<void> write_compare_files(const std::filesystem::path& dir, const CompareRecord& r,
                                         const engine::DeviceInfo& device,
                                         const engine::ImageRgba8& candidate,
                                         const engine::ImageRgba8& expected,
                                         const std::vector<uint8_t>& mask) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir)) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            "--out " + dir.string() + ": cannot create the folder" +
                                (ec ? " (" + ec.message() + ")" : std::string()));
    }
    if (auto w = engine::write_png(dir / "expected.png", expected); !w) {
        return w;
    }
    if (r.verdict.same_size) {
        if (auto w = engine::write_png(dir / "difference.png",
                                       difference_image(candidate, expected, mask, *r.options));
            !w) {
            return w;
        }
    }
    const std::string text = json_text(compare_json(r, device), 2) + "\n";
    return engine::write_file_atomic(dir / "compare.json",
                                     std::vector<uint8_t>(text.begin(), text.end()));
}

}  // namespace app
