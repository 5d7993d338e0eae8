// app/report/report.cpp — `vkshade report`: parse its flags, run the sweep and the extreme cases,
// write.
//
// Bad flags are refused before anything is created or written (exit 2, one line naming the flag).
// `--shard I/N` runs block I of the cases and writes a shard record; `--merge DIR...` writes the
// report of the shards in DIR... (app/report/report_shard.h).
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/input_names.h"
#include "app/common/command.h"
#include "app/common/out_folder.h"
#include "app/report/report_extreme.h"
#include "app/report/report_shard.h"
#include "app/report/report_sweep.h"
#include "app/report/report_writer.h"
#include "engine/core/context.h"

namespace app {
namespace {

struct ReportOptions {
    std::filesystem::path out_dir = "report";
    bool quick = false;
    std::optional<std::pair<uint32_t, uint32_t>> size;
    bool validation = false;
    bool help = false;
    std::optional<Shard> shard;                     ///< --shard I/N
    std::vector<std::filesystem::path> merge_dirs;  ///< --merge DIR...
};

constexpr uint32_t kMaxSide = 16384;

constexpr const char* kUsage =
    "usage: vkshade report [--out DIR] [--quick] [--size WxH] [--validation] [--shard I/N]\n"
    "       vkshade report --merge DIR... [--out DIR]\n"
    "  --out DIR      folder for report.md, report.csv, report.json and the plots (default "
    "report)\n"
    "  --quick        the small sweep the tests run (rings 8..256, shininess 32 and 512, "
    "320x240)\n"
    "  --size WxH     image size of the sweep (default 800x600; --quick: 320x240)\n"
    "  --validation   enable the Vulkan validation layer; any message fails the report\n"
    "  --shard I/N    run block I (from 0) of N of the cases into --out/report-shard-I-of-N.json;\n"
    "                 I, N may be auto (Slurm, Kubernetes, GNU parallel)\n"
    "  --merge DIR... write the report of the shards in DIR... into --out, as one run writes it\n";

std::optional<uint32_t> parse_side(std::string_view text) {
    uint32_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size() || value < 1 || value > kMaxSide) {
        return std::nullopt;
    }
    return value;
}

engine::Result<std::pair<uint32_t, uint32_t>> parse_size(std::string_view text) {
    const size_t x = text.find('x');
    const auto w = x == std::string_view::npos ? std::nullopt : parse_side(text.substr(0, x));
    const auto h = x == std::string_view::npos ? std::nullopt : parse_side(text.substr(x + 1));
    if (!w || !h) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            "--size: must be WxH with integers in 1.." + std::to_string(kMaxSide) +
                                ", got '" + std::string(text) + "'");
    }
    return std::pair{*w, *h};
}

engine::Result<ReportOptions> parse_report_options(int argc, const char* const* argv) {
    ReportOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        const bool has_value = i + 1 < argc;
        if (arg == "--quick") {
            o.quick = true;
        } else if (arg == "--validation") {
            o.validation = true;
        } else if (arg == "--help" || arg == "-h") {
            o.help = true;
        } else if (arg == "--merge") {
            while (i + 1 < argc && !std::string_view(argv[i + 1]).starts_with("--")) {
                o.merge_dirs.emplace_back(argv[++i]);
            }
            if (o.merge_dirs.empty()) {
                return engine::fail(engine::Error::Kind::kInvalidInput,
                                    "--merge: needs the shards' folders");
            }
        } else if (arg == "--shard") {
            if (!has_value) {
                return engine::fail(engine::Error::Kind::kInvalidInput, "--shard: needs a value");
            }
            auto shard = parse_shard("--shard", argv[++i], process_environment());
            if (!shard) {
                return std::unexpected(shard.error());
            }
            o.shard = *shard;
        } else if (arg == "--out" || arg == "--size") {
            if (!has_value || std::string_view(argv[i + 1]).empty()) {
                return engine::fail(engine::Error::Kind::kInvalidInput,
                                    std::string(arg) + ": needs a value");
            }
            const std::string_view value = argv[++i];
            if (arg == "--out") {
                o.out_dir = value;
            } else {
                auto size = parse_size(value);
                if (!size) {
                    return std::unexpected(size.error());
                }
                o.size = *size;
            }
        } else {
            return engine::fail(
                engine::Error::Kind::kInvalidInput,
                "report: unknown argument '" + std::string(arg) + "' (see vkshade report --help)");
        }
    }
    if (!o.merge_dirs.empty() && (o.shard || o.quick || o.size)) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            "--merge: the sweep is the shards'; --shard, --quick and --size do "
                            "not apply");
    }
    return o;
}

