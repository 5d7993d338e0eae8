// app/bench/bench_table.cpp — the cost fit and the bench's table, JSON and Markdown.
#include "app/bench/bench_table.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace app {

namespace {

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.starts_with("model name")) {
            const size_t colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(colon + 2);
        }
    }
    return "unknown CPU";
}

/// Solves the 3×3 system a·x = b by Gaussian elimination with partial pivoting; zeros when
/// singular (too few distinct sizes or meshes to separate the terms).
std::array<double, 3> solve3(std::array<std::array<double, 4>, 3> m) {
    for (size_t col = 0; col < 3; ++col) {
        size_t pivot = col;
        for (size_t r = col + 1; r < 3; ++r) {
            if (std::abs(m[r][col]) > std::abs(m[pivot][col])) {
                pivot = r;
            }
        }
        if (std::abs(m[pivot][col]) < 1e-12) {
            return {0.0, 0.0, 0.0};
        }
        std::swap(m[col], m[pivot]);
        for (size_t r = 0; r < 3; ++r) {
            if (r != col) {
                const double f = m[r][col] / m[col][col];
                for (size_t c = col; c < 4; ++c) {
                    m[r][c] -= f * m[col][c];
                }
            }
        }
    }
    return {m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]};
}

__attribute__((format(printf, 1, 2))) std::string line(const char* format, ...) {
    char buffer[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof(buffer), format, args);
    va_end(args);
    return buffer;
}

std::string size_text(const Resolution& r) {
    return std::to_string(r.width) + "x" + std::to_string(r.height);
}

const char* format_name(ImageFormat f) {
    return f == ImageFormat::kPng ? "png" : f == ImageFormat::kPpm ? "ppm" : "none";
}

nlohmann::json stats_json(const FrameStats& s) {
    return {{"frame_ms_median", s.frame_median},
            {"frame_ms_p95", s.frame_p95},
            {"gpu_ms_median", s.gpu_median},
            {"gpu_ms_p95", s.gpu_p95},
            {"frames", s.frames}};
}

nlohmann::json memory_json(const CaptureMemoryResult& m) {
    return {{"width", m.run.width},
            {"height", m.run.height},
            {"short_run_frames", m.run.short_frames},
            {"long_run_frames", m.run.frames},
            {"peak_rss_mib_short", m.rss_short_mib},
            {"peak_rss_mib_long", m.rss_long_mib},
            {"minor_faults_per_frame_long", m.faults_per_frame_long},
            {"command_buffers_recorded", m.command_buffers_recorded},
            {"frames_in_flight", m.frames_in_flight},
            {"pipelines", m.pipelines}};
}

nlohmann::json overlap_json(const OverlapResult& o) {
    return {{"format", format_name(o.format)},
            {"frames", o.run.frames},
            {"width", o.run.width},
            {"height", o.run.height},
            {"encoder_threads", o.threads},
            {"capture_s", o.capture_s},
            {"capture_process_s", o.process_s},
            {"render_only_s", o.render_only_s},
            {"encode_only_s", o.encode_only_s},
            {"capture_over_slower", o.ratio()}};
}

nlohmann::json tunables_json(const TunablesResult& t) {
    return {{"frames", t.run.frames},
            {"width", t.run.width},
            {"height", t.run.height},
            {"repeats", t.run.repeats},
            {"plain_s", t.plain_s},
            {"tuned_s", t.tuned_s},
            {"plain_over_tuned", t.ratio()},
            {"plain_minor_faults_per_frame", t.plain_faults_per_frame},
            {"tuned_minor_faults_per_frame", t.tuned_faults_per_frame}};
}

nlohmann::json render_only_json(const RenderOnlyResult& r) {
    return {{"width", r.run.width},     {"height", r.run.height},
            {"long_run", r.run.frames}, {"short_run", r.run.short_frames},
            {"repeats", r.run.repeats}, {"ms_per_frame", r.ms_per_frame}};
}

