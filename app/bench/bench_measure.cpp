// app/bench/bench_measure.cpp — frame timing loops, peak memory, capture overlap and start-up
// timing.
#include "app/bench/bench_measure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/capture/capture.h"
#include "app/capture/encoder_pool.h"
#include "app/capture/frame_name.h"
#include "app/common/child_process.h"
#include "app/common/stats.h"

namespace app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// VmHWM of this process in MiB (0 where /proc is unavailable).
double peak_rss_mib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.starts_with("VmHWM:")) {
            return std::stod(line.substr(6)) / 1024.0;  // the kernel reports kB
        }
    }
    return 0.0;
}

engine::SceneParams default_scene(uint32_t width, uint32_t height) {
    engine::SceneParams p;
    p.width = width;
    p.height = height;
    return p;
}

engine::Result<engine::OffscreenRenderer> make_renderer(const engine::Context& context,
                                                        uint32_t width, uint32_t height) {
    return engine::OffscreenRenderer::create(context, engine::ColorFormat::kRgba8Unorm, width,
                                             height, 2);
}

/// Renders `frames` frames with two in flight; `on_done(frame, slot)` runs after each wait.
template <typename OnDone>
engine::Result<void> render_loop(engine::OffscreenRenderer& r, const engine::SceneParams& params,
                                 engine::FrameContent content, int frames, OnDone&& on_done) {
    std::deque<std::pair<int, uint32_t>> in_flight;
    auto collect = [&]() -> engine::Result<void> {
        const auto [frame, slot] = in_flight.front();
        in_flight.pop_front();
        auto timing = r.wait(slot);
        if (!timing) {
            return std::unexpected(timing.error());
        }
        return on_done(frame, slot, *timing);
    };
    for (int frame = 0; frame < frames; ++frame) {
        if (in_flight.size() == r.frames_in_flight()) {
            if (auto c = collect(); !c) {
                return c;
            }
        }
        auto slot = r.submit(params, double(frame) / params.fps, content);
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
    return {};
}

}  // namespace

double OverlapResult::ratio() const {
    const double slower = std::max(render_only_s, encode_only_s);
    return slower > 0.0 ? capture_s / slower : 0.0;
}

engine::MeshParams sphere_of(int triangles) {
    // 4r(r−1) ≈ triangles  ⇒  r ≈ (1 + sqrt(1 + triangles)) / 2.
    const int rings =
        std::max(2, static_cast<int>(std::lround((1.0 + std::sqrt(1.0 + triangles)) / 2.0)));
    engine::MeshParams mesh;
    mesh.kind = engine::MeshKind::kSphere;
    mesh.sphere_rings = rings;
    mesh.sphere_segments = 2 * rings;
    return mesh;
}

engine::Result<FrameStats> time_frames(engine::OffscreenRenderer& renderer,
                                       const engine::SceneParams& params,
                                       engine::FrameContent content, int warmup, int measured,
                                       int rounds) {
    const int total = warmup + measured * rounds;
    std::vector<std::vector<double>> cpu(static_cast<size_t>(rounds));
    std::vector<std::vector<double>> gpu(static_cast<size_t>(rounds));
    auto last = Clock::now();
    auto done = [&](int frame, uint32_t,
                    const engine::FrameTiming& timing) -> engine::Result<void> {
        const auto now = Clock::now();
        if (frame >= warmup) {
            const auto round = static_cast<size_t>((frame - warmup) / measured);
            cpu[round].push_back(std::chrono::duration<double, std::milli>(now - last).count());
            if (timing.gpu_ms) {
                gpu[round].push_back(*timing.gpu_ms);
            }
        }
        last = now;
        return {};
    };
    if (auto r = render_loop(renderer, params, content, total, done); !r) {
        return std::unexpected(r.error());
    }
    // The round with the lowest median: other processes on a shared machine only ever add time.
    size_t best = 0;
    for (size_t i = 1; i < cpu.size(); ++i) {
        if (quantile(cpu[i], 0.5) < quantile(cpu[best], 0.5)) {
            best = i;
        }
    }
    FrameStats s;
    s.cpu_median = quantile(cpu[best], 0.5);
    s.cpu_p95 = quantile(cpu[best], 0.95);
    s.gpu_median = quantile(gpu[best], 0.5);
    s.gpu_p95 = quantile(gpu[best], 0.95);
    s.frames = measured;
    return s;
}

engine::Result<MemoryResult> measure_memory(const engine::Context& context, uint32_t width,
                                            uint32_t height, int short_run, int long_run) {
    auto renderer = make_renderer(context, width, height);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    const engine::SceneParams params = default_scene(width, height);
    MemoryResult m{width, height, short_run, long_run};
    engine::ImageRgba8 image;  // read back every frame, as a capture does, into one image
    auto done = [&](int frame, uint32_t slot, const engine::FrameTiming&) -> engine::Result<void> {
        if (auto read = renderer->read_rgba8_into(slot, image); !read) {
            return read;
        }
        if (frame + 1 == short_run) {
            m.hwm_short_mib = peak_rss_mib();
            m.records_short = renderer->counters().command_buffers_recorded;
            m.pipelines_short = renderer->scene().pipelines().created().size();
        }
        return {};
    };
    if (auto r = render_loop(*renderer, params, engine::FrameContent::kScene, long_run, done); !r) {
        return std::unexpected(r.error());
    }
    m.hwm_long_mib = peak_rss_mib();
    m.records_long = renderer->counters().command_buffers_recorded;
    m.pipelines_long = renderer->scene().pipelines().created().size();
    return m;
}

