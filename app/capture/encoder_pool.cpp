// app/capture/encoder_pool.cpp — the encoder threads, their job ring and the slots they hold.
#include "app/capture/encoder_pool.h"

#include <algorithm>
#include <cassert>
#include <chrono>

#include "app/capture/frame_name.h"

namespace app {

EncoderPool::EncoderPool(unsigned threads, uint32_t slots, ImageFormat format,
                         const std::filesystem::path& dir, int name_digits)
    : format_(format),
      dir_(dir.string().ends_with('/') ? dir.string() : dir.string() + "/"),
      name_digits_(name_digits),
      ring_(std::max<uint32_t>(slots, 1)),
      held_(ring_.size(), 0) {
    for (unsigned i = 0; i < threads; ++i) {
        workers_.emplace_back([this] { work(); });
    }
}

EncoderPool::~EncoderPool() {
    (void)finish();
}

void EncoderPool::push(int frame, uint32_t slot, const PixelsRgba8& pixels) {
    std::lock_guard lock(mutex_);
    assert(slot < held_.size() && held_[slot] == 0 && "a slot is handed over once at a time");
    // Each queued job holds its own slot, so the ring (one entry per slot) is never full here.
    ring_[(head_ + count_) % ring_.size()] = {frame, slot, pixels};
    ++count_;
    held_[slot] = 1;
    ready_.notify_one();
}

void EncoderPool::wait_until_released(uint32_t slot) {
    std::unique_lock lock(mutex_);
    released_.wait(lock, [&] { return slot >= held_.size() || held_[slot] == 0; });
}

void EncoderPool::release(uint32_t slot) {
    std::lock_guard lock(mutex_);
    held_[slot] = 0;
    released_.notify_all();
}

engine::Result<void> EncoderPool::finish() {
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

bool EncoderPool::failed() const {
    std::lock_guard lock(mutex_);
    return error_.has_value();
}

std::optional<int> EncoderPool::first_failed_frame() const {
    std::lock_guard lock(mutex_);
    return first_failed_;
}

double EncoderPool::busy_s() const {
    std::lock_guard lock(mutex_);
    return busy_s_;
}

void EncoderPool::work() {
    using Clock = std::chrono::steady_clock;
    FrameWriter writer(format_);
    std::string name;
    std::string path;
    for (;;) {
        Job job;
        {
            std::unique_lock lock(mutex_);
            ready_.wait(lock, [&] { return done_ || count_ > 0; });
            if (count_ == 0) {
                return;
            }
            job = ring_[head_];
            head_ = (head_ + 1) % ring_.size();
            --count_;
        }
        const auto start = Clock::now();
        format_frame_name(name, job.frame, name_digits_, format_);
        path.assign(dir_).append(name);  // reuses the strings' storage
        // The slot goes back as soon as the writer no longer reads it (before a PPM's write).
        Release release{this, job.slot, false};
        engine::Result<void> written =
            writer.write_file(job.pixels, path, {&Release::call, &release});
        Release::call(&release);  // if the writer failed before it let go of the slot
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        std::lock_guard lock(mutex_);
        busy_s_ += seconds;
        if (!written) {
            if (!error_) {
                error_ = written.error();
            }
            first_failed_ = std::min(first_failed_.value_or(job.frame), job.frame);
        }
    }
}

}  // namespace app
