// app/report/report.cpp — `vkshade report`: parse its flags, run the sweep and the extreme cases,
// write.
//
// Bad flags are refused before anything is created or written (exit 2, one line naming the flag).
#include <unistd.h>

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
#include "app/report/report_extreme.h"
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
};

constexpr uint32_t kMaxSide = 16384;

constexpr const char* kUsage =
    "usage: vkshade report [--out DIR] [--quick] [--size WxH] [--validation]\n"
    "  --out DIR      folder for report.md, report.csv, report.json and the plots (default "
    "report)\n"
    "  --quick        the small sweep the tests run (rings 8..256, shininess 32 and 512, "
    "320x240)\n"
    "  --size WxH     image size of the sweep (default 800x600; --quick: 320x240)\n"
    "  --validation   enable the Vulkan validation layer; any message fails the report\n";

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
    return o;
}

double seconds_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace

int run_report_command(int argc, const char* const* argv) {
    auto options = parse_report_options(argc, argv);
    if (!options) {
        return report_error(options.error());
    }
    if (options->help) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    SweepConfig config = options->quick ? quick_sweep() : default_sweep();
    if (options->size) {
        config.width = options->size->first;
        config.height = options->size->second;
    }
    engine::ContextOptions context_options;
    context_options.validation = options->validation;
    auto context = engine::Context::create(context_options);
    if (!context) {
        return report_error(for_command_line(context.error()));
    }
    const double start = seconds_now();
    const bool progress = isatty(fileno(stderr)) != 0;
    auto sweep = run_sweep(*context, config, [progress](size_t done, size_t total) {
        if (progress) {
            std::fprintf(stderr, "\rvkshade report: sweep case %zu/%zu", done, total);
        }
    });
    if (progress) {
        std::fprintf(stderr, "\n");
    }
    if (!sweep) {
        return report_error(sweep.error());
    }
    ReportData data{std::move(*sweep),        {}, {}, context->device_info(),
                    command_line(argc, argv), 0.0};
    for (const ExtremeCase& c : extreme_cases(context->device_info().max_image_dimension_2d)) {
        auto result = run_extreme_case(*context, c);
        if (!result) {
            return report_error(result.error());
        }
        data.extreme.push_back(*result);
    }
    for (const RefusedInput& input : refused_inputs()) {
        data.refused.push_back(check_refusal(input));
    }
    data.total_wall_s = seconds_now() - start;
    if (auto written = write_report(data, options->out_dir); !written) {
        return report_error(written.error());
    }
    if (options->validation && context->validation_counts().total() > 0) {
        std::fprintf(stderr, "vkshade: error: the validation layer reported %u messages\n",
                     context->validation_counts().total());
        return 1;
    }
    size_t passed = 0;
    for (const ExtremeResult& e : data.extreme) {
        passed += e.pass ? 1 : 0;
    }
    std::printf("vkshade report: %zu cases in %.1f s, %zu/%zu extreme cases pass; wrote %s\n",
                data.sweep.cases.size(), data.total_wall_s, passed, data.extreme.size(),
                (options->out_dir / "report.md").c_str());
    // A failed case is a finding the caller (CI, a script) must not miss: not exit code 0.
    std::string summary;
    const int code = report_exit_code(data, options->out_dir, summary);
    if (code != 0) {
        std::fprintf(stderr, "%s\n", summary.c_str());
    }
    return code;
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