double seconds_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// Which cases a run measures: all of them, or a --shard's blocks.
struct Work {
    std::optional<Shard> shard;
    Block cases;
    Block extreme;
};

size_t passed(const std::vector<ExtremeResult>& results) {
    return static_cast<size_t>(
        std::ranges::count_if(results, [](const ExtremeResult& e) { return e.pass; }));
}

/// Measures the sweep cases and extreme cases of `work` on `context`.
engine::Result<ReportData> measure(const engine::Context& context, const SweepConfig& config,
                                   const Work& work, const std::vector<ExtremeCase>& extreme,
                                   std::string command) {
    const double start = seconds_now();
    const bool progress = isatty(fileno(stderr)) != 0;
    auto sweep = run_sweep(
        context, config,
        [progress](size_t done, size_t total) {
            if (progress) {
                std::fprintf(stderr, "\rvkshade report: sweep case %zu/%zu", done, total);
            }
        },
        work.shard ? std::optional<Block>(work.cases) : std::nullopt);
    if (progress) {
        std::fprintf(stderr, "\n");
    }
    if (!sweep) {
        return std::unexpected(sweep.error());
    }
    ReportData data{std::move(*sweep), {}, {}, context.device_info(), std::move(command), 0.0};
    for (int i = work.extreme.begin; i < work.extreme.end; ++i) {
        auto result = run_extreme_case(context, extreme[static_cast<size_t>(i)]);
        if (!result) {
            return std::unexpected(result.error());
        }
        data.extreme.push_back(*result);
    }
    if (!work.shard) {  // a shard leaves the CPU-only part to the merge
        for (const RefusedInput& input : refused_inputs()) {
            data.refused.push_back(check_refusal(input));
        }
    }
    data.total_wall_s = seconds_now() - start;
    return data;
}

/// 0, or kChecksFailed with one line on stderr when an extreme case failed or a bad input was
/// accepted: a finding the caller (CI, a script) must not miss. Also for a shard's own cases.
int checks_exit_code(const ReportData& data, const std::filesystem::path& dir) {
    std::string summary;
    const int code = report_exit_code(data, dir, summary);
    if (code != 0) {
        std::fprintf(stderr, "%s\n", summary.c_str());
    }
    return code;
}

/// `vkshade report --merge DIR...`: the shards' report, as one run writes it.
int run_report_merge(const ReportOptions& options, int argc, const char* const* argv) {
    auto merged = read_report_shards(options.merge_dirs, command_line(argc, argv));
    if (!merged) {
        return report_error(merged.error());
    }
    if (auto written = write_merged_report(*merged, options.out_dir); !written) {
        return report_error(written.error());
    }
    const ReportData& data = merged->data;
    std::printf("vkshade report: %zu cases from the shards, %zu/%zu extreme cases pass; wrote %s\n",
                data.sweep.cases.size(), passed(data.extreme), data.extreme.size(),
                (options.out_dir / "report.md").c_str());
    return checks_exit_code(data, options.out_dir);
}