namespace {

engine::Result<double> render_only_s(const engine::Context& context, int frames, uint32_t width,
                                     uint32_t height) {
    auto renderer = make_renderer(context, width, height);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    engine::ImageRgba8 image;
    auto done = [&](int, uint32_t slot, const engine::FrameTiming&) {
        return renderer->read_rgba8_into(slot, image);
    };
    const auto start = Clock::now();
    if (auto r = render_loop(*renderer, default_scene(width, height), engine::FrameContent::kScene,
                             frames, done);
        !r) {
        return std::unexpected(r.error());
    }
    return seconds_since(start);
}

engine::Result<double> encode_only_s(const engine::ImageRgba8& frame, ImageFormat format,
                                     int frames, const fs::path& dir) {
    fs::create_directories(dir);
    const unsigned threads = capture_encoder_threads();
    // The capture's arrangement: threads + 1 slots, each frame encoded where it lies (here the
    // one image stands in for every slot's read-back buffer).
    const uint32_t slots = threads + 1;
    EncoderPool pool(threads, slots, format, dir, frame_name_digits(frames));
    const auto start = Clock::now();
    for (int i = 0; i < frames; ++i) {
        const auto slot = static_cast<uint32_t>(i) % slots;
        pool.wait_until_released(slot);
        pool.push(i, slot, pixels_of(frame));
    }
    if (auto done = pool.finish(); !done) {
        return std::unexpected(done.error());
    }
    return seconds_since(start);
}

engine::Result<double> capture_s(const engine::Context& context, ImageFormat format, int frames,
                                 uint32_t width, uint32_t height, const fs::path& dir) {
    Options options;
    options.mode = Mode::kCapture;
    options.scene = default_scene(width, height);
    options.frames = frames;
    options.out_dir = dir;
    options.quiet = true;
    options.format = format;
    std::ostringstream summary;
    if (auto r = run_capture(options, context, summary); !r) {
        return std::unexpected(r.error());
    }
    // The capture's own clock: first submission to the last file written.
    std::ifstream in(dir / "capture.json");
    const auto doc = nlohmann::json::parse(in, nullptr, false);
    if (doc.is_discarded()) {
        return engine::fail(engine::Error::Kind::kIo,
                            (dir / "capture.json").string() + ": not readable JSON");
    }
    return doc["summary"]["wall_s"].get<double>();
}

}  // namespace

engine::Result<OverlapResult> measure_overlap(const engine::Context& context, ImageFormat format,
                                              int frames, uint32_t width, uint32_t height,
                                              int repeats, const fs::path& scratch) {
    OverlapResult o{format, frames, width, height, capture_encoder_threads()};
    auto renderer = make_renderer(context, width, height);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    auto frame = renderer->render_rgba8(default_scene(width, height));
    if (!frame) {
        return std::unexpected(frame.error());
    }
    std::vector<double> render, encode, capture;
    for (int i = 0; i < repeats; ++i) {
        auto r = render_only_s(context, frames, width, height);
        auto e = encode_only_s(*frame, format, frames, scratch / "encode");
        auto c = capture_s(context, format, frames, width, height, scratch / "capture");
        if (!r || !e || !c) {
            return std::unexpected(!r ? r.error() : !e ? e.error() : c.error());
        }
        render.push_back(*r);
        encode.push_back(*e);
        capture.push_back(*c);
    }
    o.render_only_s = quantile(render, 0.5);
    o.encode_only_s = quantile(encode, 0.5);
    o.capture_s = quantile(capture, 0.5);
    return o;
}

namespace {

/// Runs this executable with `args` and XDG_CACHE_HOME=`cache`; seconds from spawn to exit.
engine::Result<double> timed_run(const std::vector<std::string>& args, const fs::path& cache) {
    std::error_code ec;
    SpawnRequest request;
    request.binary = fs::read_symlink("/proc/self/exe", ec);
    request.args = args;
    request.env = child_environment({}, {"XDG_CACHE_HOME=" + cache.string()});
    auto child = ChildProcess::spawn(request);
    if (!child) {
        return std::unexpected(child.error());
    }
    const ChildExit exit = child->wait();
    if (exit.code != 0) {
        return engine::fail(engine::Error::Kind::kIo,
                            "start-up run of " + request.binary.string() + " --frames 1 failed");
    }
    return exit.wall_s;
}

}  // namespace

engine::Result<StartupResult> measure_startup(const fs::path& scratch, int repeats) {
    const fs::path cache = scratch / "cache";
    const std::vector<std::string> args{
        "--frames", "1", "--size", "800x600", "--quiet", "--out", (scratch / "startup").string()};
    std::vector<double> cold, warm;
    for (int i = 0; i < repeats; ++i) {
        fs::remove_all(cache);
        auto c = timed_run(args, cache);
        auto w = c ? timed_run(args, cache) : c;
        if (!w) {
            return std::unexpected(w.error());
        }
        if (!fs::exists(scratch / "startup" / "frame_0000.png")) {
            return engine::fail(engine::Error::Kind::kIo, "the start-up run wrote no image");
        }
        cold.push_back(*c);
        warm.push_back(*w);
    }
    return StartupResult{quantile(cold, 0.5), quantile(warm, 0.5), repeats};
}

}  // namespace app
