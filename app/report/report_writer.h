// app/report/report_writer.h — the files `vkshade report` writes: report.md, report.csv,
// report.json, the error maps for the heat maps, and the plots (drawn by app/report/report_plots.py
// with matplotlib).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/report/report_extreme.h"
#include "app/report/report_sweep.h"
#include "engine/core/context.h"
#include "engine/core/error.h"

namespace app {

/// Everything one report shows.
struct ReportData {
    SweepResult sweep;
    std::vector<ExtremeResult> extreme;
    std::vector<RefusalResult> refused;
    engine::DeviceInfo device;
    std::string command;  ///< how the report was run, quoted in report.md
    double total_wall_s = 0.0;
};

/// RMSE the report asks each mode to reach: one 8-bit step.
inline constexpr double kTargetRmse = 1.0 / 255.0;

/// Writes report.csv, report.json, report.md and maps/*.npy into `dir` (created), then runs the
/// plotting script, which adds the PNG plots. Files are written whole (temporary file + rename).
engine::Result<void> write_report(const ReportData& data, const std::filesystem::path& dir);

/// The parts of write_report, for `vkshade report --merge` (app/report/report_shard.h), whose
/// maps were written by the shards: report.csv, report.json and report.md into `dir` (created);
/// maps/<stem>_error.npy and _image.png for each map; the plots from those files.
engine::Result<void> write_report_tables(const ReportData& data, const std::filesystem::path& dir);
engine::Result<void> write_report_maps(const std::vector<ErrorMap>& maps,
                                       const std::filesystem::path& dir);
engine::Result<void> run_report_plots(const std::filesystem::path& dir);

/// "maps/phong_r16_s512": where a map's files go under a report's folder, less "_error.npy" or
/// "_image.png".
std::string map_path_stem(const ErrorMap& map);

/// The plotting script: next to the executable (a build tree), in share/vkshade/ of an install,
/// else in the source tree.
std::filesystem::path plot_script_path();

/// What `vkshade report` exits with after writing its files: 0 when every extreme case passes and
/// every bad input was refused, else kChecksFailed. `summary` gets the line it prints:
/// "vkshade report: 2 of 39 extreme cases fail: shininess_1e6_phong, ...; see DIR/report.md".
inline constexpr int kChecksFailed = 3;
int report_exit_code(const ReportData& data, const std::filesystem::path& dir,
                     std::string& summary);

/// The report's findings as Markdown bullet points, computed from the data (also in report.md).
std::string findings(const ReportData& data);

}  // namespace app
