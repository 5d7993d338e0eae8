// app/capture/capture.cpp — the capture loop, capture.json and the --verbose account of what was
// created.
#include "app/capture/capture.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/capture/capture_resume.h"
#include "app/capture/frame_encoder.h"
#include "app/capture/shard.h"
#include "app/common/json_text.h"
#include "app/common/stats.h"
#include "app/common/stop_signal.h"
#include "app/scene_io/obj_loader.h"
#include "app/scene_io/scene_json.h"
#include "engine/core/atomic_file.h"
#include "engine/core/pipeline_cache.h"
#include "engine/rendering/offscreen.h"

namespace app {

namespace fs = std::filesystem;

namespace {

/// Creates `dir` and proves it writable, before any frame is rendered.
engine::Result<void> prepare_out_dir(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            "--out " + dir.string() + ": cannot create the folder (" +
                                (ec ? ec.message() : "not a folder") + ")");
    }
    if (::access(dir.c_str(), W_OK) != 0) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            "--out " + dir.string() + ": the folder is not writable");
    }
    return {};
}

nlohmann::json device_json(const engine::DeviceInfo& d) {
    return {{"name", d.name},
            {"type", engine::to_string(d.type)},
            {"driver", d.driver_name},
            {"driver_info", d.driver_info},
            {"api_version", engine::version_string(d.api_version)},
            {"driver_version", d.driver_version}};
}

struct FrameRecord {
    double t = 0.0;
    engine::FrameTiming timing;
};

/// What the engine created and did, for capture.json and --verbose.
nlohmann::json engine_json(const engine::OffscreenRenderer& renderer,
                           const engine::PipelineCache& cache) {
    nlohmann::json created = nlohmann::json::array();
    for (const engine::PipelineKey& key : renderer.scene().pipelines().created()) {
        created.push_back(engine::describe(key));
    }
    nlohmann::json used = nlohmann::json::array();
    for (const engine::PipelineKey& key : renderer.scene().variants_used()) {
        used.push_back(engine::describe(key));
    }
    const engine::RenderCounters& c = renderer.scene().counters();
    return {{"pipelines_created", created},
            {"variants_used", used},
            {"frames_submitted", renderer.counters().frames_submitted},
            {"command_buffers_recorded", renderer.counters().command_buffers_recorded},
            {"object_draws_recorded", c.object_draws},
            {"lamp_draws_recorded", c.lamp_draws},
            {"uniform_updates", c.uniform_updates},
            {"mesh_uploads", c.mesh_uploads},
            {"triangles", renderer.scene().triangle_count()},
            {"frames_in_flight", renderer.frames_in_flight()},
            {"pipeline_cache", cache.load_message()}};
}

void print_verbose(const nlohmann::json& created, unsigned threads, ImageFormat format) {
    std::fprintf(stderr, "vkshade: %s\n", created["pipeline_cache"].get<std::string>().c_str());
    for (const auto& key : created["pipelines_created"]) {
        std::fprintf(stderr, "vkshade: created pipeline %s\n", key.get<std::string>().c_str());
    }
    for (const auto& key : created["variants_used"]) {
        std::fprintf(stderr, "vkshade: used variant %s\n", key.get<std::string>().c_str());
    }
    std::fprintf(stderr,
                 "vkshade: created %u frame slots (command buffer, fence, timestamps, read-back) "
                 "and %u %s encoder threads\n",
                 created["frames_in_flight"].get<unsigned>(), threads,
                 format == ImageFormat::kPng ? "png" : "ppm");
    std::fprintf(stderr,
                 "vkshade: uploaded %llu mesh(es) (%zu triangles); recorded %llu command buffers "
                 "for %llu frames (%llu object draws, %llu lamp draws)\n",
                 created["mesh_uploads"].get<unsigned long long>(),
                 created["triangles"].get<size_t>(),
                 created["command_buffers_recorded"].get<unsigned long long>(),
                 created["frames_submitted"].get<unsigned long long>(),
                 created["object_draws_recorded"].get<unsigned long long>(),
                 created["lamp_draws_recorded"].get<unsigned long long>());
    std::string libs;
    for (const std::string& lib : mapped_window_system_libraries()) {
        libs += (libs.empty() ? "" : ", ") + lib;
    }
    std::fprintf(stderr, "vkshade: window-system libraries mapped: %s\n",
                 libs.empty() ? "none" : libs.c_str());
}

