// app/capture/frame_log.cpp — per-frame records in memory or streamed to frames.jsonl, and the
// sampled summary statistics (app/capture/frame_log.h).
#include "app/capture/frame_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <utility>

#include "app/capture/frame_name.h"
#include "app/capture/shard.h"
#include "app/common/json_text.h"
#include "app/common/stats.h"

namespace app {

namespace fs = std::filesystem;

namespace {

constexpr size_t kStreamBuffer = 64 * 1024;
constexpr size_t kLineMax = 320;  // one record: five numbers and a file name

uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

std::unexpected<engine::Error> io_fail(const std::string& path, int error_number) {
    return engine::fail(engine::Error::Kind::kIo, path + ": " + std::strerror(error_number));
}

bool is_earlier(const nlohmann::json& record, int first) {
    if (!record.is_object() || !record.contains("frame") || !record["frame"].is_number_integer()) {
        return false;
    }
    const auto frame = record["frame"].get<int64_t>();
    return frame >= 0 && frame < first;
}

/// Writes the earlier records a resumed streaming capture keeps into `out`, one a line (--resume
/// gathered them from the old capture.json and frames.jsonl, app/capture/capture_resume.h).
void copy_earlier_lines(const ResumePoint& resume, std::ostream& out) {
    for (const nlohmann::json& record : resume.earlier_frames) {
        if (is_earlier(record, resume.first_frame)) {
            out << json_text(record) << '\n';
        }
    }
}

}  // namespace

Reservoir::Reservoir(size_t capacity, uint64_t seed) : capacity_(capacity), state_(seed) {
    values_.reserve(capacity_);
}

void Reservoir::add(double value) {
    ++seen_;
    if (values_.size() < capacity_) {
        values_.push_back(static_cast<float>(value));
        return;
    }
    // Algorithm R: the n-th value replaces a random sample entry with probability capacity / n.
    const uint64_t slot = splitmix64(state_) % seen_;
    if (slot < capacity_) {
        values_[slot] = static_cast<float>(value);
    }
}

double Reservoir::quantile(double p) const {
    std::vector<double> sorted(values_.begin(), values_.end());
    std::sort(sorted.begin(), sorted.end());
    return quantile_of_sorted(sorted, p);
}

FrameLog::FrameLog(const Options& options, int name_digits, const FrameLogSettings& settings)
    : format_(options.format),
      name_digits_(name_digits),
      settings_(settings),
      earlier_(nlohmann::json::array()),
      frame_ms_(settings.sample_size, 1),
      latency_ms_(settings.sample_size, 2),
      gpu_ms_(settings.sample_size, 3),
      copy_ms_(settings.sample_size, 4) {}

FrameLog::FrameLog(FrameLog&& other) noexcept
    : format_(other.format_),
      name_digits_(other.name_digits_),
      settings_(other.settings_),
      earlier_(std::move(other.earlier_)),
      records_(std::move(other.records_)),
      fd_(std::exchange(other.fd_, -1)),
      stream_path_(std::move(other.stream_path_)),
      buffer_(std::move(other.buffer_)),
      buffered_(std::exchange(other.buffered_, 0)),
      written_(other.written_),
      line_starts_(other.line_starts_),
      lines_(other.lines_),
      error_(std::move(other.error_)),
      frame_ms_(std::move(other.frame_ms_)),
      latency_ms_(std::move(other.latency_ms_)),
      gpu_ms_(std::move(other.gpu_ms_)),
      copy_ms_(std::move(other.copy_ms_)) {}

FrameLog::~FrameLog() {
    if (fd_ >= 0) {
        (void)flush();
        ::close(fd_);
    }
}

engine::Result<FrameLog> FrameLog::open(const Options& options, const ResumePoint& resume,
                                        int name_digits, const FrameLogSettings& settings) {
    const Block block = capture_frames(options);  // [0, frames), or a --shard's block
    const long long to_render =
        std::max(0LL, static_cast<long long>(block.end) - resume.first_frame);
    // The samples hold at most the frames this run renders.
    FrameLogSettings sized = settings;
    sized.sample_size = static_cast<size_t>(
        std::min<long long>(to_render, static_cast<long long>(settings.sample_size)));
    FrameLog log(options, name_digits, sized);
    if (block.size() > settings.frames_in_json || resume.earlier_streamed) {
        if (auto opened = log.open_stream(capture_stream_path(options), resume); !opened) {
            return std::unexpected(opened.error());
        }
        return log;
    }
    for (const nlohmann::json& record : resume.earlier_frames) {
        if (is_earlier(record, resume.first_frame)) {
            log.earlier_.push_back(record);
        }
    }
    log.records_.reserve(static_cast<size_t>(to_render));  // <= frames_in_json records
    return log;
}

engine::Result<void> FrameLog::open_stream(const fs::path& path, const ResumePoint& resume) {
    stream_path_ = path.string();
    // The kept records go through a temporary and a rename, like every file a capture writes.
    const std::string temp = stream_path_ + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        copy_earlier_lines(resume, out);
        out.flush();
        if (!out) {
            std::remove(temp.c_str());
            return io_fail(stream_path_, errno != 0 ? errno : EIO);
        }
    }
    if (std::rename(temp.c_str(), stream_path_.c_str()) != 0) {
        const int error_number = errno;
        std::remove(temp.c_str());
        return io_fail(stream_path_, error_number);
    }
    fd_ = ::open(stream_path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) {
        return io_fail(stream_path_, errno);
    }
    written_ = ::lseek(fd_, 0, SEEK_END);
    buffer_.resize(kStreamBuffer);
    return {};
}

