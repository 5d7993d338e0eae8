// app/capture/capture.cpp — run_capture: set up, render, finish, record and summarise a capture.
#include "app/capture/capture.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app/capture/capture_folder.h"
#include "app/capture/capture_loop.h"
#include "app/capture/capture_record.h"
#include "app/capture/capture_resume.h"
#include "app/capture/encoder_pool.h"
#include "app/capture/input_identity.h"
#include "app/capture/record_reserve.h"
#include "app/capture/run_host.h"
#include "app/capture/shard.h"
#include "app/common/folder_lock.h"
#include "app/common/stop_signal.h"
#include "app/scene_io/obj_loader.h"
#include "engine/core/pipeline_cache.h"
#include "engine/rendering/offscreen.h"
#include "engine/scene/mesh_size.h"
#include "engine/view/view_pass.h"

namespace app {

namespace fs = std::filesystem;

namespace {

std::unexpected<engine::Error> bad_out_dir(const fs::path& dir, const std::string& why) {
    return engine::fail(engine::Error::Kind::kInvalidInput, "--out " + dir.string() + ": " + why);
}

/// Creates `dir` and proves it writable by creating (and removing) a file in it, before any
/// frame is rendered: access(W_OK) says yes to root for read-only file systems like /sys, where
/// only a real create fails.
engine::Result<void> prepare_out_dir(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) {
        return bad_out_dir(dir, "cannot create the folder (" +
                                    (ec ? ec.message() : std::string("not a folder")) + ")");
    }
    const fs::path probe = dir / (".vkshade-probe-" + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
        return bad_out_dir(
            dir, std::string("the folder is not writable (") + std::strerror(errno) + ")");
    }
    ::close(fd);
    ::unlink(probe.c_str());
    return {};
}

/// Creates --out and takes its lock for this capture's record; then --overwrite removes the
/// other capture's files and --resume this capture's own temporaries.
engine::Result<FolderLock> take_out_dir(const Options& options) {
    if (auto dir = prepare_out_dir(options.out_dir); !dir) {
        return std::unexpected(dir.error());
    }
    auto lock = FolderLock::take(lock_path_for(capture_record_path(options)), "--out: ", stderr);
    if (!lock) {
        return std::unexpected(lock.error());
    }
    if (options.overwrite) {
        if (auto removed = remove_capture_files(options.out_dir); !removed) {
            return std::unexpected(removed.error());
        }
    }
    if (options.resume) {
        remove_own_temporaries(options);
    }
    return lock;
}

/// A --resume of a finished capture: its leftover temporaries go (under its lock), nothing else
/// is written; rewriting the record would only lose its timings. An OBJ whose content changed
/// since the record was written is refused (the MTLs are not read: nothing is parsed).
engine::Result<void> report_finished(const Options& options, std::ostream& out) {
    if (options.scene.mesh.kind == engine::MeshKind::kObj) {
        auto obj = read_obj_identity(options.scene.mesh.obj_path);
        if (!obj) {
            return std::unexpected(obj.error());
        }
        if (auto same = check_same_inputs(options, inputs_json({*obj}, options), true); !same) {
            return same;
        }
    }
    auto lock = FolderLock::take(lock_path_for(capture_record_path(options)), "--out: ", stderr);
    if (!lock) {
        return std::unexpected(lock.error());
    }
    remove_own_temporaries(options);
    // A shard's line names it, as its summary line does.
    const std::string who = options.shard ? "shard " + to_string(*options.shard) + ": " : "";
    out << "vkshade: " << who << capture_record_path(options).string() << " is complete ("
        << capture_frames(options).size() << " frames, every one checked); nothing to resume\n";
    return {};
}

/// The pipeline cache and the renderer a capture of `options` needs, created (and every input
/// checked, the size against the device too) before anything is written.
struct Renderer {
    engine::PipelineCache cache;
    // --view split|diff: the renderer's frame pass, at a fixed address (the renderer points at
    // it) and destroyed after the renderer, which waits for its frames.
    std::unique_ptr<engine::view::ViewPass> view;
    std::optional<engine::OffscreenRenderer> renderer;  // released before capture.json is built
    std::optional<ObjNormalsUsed> obj_normals;          // an OBJ model's, for capture.json
    std::optional<ObjMaterialsUsed> obj_materials;      // an OBJ model's, for capture.json
};

/// Whether the capture's frames go through a compare view (engine/view/). The single view, sRGB
/// or not, is the plain offscreen renderer: its images and speed are unchanged.
bool captures_a_view(const Options& options) {
    return options.view.mode != engine::view::ViewMode::kSingle;
}

/// From 2^22 triangles a generated mesh takes seconds to make (a 1024-segment teapot, 2^26,
/// minutes and gigabytes of host memory): the wait is announced in one line, unless --quiet.
void note_big_mesh(const Options& options) {
    constexpr uint64_t kBigMeshTriangles = uint64_t{1} << 22;
    const auto size = engine::generated_mesh_size(options.scene.mesh);
    if (options.quiet || !size || size->triangles < kBigMeshTriangles) {
        return;
    }
    std::fprintf(stderr,
                 "vkshade: note: %s (%s of vertices and indices): making it takes a while\n",
                 engine::describe_mesh_size(options.scene.mesh, *size).c_str(),
                 engine::mebibytes(size->device_bytes()).c_str());
}

engine::Result<Renderer> create_renderer(const Options& options, const engine::Context& context,
                                         int first_frame) {
    const engine::SceneParams& scene = options.scene;
    auto cache = engine::PipelineCache::open(context, engine::PipelineCache::default_folder());
    if (!cache) {
        return std::unexpected(cache.error());
    }
    if (!cache->warning().empty()) {
        std::fprintf(stderr, "vkshade: warning: %s\n", cache->warning().c_str());
    }
    // A compare view encodes sRGB in its composite, into UNORM (as the viewer's swapchain image).
    const bool view = captures_a_view(options);
    const auto format = engine::srgb_output(scene) && !view ? engine::ColorFormat::kRgba8Srgb
                                                            : engine::ColorFormat::kRgba8Unorm;
    // An OBJ is loaded here, before anything is written, so a bad file leaves no output behind.
    ObjNormalsUsed obj_normals;
    ObjMaterialsUsed obj_materials;
    auto loader = make_mesh_loader(scene.mesh, options.verbose ? stderr : nullptr, &obj_normals,
                                   &obj_materials);
    if (!loader) {
        return std::unexpected(loader.error());
    }
    // Refused first: a mesh that will not be made needs no note that making it takes a while.
    if (auto fits = engine::check_mesh_fits(context, scene.mesh); !fits) {
        return std::unexpected(fits.error());
    }
    note_big_mesh(options);
    // --video needs the pixels even when no image is written.
    const bool images = options.format != ImageFormat::kNone;
    const auto read_back =
        images || !options.video.empty() ? engine::ReadBack::kCopy : engine::ReadBack::kNone;
    const uint32_t slots = images ? capture_frame_slots() : 2;
    auto renderer = engine::OffscreenRenderer::create(
        context, format, scene.width, scene.height, slots,
        view ? engine::MeshLoader{} : std::move(*loader), cache->get(), read_back);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    renderer->set_shortcuts(engine::Shortcuts::from(options.shortcuts));
    std::unique_ptr<engine::view::ViewPass> pass;
    if (view) {
        auto created = engine::view::ViewPass::create(context, *renderer, options.view,
                                                      engine::srgb_output(scene),
                                                      std::move(*loader), cache->get());
        if (!created) {
            return std::unexpected(created.error());
        }
        pass = std::make_unique<engine::view::ViewPass>(std::move(*created));
        renderer->set_frame_pass(pass.get());
    }
    // The mesh is built and uploaded before anything is written.
    if (auto prepared = renderer->prepare(scene, double(first_frame) / scene.fps); !prepared) {
        return std::unexpected(prepared.error());
    }
    Renderer setup{std::move(*cache), std::move(pass), std::move(*renderer), std::nullopt,
                   std::nullopt};
    if (scene.mesh.kind == engine::MeshKind::kObj) {
        setup.obj_normals = obj_normals;
        setup.obj_materials = std::move(obj_materials);
    }
    return setup;
}

/// The one-line summary: frame interval, GPU time and latency, each under its own name.
std::string summary_line(const Options& options, const FrameLog& log, const CaptureOutcome& o) {
    const engine::SceneParams& scene = options.scene;
    const std::optional<double> gpu = log.gpu_ms_median();
    char gpu_text[32] = "n/a";
    if (gpu) {
        std::snprintf(gpu_text, sizeof(gpu_text), "%.3f", *gpu);
    }
    const int frames = o.end - o.first;
    // Where the frames went: the folder, the video, or both.
    std::string to = options.format == ImageFormat::kNone ? "" : options.out_dir.string();
    if (!options.video.empty()) {
        to += (to.empty() ? "" : " and ") + options.video.string();
    }
    // A shard's line says which shard it is: every task's log of a job array reads alike else.
    const std::string who = options.shard ? "shard " + to_string(*options.shard) + ": " : "";
    char line[1024];
    // A compare view shows both shadings: it is named instead of the one --shading.
    const char* shown = captures_a_view(options) ? engine::view::to_string(options.view.mode)
                                                 : engine::to_string(scene.shading);
    std::snprintf(line, sizeof(line),
                  "vkshade: %s%d frames (%s, %ux%u) -> %s | frame ms median %.2f, p95 %.2f | GPU "
                  "ms median %s | latency ms median %.2f | %.1f frames/s",
                  who.c_str(), frames, shown, scene.width, scene.height,
                  to.empty() ? "no images" : to.c_str(), log.frame_ms_quantile(0.5),
                  log.frame_ms_quantile(0.95), gpu_text, log.latency_ms_median(),
                  o.wall_s > 0.0 ? frames / o.wall_s : 0.0);
    return line;
}

/// The error that stopped a capture, with where it got and how to continue (a shard counts its
/// own frames).
engine::Error stopped_error(const engine::Error& failure, const Options& options, int end) {
    const Block block = capture_frames(options);
    engine::Error error = failure;
    error.message += " (after " + std::to_string(end - block.begin) + " of " +
                     std::to_string(block.size()) + " frames; " +
                     capture_record_path(options).string() +
                     " is marked partial, --resume continues it)";
    return error;
}

/// After the frames: saves the pipeline cache (not after a failure: the device has nothing
/// trustworthy to save; a cache that cannot be written costs the next run time, not this run its
/// images), takes the engine's account and releases the renderer, so its frame slots are gone
/// before capture.json is built (the capture's peak memory is its frame loop).
nlohmann::json finish_engine(const Options& options, Renderer& setup, bool failed,
                             unsigned threads) {
    const auto saved = failed ? engine::Result<void>{} : setup.cache.save();
    nlohmann::json created = engine_json(*setup.renderer, setup.cache);
    if (setup.obj_normals) {
        created["obj_normals"] = obj_normals_json(*setup.obj_normals);
    }
    if (setup.obj_materials) {
        created["obj_materials"] = obj_materials_json(*setup.obj_materials, options.scene);
    }
    setup.renderer.reset();
    setup.view.reset();
    if (options.verbose) {
        print_verbose(created, threads, options.format);
    }
    if (!saved) {
        std::fprintf(stderr, "vkshade: warning: %s (the pipeline cache was not saved)\n",
                     saved.error().message.c_str());
    }
    return created;
}

/// What the capture returns and prints once capture.json is written (or failed to be).
engine::Result<void> report_end(const Options& options, const FrameLog& log,
                                const CaptureOutcome& outcome, const engine::Result<void>& recorded,
                                std::ostream& out) {
    if (outcome.failure != nullptr) {
        return std::unexpected(stopped_error(*outcome.failure, options, outcome.end));
    }
    if (!recorded) {
        return recorded;
    }
    if (const Block block = capture_frames(options); outcome.end < block.end) {
        std::fprintf(stderr,
                     "vkshade: stopped by %s after %d of %d frames; %s is marked partial (--resume "
                     "continues it)\n",
                     stop_signal_name(stop_signal()), outcome.end - block.begin, block.size(),
                     capture_record_path(options).c_str());
    }
    out << summary_line(options, log, outcome) << '\n';
    return {};
}

/// Finishes the encoders and the log; an I/O failure (a full disk) becomes the capture's failure
/// unless a Vulkan one came first, and the frames done end before the first frame not written.
void finish_writing(std::optional<EncoderPool>& encoders, FrameLog& log, LoopOutcome& loop) {
    engine::Result<void> written = encoders ? encoders->finish() : engine::Result<void>{};
    if (auto flushed = log.flush(); written && !flushed) {
        written = flushed;
    }
    if (!written && !loop.error) {
        loop.error = written.error();
    }
    if (encoders && encoders->first_failed_frame()) {
        loop.end = std::min(loop.end, *encoders->first_failed_frame());
    }
    // Frames handed over after the one that failed may be missing too: none is listed.
    if (auto dropped = log.drop_from(loop.end); !dropped && !loop.error) {
        loop.error = dropped.error();
    }
}

/// Ends the video after the frames (a stopped capture's video holds the frames done): ffmpeg's
/// failure becomes the capture's unless a Vulkan one came first. ffmpeg encodes as the frames
/// arrive, except a gif's palette, made from every frame at the end: the wait grows with them.
void finish_video(std::optional<VideoWriter>& video, LoopOutcome& loop) {
    if (!video) {
        return;
    }
    const auto limit = std::chrono::milliseconds(60000 + 100 * int64_t(video->frames_written()));
    if (auto done = video->finish(limit); !done && !loop.error) {
        loop.error = done.error();
    }
}

/// ffmpeg for --video, looked for (and the video's path checked) before anything is written; an
/// empty path without --video.
engine::Result<std::filesystem::path> ffmpeg_for(const Options& options) {
    if (options.video.empty()) {
        return std::filesystem::path();
    }
    if (auto writable = VideoWriter::check_path(options.video); !writable) {
        return std::unexpected(writable.error());
    }
    return VideoWriter::find_ffmpeg(options.video);
}

}  // namespace

