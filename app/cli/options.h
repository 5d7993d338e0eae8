// app/cli/options.h — the command line: what vkshade was asked to do, and with which SceneParams.
//
// Parsing never exits or prints: it returns Options or an Error of kind kInvalidInput whose message
// is the one line the user sees ("--shininess: must be a finite number >= 0, got -1"). `--help`
// text is returned as a value so main decides where it goes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/input_names.h"
#include "app/cli/shard_option.h"
#include "engine/core/error.h"
#include "engine/scene/scene_params.h"
#include "engine/view/view_settings.h"

namespace app {

enum class Mode {
    kViewer,    ///< no --frames: open the window
    kCapture,   ///< --frames N: headless capture
    kListGpus,  ///< --list-gpus
    kHelp,      ///< --help or --version: print Options::help_text, exit 0
};

/// How the viewer's frames reach the window (`--present`): kAuto presents through X11 MIT-SHM
/// where that saves the X socket copy (a CPU device, a server without DRI3, --vsync off), else
/// through the swapchain (app/viewer/shm_present.h).
enum class PresentChoice { kAuto, kSwapchain, kShm };

/// How capture writes its frames (`--format`); kNone renders but writes no images.
enum class ImageFormat { kPng, kPpm, kNone };

struct Options {
    Mode mode = Mode::kViewer;
    engine::SceneParams scene;
    int frames = 0;                            ///< >= 1 in capture mode
    std::filesystem::path out_dir = "frames";  ///< --out
    std::optional<uint32_t> gpu_index;         ///< --gpu N
    bool validation = false;                   ///< --validation
    bool quiet = false;                        ///< --quiet: no progress line
    bool verbose = false;                      ///< --verbose: list what the engine created
    ImageFormat format = ImageFormat::kPng;    ///< --format png|ppm|none
    /// --vsync on|off (viewer: FIFO or not); unset means on for the swapchain. Only the swapchain
    /// waits for the monitor, so an explicit on is refused with --present shm.
    std::optional<bool> vsync;
    PresentChoice present = PresentChoice::kAuto;  ///< --present auto|swapchain|shm (viewer)
    std::string help_text;                         ///< filled for kHelp
    bool overwrite = false;            ///< --overwrite: replace another capture in out_dir
                                       ///< (app/capture/capture_folder.h)
    bool resume = false;               ///< --resume: continue the partial capture in out_dir
                                       ///< (app/capture/capture_resume.h)
    std::filesystem::path scene_file;  ///< --scene: read before the flags, which override it
    std::filesystem::path save_scene;  ///< --save-scene: where main writes the effective scene
    bool size_given = false;           ///< --size was on the command line (`vkshade compare`
                                       ///< renders at its image's size otherwise)
    std::optional<Shard> shard;        ///< --shard I/N: render only block I of the frames
                                       ///< (app/capture/shard.h)
    /// Which parameters the --scene file set (and no flag overrode), so that an error about one
    /// names the file's key rather than a flag the user did not type (app/cli/input_names.h).
    InputSources sources;
    /// --quit-after N: the viewer draws N frames back to back, prints a summary and quits (0: off)
    int quit_after = 0;
    /// --gpu-time-every N: a capture writes timestamps (GPU ms) in its first N frames and in
    /// frames 0, N, 2N, ... only; timestamps cost lavapipe ~0.1 ms a frame (GpuTime,
    /// engine/rendering/offscreen.h)
    int gpu_time_every = 8;
    /// --view, --split, --diff-scale: what a capture writes and the viewer starts in (the compare
    /// views of engine/view/); ui_scale stays 1 (a capture has no monitor).
    engine::view::ViewSettings view;
    /// --video FILE (.mp4, .webm or .gif): the capture's frames piped into ffmpeg as well
    std::filesystem::path video;
    /// --shortcuts on|off: a capture and the viewer draw with the throughput shortcuts (the same
    /// bytes, less work; engine/rendering/shortcuts.h) or every frame the plain way
    bool shortcuts = true;
};

/// Parses argv (argv[0] is the program name). Every numeric value is checked for syntax, finiteness
/// and range, and the resulting SceneParams passes engine::validate. Errors name the flag.
engine::Result<Options> parse_options(int argc, const char* const* argv);

}  // namespace app