/// The frames part of capture.json and the summary.
struct Timings {
    nlohmann::json per_frame = nlohmann::json::array();
    std::vector<double> cpu;
    std::vector<double> gpu;
};

/// Frames [first, end) of this run, after `earlier` (the records of a run --resume continues).
Timings collect_timings(const std::vector<FrameRecord>& frames, int first, int end,
                        const nlohmann::json& earlier, ImageFormat format) {
    Timings t;
    t.per_frame = earlier;
    for (auto i = static_cast<size_t>(first); i < static_cast<size_t>(end); ++i) {
        const FrameRecord& f = frames[i];
        t.cpu.push_back(f.timing.cpu_ms);
        nlohmann::json j = {{"frame", i},
                            {"file", frame_file_name(static_cast<int>(i), format)},
                            {"t", f.t},
                            {"cpu_ms", f.timing.cpu_ms}};
        j["gpu_ms"] = f.timing.gpu_ms ? nlohmann::json(*f.timing.gpu_ms) : nlohmann::json();
        if (f.timing.gpu_ms) {
            t.gpu.push_back(*f.timing.gpu_ms);
        }
        t.per_frame.push_back(std::move(j));
    }
    return t;
}

/// How far render_frames got: frames [first, end) were handed to the encoders; `error` is the
/// Vulkan failure that ended it early (a lost device, memory), if one did.
struct RenderOutcome {
    int end = 0;
    std::optional<engine::Error> error;
};

/// Renders frames from `first` on and feeds the encoders; frame k+1 renders while frame k is
/// encoded. Stops submitting when a stop signal arrives or an image could not be written (a full
/// disk), after the frames in flight. A Vulkan error stops it at once: the frames in flight are
/// dropped (a lost device's images cannot be trusted), the ones before them are kept.
RenderOutcome render_frames(const Options& options, engine::OffscreenRenderer& renderer,
                            EncoderPool& encoders, std::vector<FrameRecord>& frames, int first) {
    const bool progress = !options.quiet && ::isatty(STDERR_FILENO) != 0;
    RenderOutcome outcome{first, std::nullopt};
    std::deque<std::pair<int, uint32_t>> in_flight;  // (frame, slot)
    auto collect = [&]() -> engine::Result<void> {
        const auto [frame, slot] = in_flight.front();
        in_flight.pop_front();
        auto timing = renderer.wait(slot);
        if (!timing) {
            return std::unexpected(timing.error());
        }
        frames[static_cast<size_t>(frame)].timing = *timing;
        engine::ImageRgba8 image = encoders.take_image();
        if (auto read = renderer.read_rgba8_into(slot, image); !read) {
            return read;
        }
        encoders.push(options.out_dir / frame_file_name(frame, options.format), std::move(image));
        outcome.end = frame + 1;
        if (progress) {
            std::fprintf(stderr, "\rvkshade: frame %d/%d", frame + 1, options.frames);
        }
        return {};
    };
    for (int frame = first; frame < capture_frames(options).end; ++frame) {
        if (stop_signal() != 0 || encoders.failed()) {
            break;
        }
        if (in_flight.size() == renderer.frames_in_flight()) {
            if (auto c = collect(); !c) {
                outcome.error = c.error();
                return outcome;
            }
        }
        // A fixed timestep: frame k is at t = k / fps on every run, so images are reproducible.
        const double t = double(frame) / options.scene.fps;
        frames[static_cast<size_t>(frame)].t = t;
        auto slot = renderer.submit(options.scene, t);
        if (!slot) {
            outcome.error = slot.error();
            return outcome;
        }
        in_flight.emplace_back(frame, *slot);
    }
    while (!in_flight.empty()) {
        if (auto c = collect(); !c) {
            outcome.error = c.error();
            return outcome;
        }
    }
    if (progress) {
        std::fputc('\n', stderr);
    }
    return outcome;
}