void FrameLog::add(const FrameRecord& record) {
    frame_ms_.add(record.frame_ms);
    latency_ms_.add(record.latency_ms);
    if (record.gpu_ms) {
        gpu_ms_.add(*record.gpu_ms);
    }
    if (record.copy_ms) {
        copy_ms_.add(*record.copy_ms);
    }
    if (streaming()) {
        append_line(record);
    } else if (records_.size() < records_.capacity()) {
        records_.push_back({record.t, record.frame, static_cast<float>(record.frame_ms),
                            static_cast<float>(record.latency_ms),
                            record.gpu_ms ? static_cast<float>(*record.gpu_ms) : std::nanf("")});
    }
}

size_t FrameLog::format_record(const FrameRecord& record, int digits, char* out,
                               size_t size) const {
    char file[64] = "null";
    if (format_ != ImageFormat::kNone) {
        char name[48];
        std::snprintf(name, sizeof(name), "frame_%0*d.%s", name_digits_, record.frame,
                      format_extension(format_));
        std::snprintf(file, sizeof(file), "\"%s\"", name);
    }
    char gpu[32] = "null";
    if (record.gpu_ms) {
        std::snprintf(gpu, sizeof(gpu), "%.*g", digits, *record.gpu_ms);
    }
    const int n = std::snprintf(out, size,
                                "{\"frame\":%d,\"file\":%s,\"t\":%.17g,\"frame_ms\":%.*g,"
                                "\"gpu_ms\":%s,\"latency_ms\":%.*g}",
                                record.frame, file, record.t, digits, record.frame_ms, gpu, digits,
                                record.latency_ms);
    return static_cast<size_t>(std::clamp(n, 0, static_cast<int>(size) - 1));
}

void FrameLog::append_line(const FrameRecord& record) {
    if (buffered_ + kLineMax > buffer_.size()) {
        (void)flush();
    }
    line_starts_[lines_++ % line_starts_.size()] = {record.frame,
                                                    written_ + static_cast<off_t>(buffered_)};
    buffered_ += format_record(record, 9, buffer_.data() + buffered_, kLineMax - 1);
    buffer_[buffered_++] = '\n';
}