unsigned capture_encoder_threads() {
    return std::clamp(usable_cpus(), 1u, 4u);
}

uint32_t capture_frame_slots() {
    // Frames are encoded where they were read back. With a core to spare for rendering, one more
    // slot than encoder threads lets every thread encode while the next frame renders; without
    // one (2 cores, 2 encoders) the extra slot only costs a frame of memory.
    const unsigned threads = capture_encoder_threads();
    return usable_cpus() > threads ? threads + 1 : threads;
}

std::vector<std::string> mapped_window_system_libraries() {
    // Matched on the file name's start; libX11-xcb (Mesa's WSI) is not Xlib proper.
    constexpr std::array<const char*, 6> kPrefixes{"libglfw", "libX11.so", "libvkshade_viewer",
                                                   "libGLX",  "libGL.so",  "libimgui"};
    std::set<std::string> found;
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line)) {
        const size_t slash = line.rfind('/');
        if (slash == std::string::npos) {
            continue;
        }
        const std::string name = line.substr(slash + 1);
        for (const char* prefix : kPrefixes) {
            if (name.starts_with(prefix)) {
                found.insert(name);
            }
        }
    }
    return {found.begin(), found.end()};
}

engine::Result<void> run_capture(const Options& options, const engine::Context& context,
                                 std::ostream& out, const CaptureTuning& tuning) {
    using Clock = std::chrono::steady_clock;
    // --resume is checked first: a capture.json that does not match is bad input, nothing written.
    const auto resume = find_resume_point(options);
    if (!resume) {
        return std::unexpected(resume.error());
    }
    if (auto one = check_one_capture(options, resume->name_digits); !one) {
        return std::unexpected(one.error());
    }
    if (resume->finished) {
        return report_finished(options, out);
    }
    const auto ffmpeg = ffmpeg_for(options);
    if (!ffmpeg) {
        return std::unexpected(ffmpeg.error());
    }
    auto setup = create_renderer(options, context, resume->first_frame);
    if (!setup) {
        return std::unexpected(setup.error());
    }
    const nlohmann::json inputs =  // the mesh files, by content (app/capture/input_identity.h)
        setup->obj_materials ? inputs_json(setup->obj_materials->files_read, options)
                             : nlohmann::json::array();
    if (auto same = check_same_inputs(options, inputs); !same) {
        return same;
    }
    // Every input has been checked by now: only now is anything written.
    auto lock = take_out_dir(options);  // held until the record is written
    if (!lock) {
        return std::unexpected(lock.error());
    }
    auto log = FrameLog::open(options, *resume, resume->name_digits, tuning.log);
    if (!log) {
        return std::unexpected(log.error());
    }
    if (auto w = write_partial_capture_json(options, context, inputs, *resume, log->streaming());
        !w) {
        return w;
    }
    // Room for the final record, so that a disk the frames fill still gets one listing them.
    const fs::path record = capture_record_path(options);
    const uint64_t listed = log->streaming() ? 0 : uint64_t(capture_frames(options).size());
    RecordReserve reserve = RecordReserve::make(record, RecordReserve::bytes_for(record, listed));
    const unsigned threads = options.format == ImageFormat::kNone ? 0 : capture_encoder_threads();
    std::optional<EncoderPool> encoders;
    if (threads > 0) {
        encoders.emplace(threads, setup->renderer->frames_in_flight(), options.format,
                         options.out_dir, resume->name_digits);
    }
    std::optional<VideoWriter> video;
    if (!options.video.empty()) {
        auto started = VideoWriter::start(*ffmpeg, options.video, options.scene.width,
                                          options.scene.height, options.scene.fps);
        if (!started) {
            return std::unexpected(started.error());
        }
        video.emplace(std::move(*started));
    }
    const auto start = Clock::now();
    LoopOutcome loop =
        render_frames(options, *setup->renderer, encoders ? &*encoders : nullptr,
                      video ? &*video : nullptr, *log, resume->first_frame, tuning.after_frame);
    finish_video(video, loop);
    // The frames handed over are written even after a Vulkan error: a capture that dies at frame
    // 9,000 keeps the 9,000.
    finish_writing(encoders, *log, loop);
    const CaptureOutcome outcome{resume->first_frame, loop.end,
                                 std::chrono::duration<double>(Clock::now() - start).count(),
                                 loop.error ? &*loop.error : nullptr};
    const EncodeFigures encode{threads, encoders ? encoders->busy_s() : 0.0};
    encoders.reset();
    const nlohmann::json created = finish_engine(options, *setup, loop.error.has_value(), threads);
    reserve.release();
    const auto recorded =
        write_capture_json(options, context, inputs, created, *log, *resume, encode, outcome);
    return report_end(options, *log, outcome, recorded, out);
}

}  // namespace app