engine::Result<void> write_json_atomic(const fs::path& path, const nlohmann::json& doc) {
    const std::string text = json_text(doc, 2) + "\n";
    return engine::write_file_atomic(path, std::vector<uint8_t>(text.begin(), text.end()));
}

/// capture.json's account of how far the capture got: frames [0, end) are on disk; `failure` is
/// the error that ended it early, if one did.
void mark_progress(nlohmann::json& doc, const Options& options, int first, int end,
                   const engine::Error* failure = nullptr) {
    const Block block = capture_frames(options);  // [0, frames), or a --shard's frames
    doc["partial"] = end < block.end;
    doc["frames_completed"] = end;
    doc["frames_requested"] = options.frames;
    if (first > block.begin) {
        doc["resumed_from"] = first;
    }
    if (options.shard) {
        doc["shard"] = shard_json(*options.shard, options.frames);
    }
    if (const int signal_number = stop_signal(); signal_number != 0 && end < block.end) {
        doc["stopped_by"] = stop_signal_name(signal_number);
    }
    if (failure != nullptr) {
        doc["stopped_by"] = failure->message;
    }
}

/// Written before the first frame, so a capture killed outright still leaves its scene beside
/// its frames, marked partial, for --resume.
engine::Result<void> write_partial_capture_json(const Options& options,
                                                const engine::Context& context,
                                                const ResumePoint& resume) {
    const char* format = options.format == ImageFormat::kPng ? "png" : "ppm";
    nlohmann::json doc = {{"vkshade_version", "0.1.0"},
                          {"scene", scene_to_json(options.scene)},
                          {"device", device_json(context.device_info())},
                          {"summary", {{"format", format}}},
                          {"frames", resume.earlier_frames}};
    mark_progress(doc, options, resume.first_frame, resume.first_frame);
    doc["partial"] = true;
    return write_json_atomic(capture_record_path(options), doc);
}

/// <out>/capture.json: every parameter, the device, what the engine created, the timings of
/// frames [first, end) rendered by this run.
engine::Result<void> write_capture_json(const Options& options, const engine::Context& context,
                                        const nlohmann::json& created, const Timings& timings,
                                        double wall_s, const EncoderPool& encoders, int first,
                                        int end, const engine::Error* failure) {
    const double fps = double(end - first) / wall_s;
    nlohmann::json summary = {{"frames", end - first},
                              {"wall_s", wall_s},
                              {"frames_per_s", fps},
                              {"format", options.format == ImageFormat::kPng ? "png" : "ppm"},
                              {"encoder_threads", encoders.threads()},
                              {"encode_busy_s", encoders.busy_s()},
                              {"cpu_ms_median", quantile(timings.cpu, 0.5)},
                              {"cpu_ms_p95", quantile(timings.cpu, 0.95)}};
    if (!timings.gpu.empty()) {
        summary["gpu_ms_median"] = quantile(timings.gpu, 0.5);
        summary["gpu_ms_p95"] = quantile(timings.gpu, 0.95);
    }
    nlohmann::json doc = {{"vkshade_version", "0.1.0"},
                          {"scene", scene_to_json(options.scene)},
                          {"device", device_json(context.device_info())},
                          {"pipelines", created["pipelines_created"]},
                          {"engine", created},
                          {"summary", summary},
                          {"frames", timings.per_frame}};
    mark_progress(doc, options, first, end, failure);
    return write_json_atomic(capture_record_path(options), doc);
}

}  // namespace

