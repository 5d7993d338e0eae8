// app/report/report_markdown.cpp — report.md: findings computed from the data, tables and plots.
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>

#include "app/report/report_writer.h"

namespace app {
namespace {

using engine::Shading;

__attribute__((format(printf, 1, 2))) std::string format(const char* fmt, ...) {
    char buffer[1024];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buffer, sizeof buffer, fmt, args);
    va_end(args);
    return buffer;
}

double highest_shininess(const SweepConfig& config) {
    double s = 0.0;
    for (double v : config.shininess) {
        s = std::max(s, v);
    }
    return s;
}

std::string slope_finding(const ReportData& data) {
    std::string out = "- **Phong's error falls as h²**: the log-log slope of RMSE against rings is";
    for (double s : data.sweep.config.shininess) {
        const int min_rings = asymptotic_min_rings(s);
        const auto slope = loglog_slope(data.sweep, s, Shading::kPhong, min_rings);
        if (slope) {
            out += format(" %.2f (shininess %g, rings >= %d);", *slope, s, min_rings);
        }
    }
    out += " theory says 2 (the interpolated normal and the chord are both O(h²) off).\n";
    return out;
}

std::string gouraud_finding(const ReportData& data) {
    const double s = highest_shininess(data.sweep.config);
    std::string out = format(
        "- **Gouraud misses the highlight at shininess %g** until the mesh is finer than the "
        "highlight: the largest error per rings is",
        s);
    for (const CaseResult& c : data.sweep.cases) {
        if (c.shading == Shading::kGouraud && c.shininess == s) {
            out += format(" %d: %.3f;", c.rings, c.error.max_abs);
        }
    }
    out +=
        " the specular peak itself is ks·light·object = 0.5 (red), so coarse meshes lose all "
        "of it.\n";
    return out;
}

std::string answer_finding(const ReportData& data) {
    std::string out =
        "- **Which mode reaches RMSE 1/255 in less GPU time** (the GPU time of each "
        "mode's coarsest mesh at or below it):";
    for (double s : data.sweep.config.shininess) {
        const auto g = coarsest_reaching(data.sweep, s, Shading::kGouraud, kTargetRmse);
        const auto p = coarsest_reaching(data.sweep, s, Shading::kPhong, kTargetRmse);
        const auto text = [](const std::optional<CaseResult>& c) {
            return c ? format("rings %d (%llu triangles) in %.2f ms", c->rings,
                              static_cast<unsigned long long>(c->triangles), c->gpu_ms)
                     : std::string("not reached");
        };
        const char* winner = !p && !g                 ? "neither"
                             : !g                     ? "Phong"
                             : !p                     ? "Gouraud"
                             : p->gpu_ms <= g->gpu_ms ? "Phong"
                                                      : "Gouraud";
        out += format("\n  - shininess %g: **%s** — Phong %s, Gouraud %s", s, winner,
                      text(p).c_str(), text(g).c_str());
    }
    return out +
           "\n  GPU times are medians on a shared CPU (lavapipe): neighbouring tessellations "
           "can swap order under load; the triangle counts do not.\n";
}

// The extra series (flat shading, Blinn-Phong per fragment): how fast their error falls.
std::string extra_finding(const ReportData& data) {
    const double s = extra_series_shininess(data.sweep.config);
    const int min_rings = asymptotic_min_rings(s);
    const auto flat = loglog_slope(data.sweep, s, Shading::kFlat, min_rings);
    const auto blinn =
        loglog_slope(data.sweep, s, Shading::kPhong, min_rings, engine::LightingModel::kBlinnPhong);
    if (!flat && !blinn) {
        return {};
    }
    const auto text = [](const std::optional<double>& slope) {
        return slope ? format("%.2f", *slope) : std::string("not measured");
    };
    return format(
        "- **The extra series** at shininess %g (rings >= %d): flat shading's log-log slope is "
        "%s (one normal per triangle: the error falls as h, theory says 1); Blinn-Phong per "
        "fragment, against the exact sphere lit by Blinn-Phong, %s.\n",
        s, min_rings, text(flat).c_str(), text(blinn).c_str());
}

std::string case_table(const ReportData& data, double shininess) {
    std::string out = format("\n### Shininess %g\n\n", shininess);
    out +=
        "| mode | rings | triangles | RMSE | max | p99.9 | PSNR dB | > 1/255 | GPU ms | CPU ms |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const char* series : {"gouraud", "phong", "flat", "phong, blinn-phong"}) {
        for (const CaseResult& c : data.sweep.cases) {
            if (c.shininess != shininess || series_name(c) != series) {
                continue;
            }
            out += format("| %s | %d | %llu | %.2e | %.2e | %.2e | %.1f | %.2f%% | %.2f | %.2f |\n",
                          series_name(c).c_str(), c.rings,
                          static_cast<unsigned long long>(c.triangles), c.error.rmse,
                          c.error.max_abs, c.error.p999, c.error.psnr_db,
                          100.0 * c.error.frac_over_1lsb, c.gpu_ms, c.cpu_ms);
        }
    }
    return out;
}

