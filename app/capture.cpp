// app/capture.cpp — the capture loop, the encoder threads and capture.json.
#include "app/capture.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/scene_json.h"
#include "engine/offscreen.h"
#include "engine/png.h"

namespace app {

namespace fs = std::filesystem;

namespace {

std::string frame_name(int frame) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04d.png", frame);
    return name;
}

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

/// PNG encoding on worker threads with a bounded queue, so memory stays flat over long captures.
class EncoderPool {
  public:
    explicit EncoderPool(unsigned threads, size_t max_queued) : max_queued_(max_queued) {
        for (unsigned i = 0; i < threads; ++i) {
            workers_.emplace_back([this] { work(); });
        }
    }
    ~EncoderPool() { finish(); }

    void push(fs::path path, engine::ImageRgba8 image) {
        std::unique_lock lock(mutex_);
        space_.wait(lock, [&] { return queue_.size() < max_queued_; });
        queue_.push_back({std::move(path), std::move(image)});
        ready_.notify_one();
    }

    /// Waits for every queued image; returns the first error.
    engine::Result<void> finish() {
        {
            std::lock_guard lock(mutex_);
            done_ = true;
        }
        ready_.notify_all();
        for (std::thread& t : workers_) {
            if (t.joinable()) {
                t.join();
            }
        }
        std::lock_guard lock(mutex_);
        if (error_) {
            return std::unexpected(*error_);
        }
        return {};
    }

  private:
    struct Job {
        fs::path path;
        engine::ImageRgba8 image;
    };

    void work() {
        for (;;) {
            Job job;
            {
                std::unique_lock lock(mutex_);
                ready_.wait(lock, [&] { return done_ || !queue_.empty(); });
                if (queue_.empty()) {
                    return;
                }
                job = std::move(queue_.front());
                queue_.pop_front();
                space_.notify_one();
            }
            // zlib level 6: within a few percent of level 8's size at about half the time.
            auto written = engine::write_png(job.path, job.image, 6);
            if (!written) {
                std::lock_guard lock(mutex_);
                if (!error_) {
                    error_ = written.error();
                }
            }
        }
    }

    size_t max_queued_;
    std::mutex mutex_;
    std::condition_variable ready_;
    std::condition_variable space_;
    std::deque<Job> queue_;
    bool done_ = false;
    std::optional<engine::Error> error_;
    std::vector<std::thread> workers_;
};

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

}  // namespace

engine::Result<void> run_capture(const Options& options, const engine::Context& context,
                                 std::ostream& out) {
    using Clock = std::chrono::steady_clock;
    const engine::SceneParams& scene = options.scene;
    const auto format =
        scene.srgb ? engine::ColorFormat::kRgba8Srgb : engine::ColorFormat::kRgba8Unorm;
    auto renderer =
        engine::OffscreenRenderer::create(context, format, scene.width, scene.height, 2);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    // Every input has been checked by now (the size against the device, too): only now is
    // anything written.
    if (auto dir = prepare_out_dir(options.out_dir); !dir) {
        return dir;
    }

    const bool progress = !options.quiet && ::isatty(STDERR_FILENO) != 0;
    const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
    EncoderPool encoders(threads, 2 * size_t{threads});
    std::vector<FrameRecord> frames(static_cast<size_t>(options.frames));
    std::deque<std::pair<int, uint32_t>> in_flight;  // (frame, slot)
    const auto start = Clock::now();

    auto collect = [&]() -> engine::Result<void> {
        const auto [frame, slot] = in_flight.front();
        in_flight.pop_front();
        auto timing = renderer->wait(slot);
        if (!timing) {
            return std::unexpected(timing.error());
        }
        frames[static_cast<size_t>(frame)].timing = *timing;
        auto image = renderer->read_rgba8(slot);
        if (!image) {
            return std::unexpected(image.error());
        }
        encoders.push(options.out_dir / frame_name(frame), std::move(*image));
        if (progress) {
            std::fprintf(stderr, "\rvkshade: frame %d/%d", frame + 1, options.frames);
        }
        return {};
    };

    for (int frame = 0; frame < options.frames; ++frame) {
        if (in_flight.size() == renderer->frames_in_flight()) {
            if (auto c = collect(); !c) {
                return c;
            }
        }
        // A fixed timestep: frame k is at t = k / fps on every run, so images are reproducible.
        const double t = double(frame) / scene.fps;
        frames[static_cast<size_t>(frame)].t = t;
        auto slot = renderer->submit(scene, t);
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
    if (auto written = encoders.finish(); !written) {
        return written;
    }
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (progress) {
        std::fputc('\n', stderr);
    }

    std::vector<double> cpu, gpu;
    nlohmann::json per_frame = nlohmann::json::array();
    for (size_t i = 0; i < frames.size(); ++i) {
        const FrameRecord& f = frames[i];
        cpu.push_back(f.timing.cpu_ms);
        nlohmann::json j = {{"frame", i},
                            {"file", frame_name(static_cast<int>(i))},
                            {"t", f.t},
                            {"cpu_ms", f.timing.cpu_ms}};
        j["gpu_ms"] = f.timing.gpu_ms ? nlohmann::json(*f.timing.gpu_ms) : nlohmann::json();
        if (f.timing.gpu_ms) {
            gpu.push_back(*f.timing.gpu_ms);
        }
        per_frame.push_back(std::move(j));
    }
    const double fps = double(options.frames) / wall_s;
    nlohmann::json summary = {{"frames", options.frames},
                              {"wall_s", wall_s},
                              {"frames_per_s", fps},
                              {"cpu_ms_median", percentile(cpu, 0.5)},
                              {"cpu_ms_p95", percentile(cpu, 0.95)}};
    if (!gpu.empty()) {
        summary["gpu_ms_median"] = percentile(gpu, 0.5);
        summary["gpu_ms_p95"] = percentile(gpu, 0.95);
    }
    nlohmann::json pipelines = nlohmann::json::array();
    for (const engine::PipelineKey& key : renderer->scene().pipelines().created()) {
        pipelines.push_back(engine::describe(key));
    }
    const nlohmann::json doc = {{"vkshade_version", "0.1.0"},
                                {"scene", scene_to_json(scene)},
                                {"device", device_json(context.device_info())},
                                {"pipelines", pipelines},
                                {"summary", summary},
                                {"frames", per_frame}};
    const std::string text = doc.dump(2) + "\n";
    if (auto w = engine::write_file_atomic(options.out_dir / "capture.json",
                                           std::vector<uint8_t>(text.begin(), text.end()));
        !w) {
        return w;
    }

    char line[256];
    std::snprintf(line, sizeof(line),
                  "vkshade: %d frames (%s, %ux%u) -> %s | frame ms median %.2f, p95 %.2f "
                  "(GPU median %s) | %.1f frames/s",
                  options.frames, engine::to_string(scene.shading), scene.width, scene.height,
                  options.out_dir.c_str(), percentile(cpu, 0.5), percentile(cpu, 0.95),
                  gpu.empty() ? "n/a" : (std::to_string(percentile(gpu, 0.5)).substr(0, 5)).c_str(),
                  fps);
    out << line << '\n';
    return {};
}

}  // namespace app