unsigned capture_encoder_threads() {
    return std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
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
                                 std::ostream& out) {
    using Clock = std::chrono::steady_clock;
    const engine::SceneParams& scene = options.scene;
    // --resume is checked first: a capture.json that does not match is bad input, nothing written.
    const auto resume = find_resume_point(options);
    if (!resume) {
        return std::unexpected(resume.error());
    }
    const int first = resume->first_frame;
    auto cache = engine::PipelineCache::open(context, engine::PipelineCache::default_folder());
    if (!cache) {
        return std::unexpected(cache.error());
    }
    if (!cache->warning().empty()) {
        std::fprintf(stderr, "vkshade: warning: %s\n", cache->warning().c_str());
    }
    const auto format =
        scene.srgb ? engine::ColorFormat::kRgba8Srgb : engine::ColorFormat::kRgba8Unorm;
    // An OBJ is loaded here, before anything is written, so a bad file leaves no output behind.
    auto loader = make_mesh_loader(scene.mesh, options.verbose ? stderr : nullptr);
    if (!loader) {
        return std::unexpected(loader.error());
    }
    auto renderer = engine::OffscreenRenderer::create(context, format, scene.width, scene.height, 2,
                                                      std::move(*loader), cache->get());
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    if (auto prepared = renderer->prepare(scene, double(first) / scene.fps); !prepared) {
        return prepared;  // the mesh is built and uploaded before anything is written
    }
    // Every input has been checked by now (the size against the device, too): only now is
    // anything written.
    if (auto dir = prepare_out_dir(options.out_dir); !dir) {
        return dir;
    }
    if (auto marked = write_partial_capture_json(options, context, *resume); !marked) {
        return marked;
    }

    const unsigned threads = capture_encoder_threads();
    EncoderPool encoders(threads, 2 * size_t{threads}, options.format);
    std::vector<FrameRecord> frames(static_cast<size_t>(options.frames));
    const auto start = Clock::now();
    const RenderOutcome rendered = render_frames(options, *renderer, encoders, frames, first);
    const int end = rendered.end;
    const engine::Error* failure = rendered.error ? &*rendered.error : nullptr;
    // The frames handed over are written even after a Vulkan error: a capture that dies at frame
    // 9,000 keeps the 9,000 (a disk error, though, is the one to report).
    if (auto written = encoders.finish(); !written) {
        return written;
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    // A cache that cannot be written costs the next run time, not this run its images. After a
    // failure the device has nothing trustworthy to save.
    const auto saved = failure == nullptr ? cache->save() : engine::Result<void>{};
    const nlohmann::json created = engine_json(*renderer, *cache);
    if (options.verbose) {
        print_verbose(created, threads, options.format);
    }
    if (!saved) {
        std::fprintf(stderr, "vkshade: warning: %s (the pipeline cache was not saved)\n",
                     saved.error().message.c_str());
    }

    const Timings timings =
        collect_timings(frames, first, end, resume->earlier_frames, options.format);
    if (auto w = write_capture_json(options, context, created, timings, wall_s, encoders, first,
                                    end, failure);
        !w) {
        return w;
    }
    const Block block = capture_frames(options);  // a shard counts its own frames
    if (failure != nullptr) {
        engine::Error error = *failure;
        error.message += " (after " + std::to_string(end - block.begin) + " of " +
                         std::to_string(block.size()) + " frames; " +
                         capture_record_path(options).string() +
                         " is marked partial, --resume continues it)";
        return std::unexpected(std::move(error));
    }
    if (end < block.end) {
        std::fprintf(stderr,
                     "vkshade: stopped by %s after %d of %d frames; %s is marked partial (--resume "
                     "continues it)\n",
                     stop_signal_name(stop_signal()), end - block.begin, block.size(),
                     capture_record_path(options).c_str());
    }
    const double fps = double(end - first) / wall_s;
    char line[256];
    std::snprintf(line, sizeof(line),
                  "vkshade: %d frames (%s, %ux%u) -> %s | frame ms median %.2f, p95 %.2f "
                  "(GPU median %s) | %.1f frames/s",
                  end - first, engine::to_string(scene.shading), scene.width, scene.height,
                  options.out_dir.c_str(), quantile(timings.cpu, 0.5), quantile(timings.cpu, 0.95),
                  timings.gpu.empty()
                      ? "n/a"
                      : (std::to_string(quantile(timings.gpu, 0.5)).substr(0, 5)).c_str(),
                  fps);
    out << line << '\n';
    return {};
}

}  // namespace app
