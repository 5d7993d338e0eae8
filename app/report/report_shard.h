// app/report/report_shard.h — `vkshade report` split across machines: `--shard I/N` runs block I of
// the sweep's cases and of the extreme cases and writes a shard record; `--merge DIR...` reads the
// records and writes the report one run would.
//
// The cases are numbered in the sweep's order (rings, then shading, then shininess) and split as
// the capture's frames are (app/cli/shard_option.h), so the shards' cases, put in index order, are
// the single run's. A shard writes report-shard-I-of-N.json (the cases' results, device, wall
// times) and maps/ for the error maps of its cases; the merge adds what needs no GPU (vertex
// normals, the refused inputs), checks that the records are every shard of one sweep before it
// writes anything, copies the maps and draws the plots.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli/shard_option.h"
#include "app/report/report_writer.h"
#include "engine/core/error.h"

namespace app {

/// One shard's part of a report.
struct ReportShard {
    Shard shard;
    Block cases;    ///< its sweep cases, by number
    Block extreme;  ///< its extreme cases, by number in extreme_cases()'s order
    int cases_total = 0;
    int extreme_total = 0;
    ReportData data;  ///< its cases, maps and extreme results; device, command, wall times
};

/// "report-shard-1-of-4.json".
std::string report_shard_record_name(const Shard& shard);

/// Writes the shard's record and its maps into `dir` (created).
engine::Result<void> write_report_shard(const ReportShard& shard, const std::filesystem::path& dir);

/// The report that the shards in `dirs` make together.
struct MergedReport {
    ReportData data;
    std::vector<std::filesystem::path>
        map_dirs;  ///< for each of data.sweep.maps, its shard's folder
};

/// Reads and checks the shard records in `dirs`: an unreadable folder, a folder without a record,
/// a damaged record, shards of another shard count or sweep, a shard twice, a record whose cases
/// are not its block (half-written or foreign), a missing shard or map file are kInvalidInput,
/// one line naming the folder or file. `command` is quoted in report.md.
engine::Result<MergedReport> read_report_shards(const std::vector<std::filesystem::path>& dirs,
                                                const std::string& command);

/// Writes report.md, .csv, .json into `out`, copies the maps and draws the plots.
engine::Result<void> write_merged_report(const MergedReport& report,
                                         const std::filesystem::path& out);

}  // namespace app
