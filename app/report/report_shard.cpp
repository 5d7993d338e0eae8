// app/report/report_shard.cpp — report shard records on disk: written by `vkshade report --shard`,
// found, checked and put together by `vkshade report --merge` (app/report/report_shard.h).
#include "app/report/report_shard.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include "app/common/json_text.h"
#include "app/common/record_folders.h"
#include "app/report/report_shard_json.h"
#include "engine/core/atomic_file.h"

namespace app {
namespace {

namespace fs = std::filesystem;
using engine::Result;
using nlohmann::json;

constexpr std::string_view kPrefix = "report-shard-";

std::unexpected<engine::Error> invalid(const std::string& message) {
    return engine::invalid_input("report --merge: " + message);
}

/// A shard record and where it was found.
struct Found {
    fs::path dir;
    fs::path path;
    ReportShard shard;
};

/// What a report shard's record is called, and how report --merge words its errors.
RecordKind report_shard_records() {
    return {
        "report --merge: ",
        [](const std::string& name) { return parse_shard_file_name(kPrefix, name).has_value(); },
        " holds no report shard record (report-shard-I-of-N.json): is it the --out of a "
        "vkshade report --shard run?",
        "no shard folders given"};
}

Result<Found> read_record(const fs::path& dir, const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return invalid("cannot read " + path.string() + " (" + std::strerror(errno) + ")");
    }
    std::ostringstream text;
    text << in.rdbuf();
    const json doc = json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
    auto shard = doc.is_discarded() ? std::nullopt : report_shard_from_json(doc);
    if (!shard) {
        return invalid(path.string() +
                       " is not a report shard record (not JSON, or a field is missing)");
    }
    if (parse_shard_file_name(kPrefix, path.filename().string()) != shard->shard) {
        return invalid(path.string() + " says it is shard " + to_string(shard->shard) +
                       ", not the one its name says");
    }
    return Found{dir, path, std::move(*shard)};
}

bool same_config(const SweepConfig& a, const SweepConfig& b) {
    return a.rings == b.rings && a.shininess == b.shininess && a.width == b.width &&
           a.height == b.height && a.frames == b.frames;
}

/// Whether `r` is a whole shard of the sweep `ref` is a shard of.
Result<void> check_record(const Found& ref, const Found& r) {
    const std::string p = r.path.string(), q = ref.path.string();
    const ReportShard& s = r.shard;
    if (s.shard.count != ref.shard.shard.count) {
        return invalid(p + " is one of " + std::to_string(s.shard.count) + " shards, but " + q +
                       " one of " + std::to_string(ref.shard.shard.count) +
                       ": they are not shards of one report");
    }
    if (!same_config(s.data.sweep.config, ref.shard.data.sweep.config) ||
        s.extreme_total != ref.shard.extreme_total) {
        return invalid(p + " is a shard of another sweep than " + q +
                       " (rings, shininess, size or frames differ)");
    }
    if (s.cases_total != static_cast<int>(sweep_case_count(s.data.sweep.config)) ||
        s.cases != shard_block(s.shard, s.cases_total) ||
        s.extreme != shard_block(s.shard, s.extreme_total)) {
        return invalid(p + " does not cover block " + to_string(s.shard) +
                       " of the sweep's cases and extreme cases");
    }
    if (static_cast<int>(s.data.sweep.cases.size()) != s.cases.size() ||
        static_cast<int>(s.data.extreme.size()) != s.extreme.size()) {
        return invalid(p + " is half-written: it holds " +
                       std::to_string(s.data.sweep.cases.size()) + " of its " +
                       std::to_string(s.cases.size()) + " cases; rerun that shard");
    }
    for (const ErrorMap& m : s.data.sweep.maps) {
        for (const char* suffix : {"_error.npy", "_image.png"}) {
            const fs::path file = r.dir / (map_path_stem(m) + suffix);
            if (std::error_code ec; !fs::is_regular_file(file, ec)) {
                return invalid(file.string() + " is missing (an error map of " + p + ")");
            }
        }
    }
    return {};
}

/// The records in index order; a doubled or missing index is an error.
Result<std::vector<Found>> by_index(std::vector<Found> all) {
    const int count = all.front().shard.shard.count;
    std::vector<std::optional<Found>> slots(static_cast<size_t>(count));
    for (Found& r : all) {
        auto& slot = slots[static_cast<size_t>(r.shard.shard.index)];
        if (slot) {
            return invalid("shard " + to_string(r.shard.shard) + " is in both " +
                           slot->path.string() + " and " + r.path.string() +
                           " (overlapping shards)");
        }
        slot = std::move(r);
    }
    std::string missing;
    for (int i = 0; i < count; ++i) {
        if (!slots[static_cast<size_t>(i)]) {
            missing += (missing.empty() ? "" : ", ") + std::to_string(i);
        }
    }
    if (!missing.empty()) {
        return invalid("shard(s) " + missing + " of " + std::to_string(count) +
                       " missing: no folder given holds its record");
    }
    std::vector<Found> ordered;
    for (auto& slot : slots) {
        ordered.push_back(std::move(*slot));
    }
    return ordered;
}

/// The report of the shards, in index order: the single run's cases, maps and extreme results in
/// the single run's order, and what needs no GPU computed here.
MergedReport assemble(const std::vector<Found>& shards, const std::string& command) {
    MergedReport out;
    ReportData& d = out.data;
    d.sweep.config = shards.front().shard.data.sweep.config;
    d.device = shards.front().shard.data.device;
    d.command = command;
    for (const Found& f : shards) {
        const ReportData& part = f.shard.data;
        d.sweep.cases.insert(d.sweep.cases.end(), part.sweep.cases.begin(), part.sweep.cases.end());
        for (const ErrorMap& m : part.sweep.maps) {
            d.sweep.maps.push_back(m);
            out.map_dirs.push_back(f.dir);
        }
        d.extreme.insert(d.extreme.end(), part.extreme.begin(), part.extreme.end());
        d.sweep.wall_s += part.sweep.wall_s;
        d.total_wall_s += part.total_wall_s;
    }
    d.sweep.normals = normal_errors(d.sweep.config.rings);
    for (const RefusedInput& input : refused_inputs()) {
        d.refused.push_back(check_refusal(input));
    }
    return out;
}

Result<void> copy_whole(const fs::path& from, const fs::path& to) {
    const fs::path tmp = to.string() + ".tmp";
    std::error_code ec;
    fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
    if (!ec) {
        fs::rename(tmp, to, ec);
    }
    if (ec) {
        return engine::fail(engine::Error::Kind::kIo, "report --merge: cannot copy " +
                                                          from.string() + " to " + to.string() +
                                                          " (" + ec.message() + ")");
    }
    return {};
}

}  // namespace

