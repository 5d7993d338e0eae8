// app/viewer/frame_stats.cpp — the frame plot and the frame log.
#include "app/viewer/frame_stats.h"

#include <algorithm>
#include <cstdio>

#include "app/common/stats.h"

namespace viewer {

void FramePlot::push_cpu(double cpu_ms) {
    cpu_[size_t(head_)] = float(cpu_ms);
    gpu_[size_t(head_)] = float(latest_gpu_.value_or(0.0));
    head_ = (head_ + 1) % kSamples;
    count_ = std::min(count_ + 1, kSamples);
    latest_cpu_ = cpu_ms;
}

double FrameLog::presented(Clock::time_point now, bool continuous) {
    ++frames_;
    double interval = 0.0;
    if (last_ && continuous) {
        interval = std::chrono::duration<double, std::milli>(now - *last_).count();
        if (keep_run_) {
            intervals_.push_back(interval);
        }
        second_intervals_.push_back(interval);
    }
    last_ = now;
    return interval;
}

void FrameLog::gpu_time(double ms) {
    if (keep_run_) {
        gpu_.push_back(ms);
    }
    second_gpu_.push_back(ms);
}

std::string FrameLog::summary(const std::string& what) const {
    double total_ms = 0.0;
    for (double ms : intervals_) {
        total_ms += ms;
    }
    char gpu[32] = "n/a";
    if (!gpu_.empty()) {
        std::snprintf(gpu, sizeof(gpu), "%.2f", app::median(gpu_));
    }
    char line[256];
    std::snprintf(line, sizeof(line),
                  "vkshade: %zu frames (%s) | frame ms median %.2f, p95 %.2f (GPU median %s) | "
                  "%.1f frames/s",
                  frames_, what.c_str(), app::quantile(intervals_, 0.5),
                  app::quantile(intervals_, 0.95), gpu,
                  total_ms > 0.0 ? double(intervals_.size()) * 1000.0 / total_ms : 0.0);
    return line;
}

std::string FrameLog::second_line(Clock::time_point now, const std::string& what) {
    if (!second_start_) {
        second_start_ = now;
    }
    const double elapsed = std::chrono::duration<double>(now - *second_start_).count();
    if (elapsed < 1.0) {
        return {};
    }
    char line[256];
    std::snprintf(line, sizeof(line),
                  "vkshade: viewer %s: %zu frames in %.2f s, frame ms median %.2f, GPU median "
                  "%.2f",
                  what.c_str(), second_intervals_.size(), elapsed, app::median(second_intervals_),
                  app::median(second_gpu_));
    second_intervals_.clear();
    second_gpu_.clear();
    second_start_ = now;
    return line;
}

}  // namespace viewer