std::string normals_table(const ReportData& data) {
    std::string out =
        "\n## Vertex-normal weightings against the analytic normal\n\n"
        "Angle between each smooth vertex normal and the exact sphere normal, in degrees.\n\n"
        "| rings | unweighted max | mean | area max | mean | angle max | mean |\n"
        "|---:|---:|---:|---:|---:|---:|---:|\n";
    const auto& rows = data.sweep.normals;
    for (size_t i = 0; i + 2 < rows.size(); i += 3) {
        out += format("| %d | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e |\n", rows[i].rings,
                      rows[i].max_deg, rows[i].mean_deg, rows[i + 1].max_deg, rows[i + 1].mean_deg,
                      rows[i + 2].max_deg, rows[i + 2].mean_deg);
    }
    return out;
}

std::string extreme_table(const ReportData& data) {
    size_t passed = 0;
    for (const ExtremeResult& e : data.extreme) {
        passed += e.pass ? 1 : 0;
    }
    std::string out = format(
        "\n## Stiff and extreme cases\n\n%zu of %zu pass. Each is rendered to RGBA32F and compared "
        "with the C++ reference (or, for invariances, with the GPU image of the baseline scene) "
        "outside the reference's 1-pixel silhouette band. A case passes with no NaN or infinity "
        "and "
        "no more than the allowed share of pixels above its tolerance (non-zero only for "
        "the step of shininess 0 and 1e-6). The 8-bit output clamps HDR values to 1 (255).\n\n"
        "| case | what | against | max error | tolerance | > tol | non-finite | result |\n"
        "|---|---|---|---:|---:|---:|---:|---|\n",
        passed, data.extreme.size());
    for (const ExtremeResult& e : data.extreme) {
        out += format("| %s | %s | %s | %.2e | %.0e | %.2f%% | %llu | %s |\n", e.name.c_str(),
                      e.what.c_str(), e.against_baseline ? "baseline" : "reference", e.max_error,
                      e.tolerance, 100.0 * e.frac_over_tolerance,
                      static_cast<unsigned long long>(e.non_finite), e.pass ? "pass" : "FAIL");
    }
    size_t refused = 0;
    for (const RefusalResult& r : data.refused) {
        refused += r.refused ? 1 : 0;
    }
    out += format(
        "\n**Refused inputs:** %zu of %zu NaN / infinite / negative flag values are "
        "refused with a one-line error (exit code 2), e.g. `%s`.\n",
        refused, data.refused.size(),
        data.refused.empty() ? "" : data.refused.front().message.c_str());
    for (const RefusalResult& r : data.refused) {
        if (!r.refused) {
            out += format("- NOT refused: `%s %s`\n", r.input.flag.c_str(), r.input.value.c_str());
        }
    }
    return out;
}

}  // namespace

std::string findings(const ReportData& data) {
    return slope_finding(data) + gouraud_finding(data) + answer_finding(data) + extra_finding(data);
}

std::string report_markdown(const ReportData& data) {
    const SweepConfig& cfg = data.sweep.config;
    std::string md = "# vkshade accuracy report\n\n";
    md += format(
        "`%s` on %s (%s %s); %ux%u, %d timed frames per case; the sweep took %.1f s, "
        "the whole report %.1f s.\n\n",
        data.command.c_str(), data.device.name.c_str(), data.device.driver_name.c_str(),
        data.device.driver_info.c_str(), cfg.width, cfg.height, cfg.frames, data.sweep.wall_s,
        data.total_wall_s);
    md +=
        "Scene: a UV sphere of radius 1 (rings r, segments 2r) lit by the default light, seen "
        "from the default camera. Truth: the exact sphere ray-cast in double at pixel centres "
        "with its analytic normal, shaded by the same lighting model. Metrics over the pixels "
        "both cover, minus a 1-pixel band at either silhouette";
    double band = 0.0;
    for (const CaseResult& c : data.sweep.cases) {
        band = std::max(band, c.band_fraction);
    }
    md += format(
        " (at most %.1f%% of the covered pixels). GPU time: timestamp queries around the "
        "render pass and the read-back copy, median; CPU time: wall time per frame "
        "(record, submit, wait), median.\n\n## Findings\n\n",
        100.0 * band);
    md += findings(data);
    md +=
        "\n![RMSE against GPU time](error_vs_gpu_time.png)\n\n"
        "![RMSE against tessellation](error_vs_rings.png)\n\n"
        "![Per-pixel error](heat_maps.png)\n\n![Vertex normals](normals.png)\n\n"
        "## Error and cost per case\n";
    for (double s : cfg.shininess) {
        md += case_table(data, s);
    }
    md += normals_table(data);
    md += extreme_table(data);
    return md;
}

}  // namespace app
