// app/viewer/frame_stats.h — the viewer's frame times: the panel's plot, the --verbose line once a
// second, and the --quit-after summary.
//
// A frame's interval is the time from one present to the next (what a user sees as frames per
// second); its CPU time is the viewer's own work for it (input, panel, recording, submit), without
// the wait for an earlier frame; its GPU time comes from timestamp queries, a frame or two later.
#pragma once

#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace viewer {

/// The last few seconds of CPU and GPU times, for ImGui::PlotLines.
class FramePlot {
  public:
    static constexpr int kSamples = 240;
    /// A frame's CPU time, with the latest GPU time beside it.
    void push_cpu(double cpu_ms);
    /// The GPU time of the last finished frame, when one is known.
    void push_gpu(std::optional<double> gpu_ms) {
        if (gpu_ms) {
            latest_gpu_ = gpu_ms;
        }
    }
    const float* cpu() const { return cpu_.data(); }
    const float* gpu() const { return gpu_.data(); }
    int count() const { return count_; }
    int offset() const { return head_; }  ///< oldest sample, for ImGui::PlotLines
    double latest_cpu() const { return latest_cpu_; }
    /// The last GPU time measured; nullopt until the first frame's timestamps are read.
    std::optional<double> latest_gpu() const { return latest_gpu_; }
    double latest_interval() const { return latest_interval_; }
    void set_interval(double ms) { latest_interval_ = ms; }

  private:
    std::array<float, kSamples> cpu_{};
    std::array<float, kSamples> gpu_{};
    int head_ = 0;
    int count_ = 0;
    double latest_cpu_ = 0.0;
    std::optional<double> latest_gpu_;
    double latest_interval_ = 0.0;
};

/// Frame-to-frame intervals and GPU times of a run, for --quit-after's summary, and of the current
/// second, for --verbose.
class FrameLog {
  public:
    using Clock = std::chrono::steady_clock;
    /// `keep_run`: keep every interval for summary() (--quit-after); otherwise only the current
    /// second's, so a viewer left open for days stays flat in memory.
    explicit FrameLog(bool keep_run = false) : keep_run_(keep_run) {}
    /// Notes a presented frame; returns its interval since the previous one (0 for the first, or
    /// the first after a pause: an idle viewer's sleep is no frame time).
    double presented(Clock::time_point now, bool continuous);
    void gpu_time(double ms);

    size_t frames() const { return frames_; }
    /// "N frames (...) | frame ms median M, p95 P (GPU median G) | F frames/s", the capture's
    /// summary for the viewer: `what` goes in the parentheses.
    std::string summary(const std::string& what) const;
    /// The --verbose line of the second that just ended, or "" while it lasts.
    std::string second_line(Clock::time_point now, const std::string& what);

  private:
    bool keep_run_ = false;
    std::optional<Clock::time_point> last_;
    size_t frames_ = 0;
    std::vector<double> intervals_, gpu_;
    std::vector<double> second_intervals_, second_gpu_;
    std::optional<Clock::time_point> second_start_;
};

}  // namespace viewer
