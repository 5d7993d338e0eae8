// app/report/report_writer.cpp — report.csv, report.json, the error maps (.npy) and the plotting
// script.
#include "app/report/report_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/common/install_paths.h"
#include "app/common/json_text.h"
#include "engine/core/atomic_file.h"
#include "engine/image/png.h"

extern char** environ;

namespace app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<uint8_t> bytes_of(const std::string& text) {
    return {text.begin(), text.end()};
}

/// A finite number, or null (JSON has no infinity: a PSNR of +inf means "no error").
json number(double value) {
    return std::isfinite(value) ? json(value) : json(nullptr);
}

json case_json(const CaseResult& c) {
    return {{"mode", engine::to_string(c.shading)},
            {"lighting", engine::to_string(c.lighting)},
            {"rings", c.rings},
            {"segments", c.segments},
            {"shininess", c.shininess},
            {"triangles", c.triangles},
            {"rmse", c.error.rmse},
            {"max_abs", c.error.max_abs},
            {"p999", c.error.p999},
            {"psnr_db", number(c.error.psnr_db)},
            {"frac_over_1lsb", c.error.frac_over_1lsb},
            {"compared_pixels", c.error.compared},
            {"band_fraction", c.band_fraction},
            {"non_finite", c.non_finite},
            {"gpu_ms", c.gpu_ms},
            {"cpu_ms", c.cpu_ms},
            {"frames", c.frames}};
}

json answer_json(const ReportData& data, double shininess) {
    json a = {{"shininess", shininess}, {"target_rmse", kTargetRmse}};
    for (engine::Shading s : {engine::Shading::kGouraud, engine::Shading::kPhong}) {
        const auto best = coarsest_reaching(data.sweep, shininess, s, kTargetRmse);
        a[engine::to_string(s)] =
            best
                ? json{{"rings", best->rings}, {"gpu_ms", best->gpu_ms}, {"rmse", best->error.rmse}}
                : json(nullptr);
    }
    return a;
}

json report_json(const ReportData& data) {
    const SweepConfig& cfg = data.sweep.config;
    json doc;
    doc["device"] = {{"name", data.device.name},
                     {"driver", data.device.driver_name + " " + data.device.driver_info},
                     {"api", engine::version_string(data.device.api_version)}};
    doc["config"] = {{"rings", cfg.rings},   {"shininess", cfg.shininess},
                     {"width", cfg.width},   {"height", cfg.height},
                     {"frames", cfg.frames}, {"command", utf8_or_escaped(data.command)}};
    doc["sweep_wall_s"] = data.sweep.wall_s;
    doc["total_wall_s"] = data.total_wall_s;
    for (const CaseResult& c : data.sweep.cases) {
        doc["cases"].push_back(case_json(c));
    }
    for (const NormalErrorRow& n : data.sweep.normals) {
        doc["normals"].push_back({{"rings", n.rings},
                                  {"weighting", to_string(n.weighting)},
                                  {"max_deg", n.max_deg},
                                  {"mean_deg", n.mean_deg}});
    }
    for (double s : cfg.shininess) {
        doc["answers"].push_back(answer_json(data, s));
        for (engine::Shading mode : {engine::Shading::kGouraud, engine::Shading::kPhong}) {
            const int min_rings = asymptotic_min_rings(s);
            const auto slope = loglog_slope(data.sweep, s, mode, min_rings);
            doc["slopes"].push_back({{"shininess", s},
                                     {"mode", engine::to_string(mode)},
                                     {"min_rings", min_rings},
                                     {"slope", slope ? json(*slope) : json(nullptr)}});
        }
    }
    for (const ErrorMap& m : data.sweep.maps) {
        doc["maps"].push_back({{"mode", engine::to_string(m.shading)},
                               {"rings", m.rings},
                               {"shininess", m.shininess},
                               {"error", map_path_stem(m) + "_error.npy"},
                               {"image", map_path_stem(m) + "_image.png"}});
    }
    for (const ExtremeResult& e : data.extreme) {
        doc["extreme"].push_back({{"name", e.name},
                                  {"what", e.what},
                                  {"max_error", e.max_error},
                                  {"tolerance", e.tolerance},
                                  {"frac_over_tolerance", e.frac_over_tolerance},
                                  {"allowed_fraction", e.allowed_fraction},
                                  {"against", e.against_baseline ? "baseline" : "reference"},
                                  {"non_finite", e.non_finite},
                                  {"pass", e.pass}});
    }
    for (const RefusalResult& r : data.refused) {
        doc["refused"].push_back({{"flag", r.input.flag},
                                  {"value", r.input.value},
                                  {"refused", r.refused},
                                  {"message", r.message}});
    }
    return doc;
}

