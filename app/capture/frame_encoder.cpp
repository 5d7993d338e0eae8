// app/capture/frame_encoder.cpp — the fast PNG and PPM encoders, streaming into a file or memory.
#include "app/capture/frame_encoder.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace app {

namespace {

constexpr size_t kChunkBytes = 64 * 1024;

/// Where encoded bytes go: a file written as they come, with the one patch a PNG needs (its IDAT
/// length, known only at the end).
class FileSink {
  public:
    explicit FileSink(int fd) : fd_(fd) {}
    bool write(const uint8_t* data, size_t size) {
        while (size > 0 && error_ == 0) {
            const ssize_t n = ::write(fd_, data, size);
            if (n < 0 && errno == EINTR) {
                continue;
            }
            if (n <= 0) {
                error_ = n < 0 ? errno : EIO;
                break;
            }
            data += n;
            size -= static_cast<size_t>(n);
        }
        return error_ == 0;
    }
    bool patch(size_t offset, const uint8_t* data, size_t size) {
        if (error_ == 0 &&
            ::pwrite(fd_, data, size, static_cast<off_t>(offset)) != static_cast<ssize_t>(size)) {
            error_ = errno != 0 ? errno : EIO;
        }
        return error_ == 0;
    }
    int error() const { return error_; }

  private:
    int fd_;
    int error_ = 0;
};

class MemorySink {
  public:
    explicit MemorySink(std::vector<uint8_t>& out) : out_(out), start_(out.size()) {}
    bool write(const uint8_t* data, size_t size) {
        out_.insert(out_.end(), data, data + size);
        return true;
    }
    bool patch(size_t offset, const uint8_t* data, size_t size) {
        std::memcpy(out_.data() + start_ + offset, data, size);
        return true;
    }