/// The child-process figures as sentences, one a line (the text table and bench.md share them).
std::string process_sentences(const BenchResults& r, const char* bullet = "") {
    const CaptureMemoryResult& m = r.memory;
    const TunablesResult& t = r.tunables;
    const RenderOnlyResult& ro = r.render_only;
    std::string out;
    for (const OverlapResult& o : r.overlap) {
        if (bullet[0] != '\0') {
            break;  // Markdown has them as a table
        }
        out += line(
            "capture %s %d frames %ux%u, %u encoder threads: capture %.3f s (process %.3f s), "
            "render only %.3f s, encode only %.3f s, capture / slower = %.2f\n",
            format_name(o.format), o.run.frames, o.run.width, o.run.height, o.threads, o.capture_s,
            o.process_s, o.render_only_s, o.encode_only_s, o.ratio());
    }
    out += line(
        "%speak RSS of a %ux%u PNG capture (child process, its VmHWM): %.1f MiB for %d frames, "
        "%.1f MiB for %d; %.2f minor faults per frame in between; %llu command buffers recorded "
        "for %llu frame slots, %zu pipeline(s)\n",
        bullet, m.run.width, m.run.height, m.rss_short_mib, m.run.short_frames, m.rss_long_mib,
        m.run.frames, m.faults_per_frame_long,
        static_cast<unsigned long long>(m.command_buffers_recorded),
        static_cast<unsigned long long>(m.frames_in_flight), m.pipelines);
    out += line(
        "%sglibc tunables (%d-frame %ux%u PNG capture, median of %d alternating pairs): %.3f s "
        "plain, %.3f s with GLIBC_TUNABLES keeping memory, plain / tuned = %.2f; minor faults per "
        "frame (start-up included) %.1f and %.1f\n",
        bullet, t.run.frames, t.run.width, t.run.height, t.run.repeats, t.plain_s, t.tuned_s,
        t.ratio(), t.plain_faults_per_frame, t.tuned_faults_per_frame);
    out += line(
        "%srender-only frame (%ux%u, (--frames %d --format none − --frames %d) / %d, median of "
        "%d): %.3f ms\n",
        bullet, ro.run.width, ro.run.height, ro.run.frames, ro.run.short_frames,
        ro.run.frames - ro.run.short_frames, ro.run.repeats, ro.ms_per_frame);
    out += line(
        "%sstart-up to the first image on disk (vkshade --frames 1, 800x600, median of %d): "
        "cold cache %.3f s, warm cache %.3f s\n",
        bullet, r.startup.runs, r.startup.cold_s, r.startup.warm_s);
    return out;
}

}  // namespace

nlohmann::json describe_machine(const engine::Context& context) {
    const engine::DeviceInfo& d = context.device_info();
    const char* lp_threads = std::getenv("LP_NUM_THREADS");
    return {{"cpu", cpu_model()},
            {"cpu_threads", std::thread::hardware_concurrency()},
            {"device", d.name},
            {"driver", d.driver_name + " " + d.driver_info},
            {"lp_num_threads", lp_threads != nullptr ? lp_threads : "default"}};
}

std::vector<CostFit> fit_costs(const std::vector<GridRow>& grid) {
    std::vector<CostFit> fits;
    for (engine::Shading shading : {engine::Shading::kPhong, engine::Shading::kGouraud}) {
        std::array<std::array<double, 4>, 3> normal{};  // normal equations [XᵀX | Xᵀy]
        std::vector<std::pair<std::array<double, 3>, double>> points;
        for (const GridRow& row : grid) {
            if (row.shading != shading) {
                continue;
            }
            const std::array<double, 3> x{1.0, row.size.megapixels(), double(row.triangles) * 1e-6};
            const double y = row.stats.frame_median - row.floor_ms;
            points.push_back({x, y});
            // Relative least squares: the rows span 0.1 ms to 500 ms, and an unweighted fit
            // would only fit the largest (and, on a shared machine, noisiest) ones.
            const double scale = std::max(std::abs(y), 0.05);
            const double w = 1.0 / (scale * scale);
            for (size_t i = 0; i < 3; ++i) {
                for (size_t j = 0; j < 3; ++j) {
                    normal[i][j] += w * x[i] * x[j];
                }
                normal[i][3] += w * x[i] * y;
            }
        }
        const std::array<double, 3> k = solve3(normal);
        double sq = 0.0;
        for (const auto& [x, y] : points) {
            const double r = y - (k[0] + k[1] * x[1] + k[2] * x[2]);
            sq += r * r;
        }
        const double rms = points.empty() ? 0.0 : std::sqrt(sq / double(points.size()));
        fits.push_back({shading, k[0], k[1], k[2], rms});
    }
    return fits;
}

