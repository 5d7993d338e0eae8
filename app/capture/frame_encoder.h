// app/capture/frame_encoder.h — encoding a captured frame (fast PNG or PPM) straight into its file.
//
// A FrameWriter belongs to one encoder thread and keeps everything an image needs — the zlib
// stream, one filtered scanline, a 64 KiB output chunk (PNG) or the whole file (PPM), the path
// strings — from frame to frame, so a steady capture allocates nothing per frame (no malloc, no
// mmap/munmap of megabyte buffers, no page faults). A PNG streams into its file as it is
// compressed (its single IDAT chunk gets its length written last, with pwrite); a PPM, which
// costs little but its write, is converted first so its source is released before the I/O.
// The PNG setting is chosen for speed: opaque RGB, the "sub" filter on every row and zlib level 1
// with the RLE strategy, several times faster than a general-purpose encoder at a size within a
// few tens of percent.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "engine/core/error.h"
#include "engine/image/image.h"

namespace app {

/// Tightly packed RGBA8 pixels that someone else owns (a mapped read-back buffer, an image).
struct PixelsRgba8 {
    const uint8_t* data = nullptr;
    uint32_t width = 0;
    uint32_t height = 0;
};
inline PixelsRgba8 pixels_of(const engine::ImageRgba8& image) {
    return {image.bytes.data(), image.width, image.height};
}

/// Called once the source pixels are no longer needed, before the file is finished (the
/// encoder pool releases the frame slot then). Empty: nothing to call.
struct SourceDone {
    void (*call)(void*) = nullptr;
    void* context = nullptr;
    void operator()() const {
        if (call != nullptr) {
            call(context);
        }
    }
};

class FrameWriter {
  public:
    explicit FrameWriter(ImageFormat format);
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    /// Encodes `image` into `path` through "<path>.tmp-<pid>" (not through a link put there),
    /// fsync and a rename, so a reader never sees a half-written frame, nor a crash leaves one;
    /// `done` runs as soon as `image` is no longer read (a PNG once compressed, a PPM once
    /// converted, before its write). Errors name the file
    /// ("DIR/frame_0003.png: File too large").
    engine::Result<void> write_file(const PixelsRgba8& image, const std::string& path,
                                    const SourceDone& done = {});

    /// The same bytes in memory, appended to `out` (tests, the bench's encode-only figure).
    bool encode(const PixelsRgba8& image, std::vector<uint8_t>& out);

  private:
    template <typename Sink>
    bool encode_png(const PixelsRgba8& image, Sink& sink, const SourceDone& done);
    template <typename Sink>
    bool encode_ppm(const PixelsRgba8& image, Sink& sink, const SourceDone& done);
    template <typename Sink>
    bool deflate_chunk(int flush, Sink& sink, uint32_t& crc, uint64_t& total);
    void filter_row(const PixelsRgba8& image, uint32_t y);

    ImageFormat format_;
    z_stream z_{};
    bool z_ready_ = false;
    std::vector<uint8_t> row_;    // one filtered PNG scanline
    std::vector<uint8_t> chunk_;  // PNG: compressed output on its way to the file
    std::vector<uint8_t> ppm_;    // PPM: the whole file, so the source is released before I/O
    std::string temp_path_;
};

/// Encodes an opaque RGBA8 image (alpha is dropped) as PNG with the fast setting above.
std::vector<uint8_t> encode_png_fast(const engine::ImageRgba8& image);
/// Binary PPM (P6), RGB.
std::vector<uint8_t> encode_ppm(const engine::ImageRgba8& image);

}  // namespace app