  private:
    std::vector<uint8_t>& out_;
    size_t start_;
};

void put_u32(uint8_t* out, uint32_t v) {
    out[0] = static_cast<uint8_t>(v >> 24);
    out[1] = static_cast<uint8_t>(v >> 16);
    out[2] = static_cast<uint8_t>(v >> 8);
    out[3] = static_cast<uint8_t>(v);
}

/// Signature and IHDR: 8-bit RGB, deflate, adaptive filtering, no interlace.
constexpr size_t kHeaderBytes = 8 + 25;
std::array<uint8_t, kHeaderBytes> png_header(uint32_t width, uint32_t height) {
    std::array<uint8_t, kHeaderBytes> h{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    put_u32(&h[8], 13);
    std::memcpy(&h[12], "IHDR", 4);
    put_u32(&h[16], width);
    put_u32(&h[20], height);
    const std::array<uint8_t, 5> rest{8, 2, 0, 0, 0};
    std::memcpy(&h[24], rest.data(), rest.size());
    put_u32(&h[29], static_cast<uint32_t>(crc32(0L, &h[12], 17)));
    return h;
}

}  // namespace

FrameWriter::FrameWriter(ImageFormat format) : format_(format) {
    if (format_ == ImageFormat::kPng) {
        chunk_.resize(kChunkBytes);
        z_ready_ = deflateInit2(&z_, 1, Z_DEFLATED, 15, 8, Z_RLE) == Z_OK;
    }
}

FrameWriter::~FrameWriter() {
    if (z_ready_) {
        deflateEnd(&z_);
    }
}

/// A filter byte (1, "sub") then RGB deltas to the pixel on the left. Sub keeps a flat background
/// a run of zeros, which deflate's RLE strategy compresses quickly.
void FrameWriter::filter_row(const PixelsRgba8& image, uint32_t y) {
    row_.resize(1 + size_t{image.width} * 3);  // no allocation after the first frame
    uint8_t* dst = row_.data();
    const uint8_t* src = image.data + size_t{y} * image.width * 4;
    dst[0] = 1;
    std::array<uint8_t, 3> left{};
    for (uint32_t x = 0; x < image.width; ++x) {
        for (size_t c = 0; c < 3; ++c) {
            const uint8_t v = src[size_t{x} * 4 + c];
            dst[1 + size_t{x} * 3 + c] = static_cast<uint8_t>(v - left[c]);
            left[c] = v;
        }
    }
}

template <typename Sink>
bool FrameWriter::deflate_chunk(int flush, Sink& sink, uint32_t& crc, uint64_t& total) {
    // zpipe's loop: with Z_NO_FLUSH deflate returns once the input is used up or the output is
    // full; with Z_FINISH it returns Z_STREAM_END when done.
    int status = Z_OK;
    do {
        z_.next_out = chunk_.data();
        z_.avail_out = static_cast<uInt>(chunk_.size());
        status = deflate(&z_, flush);
        if (status == Z_STREAM_ERROR) {
            return false;
        }
        const size_t n = chunk_.size() - z_.avail_out;
        crc = static_cast<uint32_t>(crc32(crc, chunk_.data(), static_cast<uInt>(n)));
        total += n;
        if (n > 0 && !sink.write(chunk_.data(), n)) {
            return false;
        }
    } while (z_.avail_out == 0);
    return flush != Z_FINISH || status == Z_STREAM_END;
}

template <typename Sink>
bool FrameWriter::encode_png(const PixelsRgba8& image, Sink& sink, const SourceDone& done) {
    if (!z_ready_ || deflateReset(&z_) != Z_OK) {
        return false;
    }
    const auto header = png_header(image.width, image.height);
    std::array<uint8_t, 8> idat_head{0, 0, 0, 0, 'I', 'D', 'A', 'T'};  // length patched below
    if (!sink.write(header.data(), header.size()) || !sink.write(idat_head.data(), 8)) {
        return false;
    }
    uint32_t crc = static_cast<uint32_t>(crc32(0L, idat_head.data() + 4, 4));
    uint64_t total = 0;
    for (uint32_t y = 0; y < image.height; ++y) {
        filter_row(image, y);
        z_.next_in = row_.data();
        z_.avail_in = static_cast<uInt>(row_.size());
        if (!deflate_chunk(y + 1 == image.height ? Z_FINISH : Z_NO_FLUSH, sink, crc, total)) {
            return false;
        }
    }
    done();  // every row is compressed: the source is no longer read
    std::array<uint8_t, 16> tail{0,   0,   0,   0,   0,    0,    0,    0,
                                 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    put_u32(tail.data(), crc);
    std::array<uint8_t, 4> length{};
    put_u32(length.data(), static_cast<uint32_t>(total));
    return sink.write(tail.data(), tail.size()) && sink.patch(kHeaderBytes, length.data(), 4);
}

template <typename Sink>
bool FrameWriter::encode_ppm(const PixelsRgba8& image, Sink& sink, const SourceDone& done) {
    // The whole frame is converted into the writer's own buffer first, so the source (a frame
    // slot the renderer waits for) is released before any I/O: a PPM's time is its write, which
    // can block for milliseconds while the kernel writes dirty pages back.
    char header[48];
    const int n =
        std::snprintf(header, sizeof(header), "P6\n%u %u\n255\n", image.width, image.height);
    const size_t header_bytes = static_cast<size_t>(n);
    const size_t row_bytes = size_t{image.width} * 3;
    ppm_.resize(header_bytes + row_bytes * image.height);  // no allocation after the first frame
    std::memcpy(ppm_.data(), header, header_bytes);
    for (uint32_t y = 0; y < image.height; ++y) {
        const uint8_t* src = image.data + size_t{y} * image.width * 4;
        uint8_t* dst = ppm_.data() + header_bytes + row_bytes * y;
        for (uint32_t x = 0; x < image.width; ++x) {
            dst[3 * x] = src[4 * x];
            dst[3 * x + 1] = src[4 * x + 1];
            dst[3 * x + 2] = src[4 * x + 2];
        }
    }
    done();
    return sink.write(ppm_.data(), ppm_.size());
}

bool FrameWriter::encode(const PixelsRgba8& image, std::vector<uint8_t>& out) {
    MemorySink sink(out);
    return format_ == ImageFormat::kPng ? encode_png(image, sink, {}) : encode_ppm(image, sink, {});
}

engine::Result<void> FrameWriter::write_file(const PixelsRgba8& image, const std::string& path,
                                             const SourceDone& done) {
    // Same folder as the target, so the rename never crosses a file system and stays atomic; the
    // pid keeps two processes writing the same file from sharing a temporary.
    char suffix[32];
    std::snprintf(suffix, sizeof(suffix), ".tmp-%d", static_cast<int>(::getpid()));
    temp_path_.assign(path).append(suffix);  // reuses the string's storage
    const int fd =
        ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) {
        return engine::fail(engine::Error::Kind::kIo, path + ": " + std::strerror(errno));
    }
    FileSink sink(fd);
    const bool encoded = format_ == ImageFormat::kPng ? encode_png(image, sink, done)
                                                      : encode_ppm(image, sink, done);
    int error_number = sink.error();
    // fdatasync before the rename, so a crash leaves no empty or partial file under a frame's name
    // (the folder is synced once, before the record that lists the frames is written).
    if (error_number == 0 && encoded && ::fdatasync(fd) != 0) {
        error_number = errno;
    }
    // close reports write errors that were delayed (a full disk on some file systems).
    if (::close(fd) != 0 && error_number == 0) {
        error_number = errno;
    }
    if (error_number == 0 && !encoded) {
        ::unlink(temp_path_.c_str());
        return engine::fail(engine::Error::Kind::kIo, path + ": image encoding failed");
    }
    if (error_number == 0 && ::rename(temp_path_.c_str(), path.c_str()) != 0) {
        error_number = errno;
    }
    if (error_number != 0) {
        ::unlink(temp_path_.c_str());
        return engine::fail(engine::Error::Kind::kIo, path + ": " + std::strerror(error_number));
    }
    return {};
}

std::vector<uint8_t> encode_png_fast(const engine::ImageRgba8& image) {
    std::vector<uint8_t> out;
    FrameWriter writer(ImageFormat::kPng);
    return writer.encode(pixels_of(image), out) ? out : std::vector<uint8_t>{};
}

std::vector<uint8_t> encode_ppm(const engine::ImageRgba8& image) {
    std::vector<uint8_t> out;
    FrameWriter writer(ImageFormat::kPpm);
    return writer.encode(pixels_of(image), out) ? out : std::vector<uint8_t>{};
}

}  // namespace app
