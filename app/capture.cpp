// app/capture.cpp — the capture loop, capture.json and the --verbose account of what was created.
#include "app/capture.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/frame_encoder.h"
#include "app/obj_loader.h"
#include "app/scene_json.h"
#include "engine/offscreen.h"
#include "engine/pipeline_cache.h"
#include "engine/png.h"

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

double percentile(std::vector<double> values, double p) {
    if (values.empty()) {
        return 0.0;
    }
    std::sort(values.begin(), values.end());
    const double rank = p * double(values.size() - 1);
    const auto lo = static_cast<size_t>(rank);
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (rank - double(lo));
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

void print_verbose(const nlohmann::json& engine, unsigned threads, ImageFormat format) {
    std::fprintf(stderr, "vkshade: %s\n", engine["pipeline_cache"].get<std::string>().c_str());
    for (const auto& key : engine["pipelines_created"]) {
        std::fprintf(stderr, "vkshade: created pipeline %s\n", key.get<std::string>().c_str());
    }
    for (const auto& key : engine["variants_used"]) {
        std::fprintf(stderr, "vkshade: used variant %s\n", key.get<std::string>().c_str());
    }
    std::fprintf(stderr,
                 "vkshade: created %u frame slots (command buffer, fence, timestamps, read-back) "
                 "and %u %s encoder threads\n",
                 engine["frames_in_flight"].get<unsigned>(), threads,
                 format == ImageFormat::kPng ? "png" : "ppm");
    std::fprintf(stderr,
                 "vkshade: uploaded %llu mesh(es) (%zu triangles); recorded %llu command buffers "
                 "for %llu frames (%llu object draws, %llu lamp draws)\n",
                 engine["mesh_uploads"].get<unsigned long long>(),
                 engine["triangles"].get<size_t>(),
                 engine["command_buffers_recorded"].get<unsigned long long>(),
                 engine["frames_submitted"].get<unsigned long long>(),
                 engine["object_draws_recorded"].get<unsigned long long>(),
                 engine["lamp_draws_recorded"].get<unsigned long long>());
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

Timings collect_timings(const std::vector<FrameRecord>& frames, ImageFormat format) {
    Timings t;
    for (size_t i = 0; i < frames.size(); ++i) {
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

/// Renders every frame and feeds the encoders; frame k+1 renders while frame k is encoded.
engine::Result<void> render_frames(const Options& options, engine::OffscreenRenderer& renderer,
                                   EncoderPool& encoders, std::vector<FrameRecord>& frames) {
    const bool progress = !options.quiet && ::isatty(STDERR_FILENO) != 0;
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
        if (progress) {
            std::fprintf(stderr, "\rvkshade: frame %d/%d", frame + 1, options.frames);
        }
        return {};
    };
    for (int frame = 0; frame < options.frames; ++frame) {
        if (in_flight.size() == renderer.frames_in_flight()) {
            if (auto c = collect(); !c) {
                return c;
            }
        }
        // A fixed timestep: frame k is at t = k / fps on every run, so images are reproducible.
        const double t = double(frame) / options.scene.fps;
        frames[static_cast<size_t>(frame)].t = t;
        auto slot = renderer.submit(options.scene, t);
        if (!slot) {
            return std::unexpected(slot.error());
        }
        in_flight.emplace_back(frame, *slot);
    }
    while (!in_flight.empty()) {
        if (auto c = collect(); !c) {
            return c;
        }
    }
    if (progress) {
        std::fputc('\n', stderr);
    }
    return {};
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
    auto cache = engine::PipelineCache::open(context, engine::PipelineCache::default_folder());
    if (!cache) {
        return std::unexpected(cache.error());
    }
    const auto format =
        scene.srgb ? engine::ColorFormat::kRgba8Srgb : engine::ColorFormat::kRgba8Unorm;
    // An OBJ is loaded here, before anything is written, so a bad file leaves no output behind.
    auto loader = make_mesh_loader(scene.mesh);
    if (!loader) {
        return std::unexpected(loader.error());
    }
    auto renderer = engine::OffscreenRenderer::create(context, format, scene.width, scene.height, 2,
                                                      std::move(*loader), cache->get());
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    // Every input has been checked by now (the size against the device, too): only now is
    // anything written.
    if (auto dir = prepare_out_dir(options.out_dir); !dir) {
        return dir;
    }

    const unsigned threads = capture_encoder_threads();
    EncoderPool encoders(threads, 2 * size_t{threads}, options.format);
    std::vector<FrameRecord> frames(static_cast<size_t>(options.frames));
    const auto start = Clock::now();
    if (auto rendered = render_frames(options, *renderer, encoders, frames); !rendered) {
        return rendered;
    }
    if (auto written = encoders.finish(); !written) {
        return written;
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    // A cache that cannot be written costs the next run time, not this run its images.
    const auto saved = cache->save();
    const nlohmann::json engine = engine_json(*renderer, *cache);
    if (options.verbose) {
        print_verbose(engine, threads, options.format);
        if (!saved) {
            std::fprintf(stderr, "vkshade: warning: %s\n", saved.error().message.c_str());
        }
    }

    const Timings timings = collect_timings(frames, options.format);
    const double fps = double(options.frames) / wall_s;
    nlohmann::json summary = {{"frames", options.frames},
                              {"wall_s", wall_s},
                              {"frames_per_s", fps},
                              {"format", options.format == ImageFormat::kPng ? "png" : "ppm"},
                              {"encoder_threads", threads},
                              {"encode_busy_s", encoders.busy_s()},
                              {"cpu_ms_median", percentile(timings.cpu, 0.5)},
                              {"cpu_ms_p95", percentile(timings.cpu, 0.95)}};
    if (!timings.gpu.empty()) {
        summary["gpu_ms_median"] = percentile(timings.gpu, 0.5);
        summary["gpu_ms_p95"] = percentile(timings.gpu, 0.95);
    }
    const nlohmann::json doc = {{"vkshade_version", "0.1.0"},
                                {"scene", scene_to_json(scene)},
                                {"device", device_json(context.device_info())},
                                {"pipelines", engine["pipelines_created"]},
                                {"engine", engine},
                                {"summary", summary},
                                {"frames", timings.per_frame}};
    const std::string text = doc.dump(2) + "\n";
    if (auto w = engine::write_file_atomic(options.out_dir / "capture.json",
                                           std::vector<uint8_t>(text.begin(), text.end()));
        !w) {
        return w;
    }

    char line[256];
    std::snprintf(
        line, sizeof(line),
        "vkshade: %d frames (%s, %ux%u) -> %s | frame ms median %.2f, p95 %.2f "
        "(GPU median %s) | %.1f frames/s",
        options.frames, engine::to_string(scene.shading), scene.width, scene.height,
        options.out_dir.c_str(), percentile(timings.cpu, 0.5), percentile(timings.cpu, 0.95),
        timings.gpu.empty() ? "n/a"
                            : (std::to_string(percentile(timings.gpu, 0.5)).substr(0, 5)).c_str(),
        fps);
    out << line << '\n';
    return {};
}

}  // namespace app
