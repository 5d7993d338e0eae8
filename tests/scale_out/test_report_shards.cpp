// tests/scale_out/test_report_shards.cpp — `vkshade report --shard I/N` and `--merge DIR...`: the
// merged report is the single run's (every number but the timings, the maps byte for byte, the
// same plots), and bad shards are refused with one line, exit 2, nothing written.
//
// The small sweep (--quick --size 160x120) runs once whole and once in 2 shards, side by side.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/scale_out/shard_runs.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using vkshade_test::Child;
using vkshade_test::fresh_dir;
using vkshade_test::read_file;
using vkshade_test::read_json;
using vkshade_test::RunOutput;
using vkshade_test::test_dir;
using vkshade_test::vkshade;

const std::vector<std::string> kSweep = {"report", "--quick", "--size", "160x120"};

std::vector<std::string> report_args(const fs::path& out, const std::string& shard = "") {
    std::vector<std::string> args = kSweep;
    args.insert(args.end(), {"--out", out.string()});
    if (!shard.empty()) {
        args.insert(args.end(), {"--shard", shard});
    }
    return args;
}

/// report.json without what differs from run to run: times and the command line.
json without_timings(json doc) {
    doc.erase("sweep_wall_s");
    doc.erase("total_wall_s");
    doc["config"].erase("command");
    for (json& c : doc["cases"]) {
        c.erase("gpu_ms");
        c.erase("cpu_ms");
    }
    for (json& a : doc["answers"]) {
        for (const char* mode : {"phong", "gouraud"}) {
            if (a[mode].is_object()) {
                a[mode].erase("gpu_ms");
            }
        }
    }
    return doc;
}

/// report.csv without its gpu_ms and cpu_ms columns (the 12th and 13th of 15).
std::string csv_without_timings(const std::string& csv) {
    std::istringstream in(csv);
    std::string line, out;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream row(line);
        for (std::string cell; std::getline(row, cell, ',');) {
            cells.push_back(cell);
        }
        if (cells.size() == 15) {
            cells.erase(cells.begin() + 11, cells.begin() + 13);
        }
        for (const std::string& c : cells) {
            out += c + ",";
        }
        out += "\n";
    }
    return out;
}

/// report.md with every number masked: the same text, tables and findings around the numbers
/// (the numbers themselves are compared through report.json and report.csv).
std::string md_skeleton(const std::string& md) {
    // Each run of [0-9][0-9.e+-]* becomes "#" (by hand: GCC 12's <regex> warns under ASan).
    std::string masked;
    for (std::size_t i = 0; i < md.size();) {
        if (md[i] >= '0' && md[i] <= '9') {
            masked += '#';
            ++i;
            while (i < md.size() && ((md[i] >= '0' && md[i] <= '9') || md[i] == '.' ||
                                     md[i] == 'e' || md[i] == '+' || md[i] == '-')) {
                ++i;
            }
        } else {
            masked += md[i++];
        }
    }
    // Which mode reaches an error level in less GPU time is decided by timings, which differ
    // from run to run (the times themselves are masked above): the winner's name is masked too.
    for (const std::string winner : {"**Phong**", "**Gouraud**"}) {
        for (std::size_t at = masked.find(winner); at != std::string::npos;
             at = masked.find(winner, at)) {
            masked.replace(at, winner.size(), "**#**");
        }
    }
    // The paragraph before "Scene:" quotes the command line, which differs by design.
    return masked.substr(masked.find("\nScene:"));
}

std::set<std::string> files_in(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        if (e.is_regular_file() && e.path().filename() != "plots.log") {
            names.insert(fs::relative(e.path(), dir).string());
        }
    }
    return names;
}

