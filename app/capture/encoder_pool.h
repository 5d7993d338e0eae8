// app/capture/encoder_pool.h — the capture's encoder threads.
//
// A fixed set of threads, each with its own FrameWriter, encodes frames straight from the
// renderer's mapped read-back buffers: a frame slot is held from the moment its frame is handed
// over until the writer no longer reads it (a PNG compressed, a PPM converted), and the capture
// waits for a slot to be released before it submits a new frame into it. No pixel is copied on the
// host and no image storage exists besides the slots, so memory is flat and small however long the
// capture is (one read-back buffer per frame slot; the capture uses encoder threads + 1 slots, so
// every thread can encode while the next frame renders).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/capture/frame_encoder.h"
#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

/// Worker threads that encode frames into <dir>/frame_<k>.<ext>.
class EncoderPool {
  public:
    /// `slots`: how many frame slots (read-back buffers) frames can be handed over from.
    EncoderPool(unsigned threads, uint32_t slots, ImageFormat format,
                const std::filesystem::path& dir, int name_digits);
    ~EncoderPool();
    EncoderPool(const EncoderPool&) = delete;
    EncoderPool& operator=(const EncoderPool&) = delete;

    /// Queues frame `frame`, whose pixels `pixels` stay valid in slot `slot` until the pool
    /// releases it.
    void push(int frame, uint32_t slot, const PixelsRgba8& pixels);
    /// Blocks until slot `slot` holds no frame waiting for or being encoded.
    void wait_until_released(uint32_t slot);

    /// Waits for every queued frame and stops the threads; returns the first error.
    engine::Result<void> finish();

    /// Whether an image could not be written (a full disk): the capture stops submitting frames.
    bool failed() const;
    /// The lowest frame that could not be written: the frames before it are all on disk.
    std::optional<int> first_failed_frame() const;

    /// Seconds the workers spent encoding and writing, summed over threads.
    double busy_s() const;
    unsigned threads() const { return static_cast<unsigned>(workers_.size()); }

  private:
    struct Job {
        int frame = 0;
        uint32_t slot = 0;
        PixelsRgba8 pixels;
    };
    void work();
    void release(uint32_t slot);
    /// What a writer calls back through SourceDone when it no longer reads a slot. It releases
    /// the slot once: by then the capture may have handed the slot's next frame over, whose hold
    /// a second release would end too early.
    struct Release {
        EncoderPool* pool;
        uint32_t slot;
        bool released = false;
        static void call(void* self) {
            auto* r = static_cast<Release*>(self);
            if (!r->released) {
                r->released = true;
                r->pool->release(r->slot);
            }
        }
    };

    ImageFormat format_;
    std::string dir_;  // with a trailing '/'
    int name_digits_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::condition_variable released_;
    std::vector<Job> ring_;  // one entry per slot: head_ is the oldest of count_ queued jobs
    size_t head_ = 0;
    size_t count_ = 0;
    std::vector<uint8_t> held_;  // per slot: 1 while its frame waits or is encoded
    bool done_ = false;
    double busy_s_ = 0.0;
    std::optional<engine::Error> error_;
    std::optional<int> first_failed_;
    std::vector<std::thread> workers_;
};

}  // namespace app
