// app/capture/capture_loop.cpp — the frame loop (app/capture/capture_loop.h).
#include "app/capture/capture_loop.h"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>

#include "app/capture/shard.h"
#include "app/common/stop_signal.h"

namespace app {

namespace {

using Clock = std::chrono::steady_clock;

/// The frames submitted and not yet collected, oldest first: a fixed ring, no allocation.
class InFlight {
  public:
    struct Frame {
        int frame = 0;
        uint32_t slot = 0;
        double t = 0.0;
    };
    bool empty() const { return count_ == 0; }
    size_t size() const { return count_; }
    void push(const Frame& f) { ring_[(head_ + count_++) % ring_.size()] = f; }
    Frame pop() {
        const Frame f = ring_[head_];
        head_ = (head_ + 1) % ring_.size();
        --count_;
        return f;
    }

  private:
    std::array<Frame, 8> ring_{};  // more than any renderer's frames in flight
    size_t head_ = 0;
    size_t count_ = 0;
};

class Loop {
  public:
    Loop(const Options& options, engine::OffscreenRenderer& renderer, EncoderPool* encoders,
         VideoWriter* video, FrameLog& log, const std::function<void(int)>& after_frame)
        : options_(options),
          renderer_(renderer),
          encoders_(encoders),
          video_(video),
          log_(log),
          after_frame_(after_frame),
          progress_(!options.quiet && ::isatty(STDERR_FILENO) != 0) {}

    LoopOutcome run(int first);

  private:
    engine::Result<void> collect();
    bool should_stop() const {
        return stop_signal() != 0 || log_.failed() || (encoders_ != nullptr && encoders_->failed());
    }

    const Options& options_;
    engine::OffscreenRenderer& renderer_;
    EncoderPool* encoders_;
    VideoWriter* video_;
    FrameLog& log_;
    const std::function<void(int)>& after_frame_;
    const bool progress_;
    InFlight in_flight_;
    Clock::time_point last_handed_over_;
    int end_ = 0;
    int handed_over_ = 0;
};

/// Waits for the oldest frame in flight, hands its mapped pixels to the encoders (which release
/// its slot once written) and records its timings.
engine::Result<void> Loop::collect() {
    const InFlight::Frame f = in_flight_.pop();
    auto timing = renderer_.wait(f.slot);
    if (!timing) {
        return std::unexpected(timing.error());
    }
    if (encoders_ != nullptr || video_ != nullptr) {
        auto pixels = renderer_.mapped_rgba8(f.slot);
        if (!pixels) {
            return std::unexpected(pixels.error());
        }
        // The video first: the encoders release the slot once the image is written.
        if (video_ != nullptr) {
            if (auto written = video_->write(*pixels); !written) {
                return written;
            }
        }
        if (encoders_ != nullptr) {
            const VkExtent2D size = renderer_.target().extent();
            encoders_->push(f.frame, f.slot, {pixels->data(), size.width, size.height});
        }
    }
    const Clock::time_point now = Clock::now();
    const double frame_ms =
        std::chrono::duration<double, std::milli>(now - last_handed_over_).count();
    last_handed_over_ = now;
    log_.add({f.frame, f.t, frame_ms, timing->latency_ms, timing->gpu_ms, timing->copy_ms});
    end_ = f.frame + 1;
    ++handed_over_;
    if (progress_) {
        std::fprintf(stderr, "\rvkshade: frame %d/%d", end_, options_.frames);
    }
    if (after_frame_) {
        after_frame_(handed_over_);
    }
    return {};
}

LoopOutcome Loop::run(int first) {
    end_ = first;
    last_handed_over_ = Clock::now();
    const int end = capture_frames(options_).end;  // [.., frames), or a --shard's block
    for (int frame = first; frame < end && !should_stop(); ++frame) {
        if (in_flight_.size() == renderer_.frames_in_flight()) {
            if (auto c = collect(); !c) {
                return {end_, c.error()};
            }
        }
        if (encoders_ != nullptr) {
            // The slot's previous frame may still be read by an encoder.
            encoders_->wait_until_released(renderer_.next_slot());
        }
        // A fixed timestep: frame k is at t = k / fps on every run, so images are reproducible.
        const double t = double(frame) / options_.scene.fps;
        // GPU time from this run's first N frames (so that a short capture's median is not its
        // first, cold frame's) and then from frames 0, N, 2N, ...
        const int every = options_.gpu_time_every;
        const engine::GpuTime gpu = frame - first < every || frame % every == 0
                                        ? engine::GpuTime::kMeasure
                                        : engine::GpuTime::kSkip;
        auto slot = renderer_.submit(options_.scene, t, engine::FrameContent::kScene, gpu);
        if (!slot) {
            return {end_, slot.error()};
        }
        in_flight_.push({frame, *slot, t});
    }
    while (!in_flight_.empty()) {
        if (auto c = collect(); !c) {
            return {end_, c.error()};
        }
    }
    if (progress_) {
        std::fputc('\n', stderr);
    }
    return {end_, std::nullopt};
}

}  // namespace

LoopOutcome render_frames(const Options& options, engine::OffscreenRenderer& renderer,
                          EncoderPool* encoders, VideoWriter* video, FrameLog& log, int first,
                          const std::function<void(int)>& after_frame) {
    Loop loop(options, renderer, encoders, video, log, after_frame);
    return loop.run(first);
}

}  // namespace app
