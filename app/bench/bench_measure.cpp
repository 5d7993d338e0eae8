// app/bench/bench_measure.cpp — the in-process frame timing loops and encoding alone.
#include "app/bench/bench_measure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "app/capture/capture.h"
#include "app/capture/encoder_pool.h"
#include "app/capture/frame_name.h"
#include "app/common/stats.h"

namespace app {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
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
    std::vector<std::vector<double>> interval(static_cast<size_t>(rounds));
    std::vector<std::vector<double>> gpu(static_cast<size_t>(rounds));
    auto last = Clock::now();
    auto done = [&](int frame, uint32_t,
                    const engine::FrameTiming& timing) -> engine::Result<void> {
        const auto now = Clock::now();
        if (frame >= warmup) {
            const auto round = static_cast<size_t>((frame - warmup) / measured);
            interval[round].push_back(
                std::chrono::duration<double, std::milli>(now - last).count());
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
    for (size_t i = 1; i < interval.size(); ++i) {
        if (quantile(interval[i], 0.5) < quantile(interval[best], 0.5)) {
            best = i;
        }
    }
    FrameStats s;
    s.frame_median = quantile(interval[best], 0.5);
    s.frame_p95 = quantile(interval[best], 0.95);
    s.gpu_median = quantile(gpu[best], 0.5);
    s.gpu_p95 = quantile(gpu[best], 0.95);
    s.frames = measured;
    return s;
}

engine::Result<double> encode_only_s(const engine::ImageRgba8& frame, ImageFormat format,
                                     int frames, const fs::path& dir) {
    fs::create_directories(dir);
    const unsigned threads = capture_encoder_threads();
    // The capture's arrangement: its frame slots, each frame encoded where it lies (here the one
    // image stands in for every slot's read-back buffer).
    const uint32_t slots = capture_frame_slots();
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

}  // namespace app