std::string format_table(const BenchResults& r) {
    std::string out = "vkshade bench on " + r.machine["device"].get<std::string>() + " (" +
                      r.machine["cpu"].get<std::string>() + ", " +
                      std::to_string(r.machine["cpu_threads"].get<unsigned>()) + " threads)" +
                      (r.quick ? " --quick" : "") + "\n";
    out +=
        "mode     size        mesh          triangles  frame med  p95  gpu med   p95  above "
        "floor\n";
    for (const GridRow& g : r.grid) {
        out += line("%-8s %-11s %-12s %10zu %8.2f %5.2f %8.2f %5.2f %12.2f\n",
                    engine::to_string(g.shading), size_text(g.size).c_str(), g.mesh.c_str(),
                    g.triangles, g.stats.frame_median, g.stats.frame_p95, g.stats.gpu_median,
                    g.stats.gpu_p95, g.stats.frame_median - g.floor_ms);
    }
    out += "floor (clear only):\n";
    for (const FloorRow& f : r.floors) {
        out += line("  %-11s frame med %.2f p95 %.2f gpu med %.2f p95 %.2f ms\n",
                    size_text(f.size).c_str(), f.stats.frame_median, f.stats.frame_p95,
                    f.stats.gpu_median, f.stats.gpu_p95);
    }
    for (const CostFit& c : r.fits) {
        out += line(
            "fit %-8s %.3f ms per megapixel, %.3f ms per million triangles, %+.3f ms "
            "(rms residual %.3f ms)\n",
            engine::to_string(c.shading), c.ms_per_megapixel, c.ms_per_mtriangle, c.intercept_ms,
            c.rms_residual_ms);
    }
    out += "terms (" + size_text(r.terms_size) + ", " + r.terms_mesh + "):\n";
    for (const TermsRow& t : r.terms) {
        out += line("  %-8s %-13s %-36s frame med %.2f gpu med %.2f ms\n",
                    engine::to_string(t.shading), t.label.c_str(), t.variant.c_str(),
                    t.stats.frame_median, t.stats.gpu_median);
    }
    out += process_sentences(r);
    return out;
}

nlohmann::json to_json(const BenchResults& r) {
    nlohmann::json grid = nlohmann::json::array(), floors = nlohmann::json::array(),
                   fits = nlohmann::json::array(), terms = nlohmann::json::array(),
                   overlap = nlohmann::json::array();
    for (const GridRow& g : r.grid) {
        nlohmann::json j = stats_json(g.stats);
        j.update({{"mode", engine::to_string(g.shading)},
                  {"width", g.size.width},
                  {"height", g.size.height},
                  {"mesh", g.mesh},
                  {"triangles", g.triangles},
                  {"floor_ms", g.floor_ms},
                  {"above_floor_ms", g.stats.frame_median - g.floor_ms}});
        grid.push_back(j);
    }
    for (const FloorRow& f : r.floors) {
        nlohmann::json j = stats_json(f.stats);
        j.update({{"width", f.size.width}, {"height", f.size.height}});
        floors.push_back(j);
    }
    for (const CostFit& c : r.fits) {
        fits.push_back({{"mode", engine::to_string(c.shading)},
                        {"ms_per_megapixel", c.ms_per_megapixel},
                        {"ms_per_million_triangles", c.ms_per_mtriangle},
                        {"intercept_ms", c.intercept_ms},
                        {"rms_residual_ms", c.rms_residual_ms}});
    }
    for (const TermsRow& t : r.terms) {
        nlohmann::json j = stats_json(t.stats);
        j.update(
            {{"mode", engine::to_string(t.shading)}, {"terms", t.label}, {"variant", t.variant}});
        terms.push_back(j);
    }
    for (const OverlapResult& o : r.overlap) {
        overlap.push_back(overlap_json(o));
    }
    return {{"quick", r.quick},
            {"machine", r.machine},
            {"grid", grid},
            {"floors", floors},
            {"fit", fits},
            {"terms",
             {{"width", r.terms_size.width},
              {"height", r.terms_size.height},
              {"mesh", r.terms_mesh},
              {"rows", terms}}},
            {"memory", memory_json(r.memory)},
            {"overlap", overlap},
            {"tunables", tunables_json(r.tunables)},
            {"render_only", render_only_json(r.render_only)},
            {"startup",
             {{"runs", r.startup.runs},
              {"cold_cache_s", r.startup.cold_s},
              {"warm_cache_s", r.startup.warm_s}}}};
}