void expect_refused(const std::vector<std::string>& args, const std::string& needle,
                    const fs::path& out) {
    const RunOutput r = vkshade(args, "refused");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "wrote into --out";
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

/// A copy of the shard folder `from` as `name`, with its record edited by `edit`.
template <typename Edit>
fs::path edited_copy(const fs::path& from, const std::string& name, const std::string& record,
                     Edit edit) {
    const fs::path to = fresh_dir(name);
    fs::copy(from, to, fs::copy_options::recursive);
    json doc = read_json(to / record);
    edit(doc);
    write_text(to / record, doc.dump());
    return to;
}

void expect_bad_shards_refused(const fs::path& a, const fs::path& b);

TEST(ReportShards, MergeToTheSingleRunsReportAndRefuseBadShards) {
    const fs::path single = fresh_dir("single"), a = fresh_dir("a"), b = fresh_dir("b");
    Child whole(VKSHADE_BINARY, report_args(single), test_dir() / "log_single");
    Child first(VKSHADE_BINARY, report_args(a, "0/2"), test_dir() / "log_a");
    Child second(VKSHADE_BINARY, report_args(b, "1/2"), test_dir() / "log_b");
    ASSERT_EQ(first.wait(), 0) << first.err();
    ASSERT_EQ(second.wait(), 0) << second.err();
    ASSERT_EQ(whole.wait(), 0) << whole.err();
    EXPECT_NE(first.out().find("shard 0/2: 18 of 36 cases"), std::string::npos) << first.out();
    EXPECT_FALSE(fs::exists(a / "report.md"));  // a shard writes its record, not a report

    const fs::path merged = fresh_dir("merged");
    const RunOutput r =
        vkshade({"report", "--merge", a.string(), b.string(), "--out", merged.string()}, "merge");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(without_timings(read_json(merged / "report.json")),
              without_timings(read_json(single / "report.json")));
    EXPECT_EQ(csv_without_timings(read_file(merged / "report.csv")),
              csv_without_timings(read_file(single / "report.csv")));
    EXPECT_EQ(md_skeleton(read_file(merged / "report.md")),
              md_skeleton(read_file(single / "report.md")));
    EXPECT_EQ(files_in(merged), files_in(single));  // the same plots and maps
    for (const std::string& name : files_in(single)) {
        if (name.starts_with("maps/")) {
            EXPECT_EQ(read_file(merged / name), read_file(single / name)) << name;
        }
    }

    expect_bad_shards_refused(a, b);
}

/// Each kind of bad shard set, built from the good shards `a` and `b` of the test above.
void expect_bad_shards_refused(const fs::path& a, const fs::path& b) {
    const fs::path out = test_dir() / "refused_out";
    fs::remove_all(out);
    const std::string rec_b = "report-shard-1-of-2.json";
    auto merge = [&](std::vector<fs::path> dirs) {
        std::vector<std::string> args = {"report", "--out", out.string(), "--merge"};
        for (const fs::path& d : dirs) {
            args.push_back(d.string());
        }
        return args;
    };
    expect_refused(merge({a}), "shard(s) 1 of 2 missing", out);
    expect_refused(merge({a, b, edited_copy(b, "b_again", rec_b, [](json&) {})}),
                   "shard 1/2 is in both", out);
    expect_refused(merge({a, edited_copy(b, "b_other_sweep", rec_b,
                                         [](json& d) { d["config"]["width"] = 320; })}),
                   "another sweep", out);
    expect_refused(
        merge({a, edited_copy(b, "b_half", rec_b,
                              [](json& d) { d["cases"].erase(d["cases"].size() - 1); })}),
        "is half-written", out);
    expect_refused(merge({a, edited_copy(b, "b_damaged", rec_b,
                                         [](json& d) { d["cases"][0].erase("error"); })}),
                   "is not a report shard record", out);
    const fs::path no_map = edited_copy(a, "a_no_map", "report-shard-0-of-2.json", [](json&) {});
    fs::remove(no_map / "maps" / "phong_r16_s512_error.npy");
    expect_refused(merge({no_map, b}), "phong_r16_s512_error.npy is missing", out);
    expect_refused(merge({a, test_dir() / "nowhere"}), "nowhere: no such folder", out);
    // A shard of another count: the smallest shard of 36 (one case).
    const fs::path foreign = fresh_dir("foreign");
    ASSERT_EQ(vkshade(report_args(foreign, "0/36"), "foreign").exit_code, 0);
    expect_refused(merge({a, b, foreign}), "not shards of one report", out);
    expect_refused(report_args(out, "0/37"), "at most 36 shards", out);
    expect_refused({"report", "--merge", a.string(), "--quick", "--out", out.string()}, "--quick",
                   out);
}

}  // namespace