engine::Result<void> FrameLog::drop_from(int end) {
    while (!records_.empty() && records_.back().frame >= end) {
        records_.pop_back();  // added in frame order: the dropped ones are last
    }
    if (!streaming()) {
        return {};
    }
    const auto flushed = flush();  // a failed flush has cut the stream back to a whole line
    std::optional<off_t> cut;
    for (size_t i = 0; i < std::min(lines_, line_starts_.size()); ++i) {
        if (line_starts_[i].frame >= end && (!cut || line_starts_[i].offset < *cut)) {
            cut = line_starts_[i].offset;
        }
    }
    if (cut && *cut < written_) {
        if (::ftruncate(fd_, *cut) != 0) {
            return io_fail(stream_path_, errno);
        }
        written_ = *cut;
    }
    return flushed;
}

engine::Result<void> FrameLog::flush() {
    size_t done = 0;
    while (fd_ >= 0 && !error_ && done < buffered_) {
        const ssize_t n = ::write(fd_, buffer_.data() + done, buffered_ - done);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            error_ = io_fail(stream_path_, n < 0 ? errno : EIO).error();
            break;
        }
        done += static_cast<size_t>(n);
    }
    if (error_ && fd_ >= 0) {
        // A full disk wrote part of the buffer: the stream keeps its whole lines only.
        const char* data = buffer_.data();
        size_t whole = done;
        while (whole > 0 && data[whole - 1] != '\n') {
            --whole;
        }
        if (whole < done && ::ftruncate(fd_, written_ + static_cast<off_t>(whole)) == 0) {
            done = whole;
        }
    }
    written_ += static_cast<off_t>(done);
    buffered_ = 0;
    if (error_) {
        return std::unexpected(*error_);
    }
    return {};
}

bool FrameLog::write_frames_json(std::FILE* out) const {
    // One record a line, written as it is formatted: 10,000 records never become a DOM.
    bool first = true;
    bool ok = true;
    auto separator = [&] {
        ok = ok && std::fputs(first ? "\n    " : ",\n    ", out) >= 0;
        first = false;
    };
    for (const nlohmann::json& record : earlier_) {
        separator();
        const std::string text =
            record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        ok = ok && std::fputs(text.c_str(), out) >= 0;
    }
    char line[kLineMax];
    for (const Kept& k : records_) {
        separator();
        FrameRecord r{k.frame, k.t, k.frame_ms, k.latency_ms, std::nullopt, std::nullopt};
        if (!std::isnan(k.gpu_ms)) {
            r.gpu_ms = k.gpu_ms;
        }
        // Kept as float: 7 significant digits are what it holds.
        const size_t n = format_record(r, 7, line, sizeof(line));
        ok = ok && std::fwrite(line, 1, n, out) == n;
    }
    return ok && std::fputs(first ? "" : "\n  ", out) >= 0;
}

std::optional<double> FrameLog::gpu_ms_median() const {
    if (gpu_ms_.size() == 0) {
        return std::nullopt;
    }
    return gpu_ms_.quantile(0.5);
}

nlohmann::json FrameLog::summary_json() const {
    nlohmann::json s = {{"frame_ms_median", frame_ms_.quantile(0.5)},
                        {"frame_ms_p95", frame_ms_.quantile(0.95)},
                        {"latency_ms_median", latency_ms_.quantile(0.5)},
                        {"latency_ms_p95", latency_ms_.quantile(0.95)},
                        // Exact up to sample_size frames; a uniform sample of them beyond.
                        {"statistics_frames", frame_ms_.size()}};
    if (gpu_ms_.size() > 0) {
        s["gpu_ms_median"] = gpu_ms_.quantile(0.5);
        s["gpu_ms_p95"] = gpu_ms_.quantile(0.95);
    }
    if (copy_ms_.size() > 0) {
        s["copy_ms_median"] = copy_ms_.quantile(0.5);
    }
    return s;
}

}  // namespace app
