// app/capture/frame_log.h — a capture's per-frame timings, with memory that does not grow with the
// number of frames.
//
// Each frame's record (its time t, the frame interval, the GPU time, the submit-to-fence latency)
// goes into capture.json's "frames" array while the capture asks for at most
// FrameLogSettings::frames_in_json frames (10,000): their storage is reserved up front, so adding
// a record never allocates. Longer captures stream the records, one JSON object a line, to
// <out>/frames.jsonl (capture.json names it in "frames_file"), through a fixed 64 KiB buffer, so
// memory stays flat over millions of frames. The summary's medians and 95th percentiles come from
// a uniform sample of at most `sample_size` frames per figure (reservoir sampling, seeded: the
// same capture samples the same frames); up to that many frames they are exact.
#pragma once

#include <sys/types.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/capture/capture_resume.h"
#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

/// One frame of a capture, as capture.json and frames.jsonl record it.
struct FrameRecord {
    int frame = 0;
    double t = 0.0;           ///< the animation time the frame was rendered at (frame / fps)
    double frame_ms = 0.0;    ///< wall time since the previous frame was handed to the encoders
    double latency_ms = 0.0;  ///< vkQueueSubmit until the host saw the frame's fence
    std::optional<double> gpu_ms;   ///< timestamps around the render pass (clear and draws)
    std::optional<double> copy_ms;  ///< timestamps around the read-back copy
};

struct FrameLogSettings {
    long long frames_in_json = 10000;  ///< longer captures stream to frames.jsonl
    size_t sample_size = 10000;        ///< the most values a summary statistic is computed from
};

/// A uniform sample of at most `capacity` values of a stream (Algorithm R), with storage reserved
/// up front: add() never allocates.
class Reservoir {
  public:
    explicit Reservoir(size_t capacity, uint64_t seed);
    void add(double value);
    /// The sample's p-quantile (app/common/stats.h's definition); 0 when empty.
    double quantile(double p) const;
    uint64_t seen() const { return seen_; }
    size_t size() const { return values_.size(); }

  private:
    size_t capacity_;
    uint64_t seen_ = 0;
    uint64_t state_;
    std::vector<float> values_;  // float: 10,000 of them per figure are 40 KB, not 80
};

class FrameLog {
  public:
    /// For a capture of `options.frames` frames that starts at `resume.first_frame`. Streams when
    /// the capture is long or the one it resumes streamed; the earlier records kept are those
    /// of frames before the first one rendered now (frames.jsonl is rewritten with only those).
    static engine::Result<FrameLog> open(const Options& options, const ResumePoint& resume,
                                         int name_digits, const FrameLogSettings& settings = {});
    FrameLog(FrameLog&&) noexcept;
    FrameLog& operator=(FrameLog&&) = delete;
    ~FrameLog();

    /// Records a frame: no allocation (reserved storage, or the stream's fixed buffer).
    void add(const FrameRecord& record);
    /// Writes what is buffered to frames.jsonl; the first write error, naming the file.
    engine::Result<void> flush();
    /// Whether writing frames.jsonl failed (a full disk): the capture stops.
    bool failed() const { return error_.has_value(); }
    /// Forgets the records of frame `end` and later: frames handed to the encoders that were
    /// never written (a full disk stopped the capture), so that the record lists only frames on
    /// disk. A stream is cut back to its first such line. The error names frames.jsonl.
    engine::Result<void> drop_from(int end);

    /// Whether the records stream to capture_stream_path (app/capture/shard.h): frames.jsonl, or
    /// a shard's shard-I-of-N.frames.jsonl.
    bool streaming() const { return fd_ >= 0; }
    /// Writes the elements of capture.json's "frames" (the earlier records and this run's, not
    /// when streaming), one a line, straight into `out`: no DOM of 10,000 records at the end.
    bool write_frames_json(std::FILE* out) const;
    /// capture.json's "summary" figures of this run: medians and p95 of each timing.
    nlohmann::json summary_json() const;
    /// This run's frame-interval, GPU and latency medians and the frame-interval p95.
    double frame_ms_quantile(double p) const { return frame_ms_.quantile(p); }
    std::optional<double> gpu_ms_median() const;
    double latency_ms_median() const { return latency_ms_.quantile(0.5); }

  private:
    FrameLog(const Options& options, int name_digits, const FrameLogSettings& settings);
    engine::Result<void> open_stream(const std::filesystem::path& path, const ResumePoint& resume);
    void append_line(const FrameRecord& record);
    /// One record as a JSON object, into `out` (at most `size` bytes with its NUL), the
    /// milliseconds with `digits` significant digits; its length.
    size_t format_record(const FrameRecord& record, int digits, char* out, size_t size) const;

    ImageFormat format_;
    int name_digits_;
    FrameLogSettings settings_;
    nlohmann::json earlier_;  // in-JSON mode: the resumed capture's records
    /// A record as kept for capture.json: 24 bytes, not FrameRecord's 64 (10,000 are 240 KB).
    struct Kept {
        double t = 0.0;
        int32_t frame = 0;
        float frame_ms = 0.0f;
        float latency_ms = 0.0f;
        float gpu_ms = 0.0f;  // NaN: no GPU time
    };
    std::vector<Kept> records_;  // in-JSON mode: this run's, reserved
    int fd_ = -1;                // streaming: frames.jsonl, opened for appending
    std::string stream_path_;
    std::vector<char> buffer_;  // streaming: lines waiting for write()
    size_t buffered_ = 0;
    off_t written_ = 0;  // streaming: the bytes in the stream, whole lines
    /// Streaming: where the latest lines start, for drop_from (frames in flight are far fewer).
    struct LineStart {
        int32_t frame = 0;
        off_t offset = 0;
    };
    std::array<LineStart, 64> line_starts_{};
    size_t lines_ = 0;
    std::optional<engine::Error> error_;
    Reservoir frame_ms_;
    Reservoir latency_ms_;
    Reservoir gpu_ms_;
    Reservoir copy_ms_;
};

}  // namespace app
