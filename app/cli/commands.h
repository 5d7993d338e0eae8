// app/cli/commands.h — the subcommands beside the viewer and capture: `vkshade report`, `vkshade
// bench`, `vkshade compare`, `vkshade merge`, `vkshade figures`, `vkshade probe`.
//
// Each takes the arguments after its name (argv[0] is the subcommand) and returns the process exit
// code: 0 success, 1 a device or I/O failure, 2 bad input (and compare: 3 a mismatch).
#pragma once

namespace app {

/// `vkshade report [--out DIR] [--quick] [--size WxH]`: the error-against-run-time study.
int run_report_command(int argc, const char* const* argv);

/// `vkshade bench [--out FILE.json] [--quick]`: the performance table.
int run_bench_command(int argc, const char* const* argv);

/// `vkshade merge --out DIR [--move] SHARD_DIR...`: a capture's shards put back together
/// (app/merge/).
int run_merge_command(int argc, const char* const* argv);

/// `vkshade figures [--out DIR] [--size WxH]`: the lecture figures and their contact sheet
/// (app/figures/).
int run_figures_command(int argc, const char* const* argv);

/// `vkshade compare IMAGE.png [scene flags]`: 0 IMAGE matches the scene, 3 it does not
/// (app/compare/).
int run_compare_command(int argc, const char* const* argv);

/// `vkshade probe X,Y [scene flags]`: the pixel's lighting, GPU against reference, as JSON
/// (app/probe/).
int run_probe_command(int argc, const char* const* argv);

}  // namespace app
