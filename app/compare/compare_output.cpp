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

namespace {

/// " <= 3/255" or " > 3/255" when the check is made (its threshold is finite), else "".
std::string bound(bool ok, double threshold, const char* unit, bool upper = true) {
    if (!std::isfinite(threshold)) {
        return "";
    }
    const char* sign = upper ? (ok ? " <= " : " > ") : (ok ? " >= " : " < ");
    return sign + show(threshold) + unit;
}

std::string at(int x, int y) {
    return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

const char* channel_name(int c) {
    return c == 0 ? "R" : c == 1 ? "G" : "B";
}

std::string region_text(const Verdict& v, const Thresholds& t) {
    const engine::DifferenceRegion& r = v.diff.largest_region;
    std::string text = "largest region over " + show(t.tolerance) + "/255: ";
    if (r.pixels == 0) {
        return text + "none";
    }
    return text + std::to_string(r.pixels) + " px in " + at(r.min_x, r.min_y) + "-" +
           at(r.max_x, r.max_y) + ", peak " + std::to_string(r.peak) + "/255" +
           bound(v.region_ok, t.max_region, " px");
}

std::string shift_text(const Verdict& v, const Thresholds& t) {
    const engine::WindowShift& s = v.diff.largest_shift;
    const std::string side = std::to_string(s.side);
    std::string text = "largest " + side + "x" + side + " shift ";
    if (s.channel < 0) {
        return text + "0/255";
    }
    char mean[32];
    std::snprintf(mean, sizeof mean, "%+.2f", s.mean);
    return text + mean + "/255 (" + channel_name(s.channel) + ") at " + at(s.x, s.y) +
           (std::isfinite(t.max_shift)
                ? std::string(v.shift_ok ? " within +-" : " beyond +-") + show(t.max_shift) + "/255"
                : std::string());
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) {
        out += (out.empty() ? "" : ", ") + n;
    }
    return out;
}

/// " | closest: specular term missing, mean 0.000/255 (the scene: 0.070/255), max 1/255,
/// a match by the rule" ("closest: mistake reflect-sign, ..." for a classic mistake).
std::string diagnosis_text(const Diagnosis& d) {
    if (d.closest < 0) {
        return " | no slip or mistake of " + std::to_string(d.fits.size()) +
               " explains the image better than the scene (mean " + fixed(d.scene_mean, 3) +
               "/255)";
    }
    const SlipFit& f = d.fits[static_cast<size_t>(d.closest)];
    const engine::DifferenceAnalysis& a = f.verdict.diff;
    return " | closest: " + f.name + ", mean " + fixed(a.mean_abs, 3) +
           "/255 (the scene: " + fixed(d.scene_mean, 3) + "/255), max " +
           std::to_string(a.max_abs) + "/255, " +
           (f.verdict.match() ? "a match by the rule" : "still a mismatch by the rule");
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
    const engine::DifferenceAnalysis& d = v.diff;
    line +=
        " | mean |diff| " + fixed(d.mean_abs, 3) + "/255" + bound(v.mean_ok, t.max_mean, "/255");
    line += " | p95 " + std::to_string(d.p95) + ", p99 " + std::to_string(d.p99) + ", max " +
            std::to_string(d.max_abs) + "/255 at " + at(d.worst_x, d.worst_y) +
            bound(v.max_ok, t.max_abs, "/255");
    line += " | " + fixed(v.within_percent, 3) + "% of pixels within " + show(t.tolerance) +
            "/255" + bound(v.within_ok, t.min_within, "%", false);
    line += " | " + region_text(v, t) + " | " + shift_text(v, t);
    line += " | SSIM min " + fixed(v.ssim.min, 4) + " at " + at(v.ssim.min_x, v.ssim.min_y) +
            bound(v.ssim_ok, t.min_ssim, "", false) + ", mean " + fixed(v.ssim.mean, 4);
    line += std::string(" | rule ") + to_string(t.rule) +
            (v.match() ? "" : ", failed: " + joined(v.failed()));
    if (r.diagnosis != nullptr) {
        line += diagnosis_text(*r.diagnosis);
    }
    line += " | " + size_text(r.scene->width, r.scene->height) + ", " +
            fixed(100.0 * v.masked_fraction, 2) + "% masked";
    return line + " | " + r.options->image.string();
}

namespace {

nlohmann::json finite_or_null(double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json figures_json(const Verdict& v) {
    if (!v.same_size) {
        return nullptr;
    }
    const engine::DifferenceAnalysis& d = v.diff;
    const engine::DifferenceRegion& r = d.largest_region;
    const engine::WindowShift& s = d.largest_shift;
    nlohmann::json region = nullptr;
    if (r.pixels > 0) {
        region = {
            {"pixels", r.pixels}, {"box", {r.min_x, r.min_y, r.max_x, r.max_y}}, {"peak", r.peak}};
    }
    nlohmann::json shift = nullptr;
    if (s.channel >= 0) {
        shift = {
            {"mean", s.mean}, {"channel", channel_name(s.channel)}, {"window", {s.x, s.y, s.side}}};
    }
    return {{"mean_abs", d.mean_abs},
            {"p95", d.p95},
            {"p99", d.p99},
            {"p999", d.p999},
            {"max_abs", d.max_abs},
            {"worst_pixel", {d.worst_x, d.worst_y}},
            {"within_percent", v.within_percent},
            {"over_tolerance", d.over_tolerance},
            {"regions", d.regions},
            {"largest_region", region},
            {"largest_shift", shift},
            {"ssim_min", v.ssim.min},
            {"ssim_min_pixel", {v.ssim.min_x, v.ssim.min_y}},
            {"ssim_mean", v.ssim.mean},
            {"compared", d.compared},
            {"masked", d.masked},
            {"masked_fraction", v.masked_fraction}};
}

nlohmann::json diagnosis_json(const Diagnosis* d) {
    if (d == nullptr) {
        return nullptr;
    }
    nlohmann::json slips = nlohmann::json::array();
    for (const SlipFit& f : d->fits) {
        slips.push_back({{"id", f.id},
                         {"name", f.name},
                         {"mean_abs", f.verdict.diff.mean_abs},
                         {"max_abs", f.verdict.diff.max_abs},
                         {"largest_region", f.verdict.diff.largest_region.pixels},
                         {"match", f.verdict.match()}});
    }
    return {{"closest", d->closest < 0 ? nlohmann::json(nullptr)
                                       : nlohmann::json(d->fits[size_t(d->closest)].id)},
            {"scene_mean_abs", d->scene_mean},
            {"slips", slips}};
}

}  // namespace

nlohmann::json compare_json(const CompareRecord& r, const engine::DeviceInfo& d) {
    const Verdict& v = r.verdict;
    const Thresholds& t = r.options->thresholds;
    return {{"result", v.match() ? "match" : "mismatch"},
            {"rule", to_string(t.rule)},
            {"failed", v.failed()},
            {"same_size", v.same_size},
            {"mean_ok", v.mean_ok},
            {"within_ok", v.within_ok},
            {"max_ok", v.max_ok},
            {"region_ok", v.region_ok},
            {"shift_ok", v.shift_ok},
            {"ssim_ok", v.ssim_ok},
            {"units",
             "8-bit levels (1 = 1/255), over the RGB channels of the pixels outside the "
             "1-pixel band at silhouettes and edges; a threshold of null is a check the rule "
             "does not make"},
            {"figures", figures_json(v)},
            {"diagnosis", diagnosis_json(r.diagnosis)},
            {"thresholds",
             {{"max_mean", finite_or_null(t.max_mean)},
              {"tolerance", t.tolerance},
              {"min_within_percent", finite_or_null(t.min_within)},
              {"max_abs", finite_or_null(t.max_abs)},
              {"max_region", finite_or_null(t.max_region)},
              {"max_shift", finite_or_null(t.max_shift)},
              {"shift_window", kShiftWindow},
              {"min_ssim", finite_or_null(t.min_ssim)}}},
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