std::string report_csv(const ReportData& data) {
    std::string csv =
        "mode,rings,segments,shininess,triangles,rmse,max_abs,p999,psnr_db,frac_over_1lsb,"
        "band_fraction,gpu_ms,cpu_ms,frames,lighting\n";
    for (const CaseResult& c : data.sweep.cases) {
        char line[320];
        std::snprintf(line, sizeof line,
                      "%s,%d,%d,%g,%llu,%.6e,%.6e,%.6e,%.3f,%.6f,%.5f,%.4f,%.4f,%d,%s\n",
                      engine::to_string(c.shading), c.rings, c.segments, c.shininess,
                      static_cast<unsigned long long>(c.triangles), c.error.rmse, c.error.max_abs,
                      c.error.p999, c.error.psnr_db, c.error.frac_over_1lsb, c.band_fraction,
                      c.gpu_ms, c.cpu_ms, c.frames, engine::to_string(c.lighting));
        csv += line;
    }
    return csv;
}

/// A float32 array of shape (height, width) in NumPy's .npy format (version 1.0).
std::vector<uint8_t> npy_bytes(const ErrorMap& m) {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                         std::to_string(m.height) + ", " + std::to_string(m.width) + "), }";
    // Magic (6) + version (2) + length (2) + header, padded with spaces to a multiple of 64.
    while ((10 + header.size() + 1) % 64 != 0) {
        header += ' ';
    }
    header += '\n';
    std::vector<uint8_t> out = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0};
    out.push_back(static_cast<uint8_t>(header.size() & 0xff));
    out.push_back(static_cast<uint8_t>(header.size() >> 8));
    out.insert(out.end(), header.begin(), header.end());
    const size_t offset = out.size();
    out.resize(offset + m.error.size() * sizeof(float));
    std::memcpy(out.data() + offset, m.error.data(), m.error.size() * sizeof(float));
    return out;
}

}  // namespace

std::string map_path_stem(const ErrorMap& m) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "maps/%s_r%d_s%g", engine::to_string(m.shading), m.rings,
                  m.shininess);
    return buffer;
}

engine::Result<void> write_report_maps(const std::vector<ErrorMap>& maps, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir / "maps", ec);
    if (ec) {
        return engine::fail(engine::Error::Kind::kIo,
                            "cannot create " + (dir / "maps").string() + ": " + ec.message());
    }
    for (const ErrorMap& m : maps) {
        const fs::path stem = dir / map_path_stem(m);
        if (auto w = engine::write_file_atomic(stem.string() + "_error.npy", npy_bytes(m)); !w) {
            return w;
        }
        if (auto w = engine::write_png(stem.string() + "_image.png", engine::to_rgba8(m.image));
            !w) {
            return w;
        }
    }
    return {};
}

/// Runs `/usr/bin/python3 script dir`, its output to dir/plots.log.
engine::Result<void> run_report_plots(const fs::path& dir) {
    const fs::path script = plot_script_path();
    if (!fs::exists(script)) {
        return engine::fail(
            engine::Error::Kind::kIo,
            "the plotting script " + script.string() + " is missing; the data files are written");
    }
    const std::string python = "/usr/bin/python3";
    const std::string log = (dir / "plots.log").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::string script_arg = script.string(), dir_arg = dir.string();
    std::vector<char*> argv{const_cast<char*>(python.c_str()), script_arg.data(), dir_arg.data(),
                            nullptr};
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    int status = 0;
    if (spawned != 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0) {
        return engine::fail(engine::Error::Kind::kIo,
                            "plotting with " + python + " " + script.string() +
                                " failed (python3-matplotlib installed?); see " + log);
    }
    return {};
}

fs::path plot_script_path() {
    // Beside the executable in a build tree, share/vkshade/ of an install, else the source tree's.
    std::error_code ec;
    const fs::path found = find_data_file("report_plots.py");
    return fs::exists(found, ec) ? found : fs::path(VKSHADE_REPORT_PLOTS_SOURCE);
}

std::string report_markdown(const ReportData& data);  // app/report/report_markdown.cpp

engine::Result<void> write_report(const ReportData& data, const fs::path& dir) {
    if (auto w = write_report_tables(data, dir); !w) {
        return w;
    }
    if (auto w = write_report_maps(data.sweep.maps, dir); !w) {
        return w;
    }
    return run_report_plots(dir);
}

engine::Result<void> write_report_tables(const ReportData& data, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        return engine::fail(engine::Error::Kind::kIo,
                            "--out: cannot create " + dir.string() + ": " + ec.message());
    }
    const std::pair<const char*, std::string> files[] = {
        {"report.csv", report_csv(data)},
        {"report.json", json_text(report_json(data), 2) + "\n"},
        {"report.md", report_markdown(data)}};
    for (const auto& [name, text] : files) {
        if (auto w = engine::write_file_atomic(dir / name, bytes_of(text)); !w) {
            return w;
        }
    }
    return {};
}

}  // namespace app
