// app/capture/frame_encoder.h — encoding captured frames (fast PNG or PPM) on worker threads.
//
// The capture's encoders: a fixed set of threads fed through a bounded queue, so rendering,
// read-back and encoding overlap and memory stays flat however long the capture is. Images are
// recycled: the pool hands back finished images so a steady capture allocates no pixel storage.
// The PNG setting is chosen for speed: opaque RGB, the "sub" filter on every row and zlib level 1,
// several times faster than a general-purpose encoder at a size within a few tens of percent.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "app/cli/options.h"
#include "engine/core/error.h"
#include "engine/image/image.h"

namespace app {

/// The file name of frame `frame` in `format`: "frame_0007.png".
std::string frame_file_name(int frame, ImageFormat format);

/// Encodes an opaque RGBA8 image (alpha is dropped) as PNG with the fast setting above.
std::vector<uint8_t> encode_png_fast(const engine::ImageRgba8& image);
/// Binary PPM (P6), RGB.
std::vector<uint8_t> encode_ppm(const engine::ImageRgba8& image);
/// The encoding `format` names.
std::vector<uint8_t> encode_frame(const engine::ImageRgba8& image, ImageFormat format);

/// Worker threads that encode and write images; push() blocks while the queue is full.
class EncoderPool {
  public:
    EncoderPool(unsigned threads, size_t max_queued, ImageFormat format);
    ~EncoderPool();
    EncoderPool(const EncoderPool&) = delete;
    EncoderPool& operator=(const EncoderPool&) = delete;

    /// An image to fill for the next push(): a recycled one when available (no allocation).
    engine::ImageRgba8 take_image();
    /// Queues `image` for encoding to `path` (atomically written); its storage is recycled after.
    void push(std::filesystem::path path, engine::ImageRgba8 image);

    /// Waits for every queued image and stops the threads; returns the first error.
    engine::Result<void> finish();

    /// Whether an image could not be written (a full disk): the capture stops submitting frames.
    bool failed() const;

    /// Seconds the workers spent encoding and writing, summed over threads.
    double busy_s() const;
    unsigned threads() const { return static_cast<unsigned>(workers_.size()); }

  private:
    struct Job {
        std::filesystem::path path;
        engine::ImageRgba8 image;
    };
    void work();

    ImageFormat format_;
    size_t max_queued_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::condition_variable space_;
    std::deque<Job> queue_;
    std::vector<engine::ImageRgba8> spare_;
    bool done_ = false;
    double busy_s_ = 0.0;
    std::optional<engine::Error> error_;
    std::vector<std::thread> workers_;
};

}  // namespace app
