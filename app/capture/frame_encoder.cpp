// app/capture/frame_encoder.cpp — the fast PNG and PPM encoders and the encoder thread pool.
#include "app/capture/frame_encoder.h"

#include <zlib.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "engine/core/atomic_file.h"
#include "engine/image/png.h"

namespace app {

namespace {

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
    out.push_back(static_cast<uint8_t>(v >> 24));
    out.push_back(static_cast<uint8_t>(v >> 16));
    out.push_back(static_cast<uint8_t>(v >> 8));
    out.push_back(static_cast<uint8_t>(v));
}

/// Appends a PNG chunk: length, type, data, CRC over type + data.
void put_chunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t size) {
    put_u32(out, static_cast<uint32_t>(size));
    const size_t type_at = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + size);
    const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(size + 4));
    put_u32(out, static_cast<uint32_t>(crc));
}

/// The filtered scanlines: a filter byte (1, "sub") then RGB deltas to the pixel on the left.
/// Sub keeps a flat background a run of zeros, which deflate's RLE strategy compresses quickly.
std::vector<uint8_t> filtered_rows(const engine::ImageRgba8& image) {
    const size_t row_bytes = 1 + size_t{image.width} * 3;
    std::vector<uint8_t> rows(row_bytes * image.height);
    for (uint32_t y = 0; y < image.height; ++y) {
        uint8_t* dst = rows.data() + row_bytes * y;
        const uint8_t* src = image.bytes.data() + size_t{y} * image.width * 4;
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
    return rows;
}

}  // namespace

std::string frame_file_name(int frame, ImageFormat format) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04d.%s", frame,
                  format == ImageFormat::kPng ? "png" : "ppm");
    return name;
}

std::vector<uint8_t> encode_png_fast(const engine::ImageRgba8& image) {
    const std::vector<uint8_t> rows = filtered_rows(image);
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, 15, 8, Z_RLE) != Z_OK) {
        return {};
    }
    std::vector<uint8_t> idat(deflateBound(&z, static_cast<uLong>(rows.size())));
    z.next_in = const_cast<Bytef*>(rows.data());  // zlib's API is not const-correct
    z.avail_in = static_cast<uInt>(rows.size());
    z.next_out = idat.data();
    z.avail_out = static_cast<uInt>(idat.size());
    const int status = deflate(&z, Z_FINISH);
    idat.resize(z.total_out);
    deflateEnd(&z);
    if (status != Z_STREAM_END) {
        return {};
    }

    std::vector<uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    out.reserve(idat.size() + 64);
    std::vector<uint8_t> header;
    put_u32(header, image.width);
    put_u32(header, image.height);
    header.insert(header.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, adaptive, no interlace
    put_chunk(out, "IHDR", header.data(), header.size());
    put_chunk(out, "IDAT", idat.data(), idat.size());
    put_chunk(out, "IEND", nullptr, 0);
    return out;
}

std::vector<uint8_t> encode_ppm(const engine::ImageRgba8& image) {
    const std::string header =
        "P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
    std::vector<uint8_t> out(header.size() + size_t{image.width} * image.height * 3);
    std::memcpy(out.data(), header.data(), header.size());
    uint8_t* dst = out.data() + header.size();
    const size_t pixels = size_t{image.width} * image.height;
    for (size_t i = 0; i < pixels; ++i) {
        std::memcpy(dst + i * 3, image.bytes.data() + i * 4, 3);
    }
    return out;
}

std::vector<uint8_t> encode_frame(const engine::ImageRgba8& image, ImageFormat format) {
    return format == ImageFormat::kPng ? encode_png_fast(image) : encode_ppm(image);
}

EncoderPool::EncoderPool(unsigned threads, size_t max_queued, ImageFormat format)
    : format_(format), max_queued_(max_queued) {
    for (unsigned i = 0; i < threads; ++i) {
        workers_.emplace_back([this] { work(); });
    }
}

EncoderPool::~EncoderPool() {
    (void)finish();
}

engine::ImageRgba8 EncoderPool::take_image() {
    std::lock_guard lock(mutex_);
    if (spare_.empty()) {
        return {};
    }
    engine::ImageRgba8 image = std::move(spare_.back());
    spare_.pop_back();
    return image;
}

void EncoderPool::push(std::filesystem::path path, engine::ImageRgba8 image) {
    std::unique_lock lock(mutex_);
    space_.wait(lock, [&] { return queue_.size() < max_queued_; });
    queue_.push_back({std::move(path), std::move(image)});
    ready_.notify_one();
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

double EncoderPool::busy_s() const {
    std::lock_guard lock(mutex_);
    return busy_s_;
}

void EncoderPool::work() {
    using Clock = std::chrono::steady_clock;
    for (;;) {
        Job job;
        {
            std::unique_lock lock(mutex_);
            ready_.wait(lock, [&] { return done_ || !queue_.empty(); });
            if (queue_.empty()) {
                return;
            }
            job = std::move(queue_.front());
            queue_.pop_front();
            space_.notify_one();
        }
        const auto start = Clock::now();
        const std::vector<uint8_t> bytes = encode_frame(job.image, format_);
        engine::Result<void> written =
            bytes.empty() ? engine::fail(engine::Error::Kind::kIo,
                                         job.path.string() + ": image encoding failed")
                          : engine::write_file_atomic(job.path, bytes);
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        std::lock_guard lock(mutex_);
        busy_s_ += seconds;
        spare_.push_back(std::move(job.image));
        if (!written && !error_) {
            error_ = written.error();
        }
    }
}

}  // namespace app
