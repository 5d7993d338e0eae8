// app/main.cpp — vkshade's entry point: parse, pick the mode, map errors to exit codes.
//
// The exit codes are listed once, in app/cli/subcommands.cpp (--help and the man page show that
// list). Every error is one line on stderr.
#include <dlfcn.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <string_view>

#include "app/capture/capture.h"
#include "app/capture/memory_limit.h"
#include "app/cli/commands.h"
#include "app/cli/flag_docs.h"
#include "app/cli/options.h"
#include "app/cli/subcommands.h"
#include "app/cli/viewer_entry.h"
#include "app/common/command.h"
#include "app/common/install_paths.h"
#include "app/common/stop_signal.h"
#include "app/scene_io/scene_file.h"
#include "engine/core/context.h"

namespace {

int list_gpus() {
    auto devices = engine::Context::list_devices();
    if (!devices) {
        return app::report_error(app::for_command_line(devices.error()));
    }
    for (const engine::DeviceInfo& d : *devices) {
        std::printf("%u: %s (%s) driver %s %s, Vulkan %s, driver version %u\n", d.index,
                    d.name.c_str(), engine::to_string(d.type), d.driver_name.c_str(),
                    d.driver_info.c_str(), engine::version_string(d.api_version).c_str(),
                    d.driver_version);
    }
    return 0;
}

/// Loads the viewer module (next to the executable in a build tree, in lib/vkshade/ of an install)
/// and runs it.
int run_viewer(const app::Options& options) {
    const std::filesystem::path module = app::find_module(app::kViewerModuleName);
    void* handle = dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        std::fprintf(stderr,
                     "vkshade: error: cannot load the viewer module %s (%s); use --frames N\n",
                     module.c_str(), dlerror());
        return 1;
    }
    auto* entry =
        reinterpret_cast<decltype(&vkshade_run_viewer)>(dlsym(handle, app::kViewerEntryName));
    if (entry == nullptr) {
        std::fprintf(stderr, "vkshade: error: %s has no %s\n", module.c_str(),
                     app::kViewerEntryName);
        return 1;
    }
    return entry(&options);
}

int run_capture(const app::Options& options) {
    // Ctrl-C / SIGTERM: finish the frames in flight, mark capture.json partial, exit 128 + signal.
    const app::StopOnSignals stop_on_signals;
    // Before the device: under too low a limit the driver's compiler threads abort the process.
    if (auto fits = app::check_memory_limits(options); !fits) {
        return app::report_error(app::for_command_line(fits.error(), options.sources));
    }
    engine::ContextOptions context_options;
    context_options.validation = options.validation;
    context_options.gpu_index = options.gpu_index;
    auto context = engine::Context::create(context_options);
    if (!context) {
        return app::report_error(app::for_command_line(context.error(), options.sources));
    }
    if (auto done = app::run_capture(options, *context, std::cout); !done) {
        return app::report_error(app::for_command_line(done.error(), options.sources));
    }
    if (options.validation && context->validation_counts().total() > 0) {
        std::fprintf(stderr, "vkshade: error: the validation layer reported %u messages\n",
                     context->validation_counts().total());
        return 1;
    }
    if (const int signal_number = app::stop_signal(); signal_number != 0) {
        return 128 + signal_number;  // as a shell reports a process the signal ended: 130, 143
    }
    return 0;
}

int save_scene(const app::Options& options) {
    if (auto written = app::write_scene_file(options.save_scene, options.scene); !written) {
        return app::report_error(written.error());
    }
    return 0;
}

/// The subcommands beside the viewer and capture (app/cli/subcommands.h lists them for --help).
struct Runner {
    std::string_view name;
    int (*run)(int argc, const char* const* argv);
};
constexpr std::array kRunners = {
    Runner{"report", app::run_report_command},   Runner{"compare", app::run_compare_command},
    Runner{"bench", app::run_bench_command},     Runner{"merge", app::run_merge_command},
    Runner{"figures", app::run_figures_command}, Runner{"probe", app::run_probe_command}};

const Runner* find_runner(std::string_view name) {
    for (const Runner& runner : kRunners) {
        if (runner.name == name) {
            return &runner;
        }
    }
    return nullptr;
}

/// `vkshade help [SUBCOMMAND]` (argv[0] is "help"): `vkshade --help`, or SUBCOMMAND's --help.
int run_help(int argc, char** argv) {
    if (argc == 1) {
        std::cout << app::main_help_text();
        return 0;
    }
    const std::string_view name = argv[1];
    if (argc > 2) {
        return app::report_error(engine::invalid_input("help: takes one SUBCOMMAND, got '" +
                                                       std::string(argv[2]) +
                                                       "' too (see vkshade help help)")
                                     .error());
    }
    if (name == "help" || name == "--help" || name == "-h") {
        std::cout << app::help_command_usage();
        return 0;
    }
    const Runner* runner = find_runner(name);
    if (runner == nullptr) {
        return app::report_error(engine::invalid_input("help: unknown subcommand '" +
                                                       std::string(name) +
                                                       "' (see vkshade help help)")
                                     .error());
    }
    const std::array<const char*, 2> args = {runner->name.data(), "--help"};
    return runner->run(static_cast<int>(args.size()), args.data());
}

int run(int argc, char** argv) {
    if (argc > 1 && std::string_view(argv[1]) == "help") {
        return run_help(argc - 1, argv + 1);
    }
    if (const Runner* runner = argc > 1 ? find_runner(argv[1]) : nullptr; runner != nullptr) {
        return runner->run(argc - 1, argv + 1);
    }
    auto options = app::parse_options(argc, argv);
    if (!options) {
        return app::report_error(options.error());
    }
    switch (options->mode) {
        case app::Mode::kHelp:
            std::cout << options->help_text;
            return 0;
        case app::Mode::kListGpus:
            return list_gpus();
        case app::Mode::kViewer:
            // --save-scene without --frames writes the scene and exits: a scripting step.
            return options->save_scene.empty() ? run_viewer(*options) : save_scene(*options);
        case app::Mode::kCapture: {
            // After the capture, so refused input or a failed run writes no scene file either.
            const int code = run_capture(*options);
            return code == 0 && !options->save_scene.empty() ? save_scene(*options) : code;
        }
    }
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    // The engine returns errors rather than throw, but the standard library throws bad_alloc when
    // the machine runs out of memory (a 2^26-triangle teapot on a small machine): one line and
    // exit code 1, not std::terminate's abort.
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc&) {
        std::fputs("vkshade: error: out of memory\n", stderr);
        return 1;
    }
}