std::string to_markdown(const BenchResults& r) {
    std::string md =
        "# vkshade bench\n\nMeasured with `vkshade bench --markdown docs/bench.md` on " +
        r.machine["cpu"].get<std::string>() + " (" +
        std::to_string(r.machine["cpu_threads"].get<unsigned>()) + " threads), " +
        r.machine["device"].get<std::string>() + ", " + r.machine["driver"].get<std::string>() +
        ", LP_NUM_THREADS=" + r.machine["lp_num_threads"].get<std::string>() +
        ". Milliseconds per frame: frame = interval between frame completions in a "
        "two-frames-in-flight loop without read-back or image writing (what `--format none` "
        "renders), GPU = timestamp queries around the render pass; medians and 95th "
        "percentiles; \"above floor\" subtracts the clear-only frame of the same size.\n\n";
    md +=
        "| mode | size | mesh | triangles | frame median | frame p95 | GPU median | GPU p95 | "
        "above floor |\n|---|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const GridRow& g : r.grid) {
        md += line("| %s | %s | %s | %zu | %.2f | %.2f | %.2f | %.2f | %.2f |\n",
                   engine::to_string(g.shading), size_text(g.size).c_str(), g.mesh.c_str(),
                   g.triangles, g.stats.frame_median, g.stats.frame_p95, g.stats.gpu_median,
                   g.stats.gpu_p95, g.stats.frame_median - g.floor_ms);
    }
    md +=
        "\n| floor (clear only) | frame median | frame p95 | GPU median | GPU p95 |\n"
        "|---|---:|---:|---:|---:|\n";
    for (const FloorRow& f : r.floors) {
        md += line("| %s | %.2f | %.2f | %.2f | %.2f |\n", size_text(f.size).c_str(),
                   f.stats.frame_median, f.stats.frame_p95, f.stats.gpu_median, f.stats.gpu_p95);
    }
    md +=
        "\n| fit (ms above floor) | per megapixel | per million triangles | intercept | rms "
        "residual |\n|---|---:|---:|---:|---:|\n";
    for (const CostFit& c : r.fits) {
        md += line("| %s | %.3f | %.3f | %.3f | %.3f |\n", engine::to_string(c.shading),
                   c.ms_per_megapixel, c.ms_per_mtriangle, c.intercept_ms, c.rms_residual_ms);
    }
    md += "\nTerms left out (" + size_text(r.terms_size) + ", " + r.terms_mesh +
          "): the specialization-constant variant each frame used.\n\n"
          "| mode | terms | variant | frame median | GPU median |\n|---|---|---|---:|---:|\n";
    for (const TermsRow& t : r.terms) {
        md += line("| %s | %s | `%s` | %.2f | %.2f |\n", engine::to_string(t.shading),
                   t.label.c_str(), t.variant.c_str(), t.stats.frame_median, t.stats.gpu_median);
    }
    md +=
        "\n| capture (child process) | frames | size | encoder threads | capture s | process s "
        "| render only s | encode only s | capture / slower |\n"
        "|---|---:|---|---:|---:|---:|---:|---:|---:|\n";
    for (const OverlapResult& o : r.overlap) {
        md += line("| %s | %d | %ux%u | %u | %.3f | %.3f | %.3f | %.3f | %.2f |\n",
                   format_name(o.format), o.run.frames, o.run.width, o.run.height, o.threads,
                   o.capture_s, o.process_s, o.render_only_s, o.encode_only_s, o.ratio());
    }
    md += "\n" + process_sentences(r, "- ");
    return md;
}

}  // namespace app