std::string report_shard_record_name(const Shard& shard) {
    return shard_file_name(kPrefix, shard);
}

Result<void> write_report_shard(const ReportShard& s, const fs::path& dir) {
    // The maps first and the record last: a folder with a record holds its whole shard.
    if (auto maps = write_report_maps(s.data.sweep.maps, dir); !maps) {
        return maps;
    }
    const std::string text = json_text(report_shard_json(s), 2) + "\n";
    return engine::write_file_atomic(dir / report_shard_record_name(s.shard),
                                     {text.begin(), text.end()});
}

Result<MergedReport> read_report_shards(const std::vector<fs::path>& dirs,
                                        const std::string& command) {
    auto read = read_record_folders<Found>(dirs, report_shard_records(), read_record);
    if (!read) {
        return std::unexpected(read.error());
    }
    std::vector<Found> all = std::move(*read);
    for (const Found& r : all) {
        if (auto checked = check_record(all.front(), r); !checked) {
            return std::unexpected(checked.error());
        }
    }
    auto ordered = by_index(std::move(all));
    if (!ordered) {
        return std::unexpected(ordered.error());
    }
    return assemble(*ordered, command);
}

Result<void> write_merged_report(const MergedReport& report, const fs::path& out) {
    if (auto tables = write_report_tables(report.data, out); !tables) {
        return tables;
    }
    std::error_code ec;
    fs::create_directories(out / "maps", ec);
    for (size_t i = 0; i < report.data.sweep.maps.size(); ++i) {
        for (const char* suffix : {"_error.npy", "_image.png"}) {
            const std::string name = map_path_stem(report.data.sweep.maps[i]) + suffix;
            if (fs::equivalent(report.map_dirs[i] / name, out / name, ec)) {
                continue;  // merged in the folder the shards shared
            }
            if (auto copied = copy_whole(report.map_dirs[i] / name, out / name); !copied) {
                return copied;
            }
        }
    }
    return run_report_plots(out);
}

}  // namespace app