/// Writes what `work` measured: the report, or the shard's record.
engine::Result<std::string> write_result(const ReportOptions& options, const Work& work,
                                         const SweepConfig& config, size_t extreme_total,
                                         const ReportData& data) {
    char line[256];
    if (!work.shard) {
        if (auto written = write_report(data, options.out_dir); !written) {
            return std::unexpected(written.error());
        }
        std::snprintf(line, sizeof line,
                      "vkshade report: %zu cases in %.1f s, %zu/%zu extreme cases pass; wrote %s",
                      data.sweep.cases.size(), data.total_wall_s, passed(data.extreme),
                      data.extreme.size(), (options.out_dir / "report.md").c_str());
        return line;
    }
    const ReportShard shard{*work.shard,
                            work.cases,
                            work.extreme,
                            static_cast<int>(sweep_case_count(config)),
                            static_cast<int>(extreme_total),
                            data};
    if (auto written = write_report_shard(shard, options.out_dir); !written) {
        return std::unexpected(written.error());
    }
    std::snprintf(line, sizeof line,
                  "vkshade report: shard %s: %d of %d cases and %d of %zu extreme cases in %.1f "
                  "s; wrote %s",
                  to_string(*work.shard).c_str(), work.cases.size(), shard.cases_total,
                  work.extreme.size(), extreme_total, data.total_wall_s,
                  (options.out_dir / report_shard_record_name(*work.shard)).c_str());
    return line;
}

}  // namespace

int run_report_command(int argc, const char* const* argv) {
    const auto options = parse_report_options(argc, argv);
    if (const auto done = exit_before_running(
            options, [](const ReportOptions& o) { return o.help ? kUsage : nullptr; })) {
        return *done;
    }
    if (auto out = check_out_dir(options->out_dir); !out) {
        return report_error(out.error());
    }
    if (!options->merge_dirs.empty()) {
        return run_report_merge(*options, argc, argv);
    }
    SweepConfig config = options->quick ? quick_sweep() : default_sweep();
    if (options->size) {
        config.width = options->size->first;
        config.height = options->size->second;
    }
    const int cases = static_cast<int>(sweep_case_count(config));
    if (options->shard) {
        if (auto fits = check_shard_fits(*options->shard, cases, std::to_string(cases) + " cases");
            !fits) {
            return report_error(fits.error());
        }
    }
    engine::ContextOptions context_options;
    context_options.validation = options->validation;
    auto context = engine::Context::create(context_options);
    if (!context) {
        return report_error(for_command_line(context.error()));
    }
    const std::vector<ExtremeCase> extreme =
        extreme_cases(context->device_info().max_image_dimension_2d);
    const int extremes = static_cast<int>(extreme.size());
    Work work{options->shard, {0, cases}, {0, extremes}};
    if (options->shard) {
        if (auto fits = check_shard_fits(*options->shard, extremes,
                                         std::to_string(extremes) + " extreme cases");
            !fits) {
            return report_error(fits.error());
        }
        work.cases = shard_block(*options->shard, cases);
        work.extreme = shard_block(*options->shard, extremes);
    }
    auto data = measure(*context, config, work, extreme, command_line(argc, argv));
    if (!data) {
        return report_error(data.error());
    }
    auto line = write_result(*options, work, config, extreme.size(), *data);
    if (!line) {
        return report_error(line.error());
    }
    if (const int code = validation_exit_code(options->validation, context->validation_counts());
        code != 0) {
        return code;
    }
    std::printf("%s\n", line->c_str());
    return checks_exit_code(*data, options->out_dir);
}

int report_exit_code(const ReportData& data, const std::filesystem::path& dir,
                     std::string& summary) {
    std::vector<std::string> failed;
    for (const ExtremeResult& e : data.extreme) {
        if (!e.pass) {
            failed.push_back(e.name);
        }
    }
    std::vector<std::string> accepted;
    for (const RefusalResult& r : data.refused) {
        if (!r.refused) {
            accepted.push_back(r.input.flag + " " + r.input.value);
        }
    }
    if (failed.empty() && accepted.empty()) {
        summary.clear();
        return 0;
    }
    const auto list = [](const std::vector<std::string>& names) {
        std::string text;
        for (size_t i = 0; i < names.size() && i < 5; ++i) {
            text += (i == 0 ? "" : ", ") + names[i];
        }
        return names.size() > 5 ? text + ", ..." : text;
    };
    summary = "vkshade report: ";
    if (!failed.empty()) {
        summary += std::to_string(failed.size()) + " of " + std::to_string(data.extreme.size()) +
                   " extreme cases fail: " + list(failed) + "; ";
    }
    if (!accepted.empty()) {
        summary +=
            std::to_string(accepted.size()) + " bad inputs were accepted: " + list(accepted) + "; ";
    }
    summary += "see " + (dir / "report.md").string();
    return kChecksFailed;
}

}  // namespace app
