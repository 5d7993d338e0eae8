// app/capture/video_writer.h — `--video FILE`: a capture's frames piped into ffmpeg as raw RGBA.
//
// ffmpeg (the program on PATH, Debian's `ffmpeg`) reads the frames from a pipe on its stdin — no
// image files in between — at --fps, and writes FILE through a temporary name that is renamed
// when it exits cleanly. The format follows the extension: .mp4 is H.264 in yuv420p (what every
// player opens; yuv420p needs even sides, so an odd width or height is padded with one black
// column or row), .webm is VP9 in yuv420p (padded the same way), .gif gets a palette generated
// from all its frames and mapped without dithering (each pixel becomes its nearest palette
// colour). ffmpeg's stderr goes to an anonymous in-memory file, so a failure can quote its last
// line. Writes to the pipe are bounded (a ffmpeg that stops reading is an error after 10 s), so
// is the wait for it to finish, SIGPIPE is ignored (a dead ffmpeg is a write error, EPIPE), and
// every write is checked.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "app/common/child_process.h"
#include "engine/core/error.h"

namespace app {

enum class VideoKind { kMp4, kWebm, kGif };

/// The kind `file`'s extension names (case-insensitive), or nullopt.
std::optional<VideoKind> video_kind(const std::filesystem::path& file);

/// Where `program` is on the PATH `path_env` lists (as a shell would find it), or nullopt.
std::optional<std::filesystem::path> find_on_path(const std::string& program, const char* path_env);

/// ffmpeg's arguments for frames of width × height at `fps` into `output` of `kind`.
std::vector<std::string> ffmpeg_arguments(VideoKind kind, uint32_t width, uint32_t height,
                                          double fps, const std::filesystem::path& output);

class VideoWriter {
  public:
    /// Finds ffmpeg on PATH: its absence is bad input (kInvalidInput naming --video and the
    /// program), checked before anything is written.
    static engine::Result<std::filesystem::path> find_ffmpeg(const std::filesystem::path& file);

    /// Refuses (kInvalidInput naming --video) a `file` that cannot be written: a folder, a folder
    /// above it that cannot be made, a folder that takes no new file (/proc). Checked before any
    /// frame is rendered, by making the folders and a temporary file; what it made is removed.
    static engine::Result<void> check_path(const std::filesystem::path& file);

    /// Makes `file`'s folder and starts `ffmpeg` writing `file` from frames of width × height at
    /// `fps`.
    static engine::Result<VideoWriter> start(const std::filesystem::path& ffmpeg,
                                             const std::filesystem::path& file, uint32_t width,
                                             uint32_t height, double fps);
    VideoWriter() = default;
    VideoWriter(VideoWriter&& other) noexcept;
    VideoWriter& operator=(VideoWriter&& other) noexcept;
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;
    /// Kills a ffmpeg not finished and removes its partial file.
    ~VideoWriter();

    /// Writes one frame (width × height × 4 bytes, rows top to bottom). Allocates nothing. An
    /// error (kIo) names --video and quotes ffmpeg's last line.
    engine::Result<void> write(std::span<const uint8_t> rgba);

    /// Closes the pipe, waits for ffmpeg (bounded by `limit`) and renames the file into place.
    /// After a failure the partial file is removed.
    engine::Result<void> finish(std::chrono::milliseconds limit);

    const std::filesystem::path& file() const { return file_; }
    uint64_t frames_written() const { return frames_; }

  private:
    std::unexpected<engine::Error> failure(const std::string& what);
    void close_fds();

    std::filesystem::path file_;
    std::filesystem::path temp_;
    ChildProcess child_;
    int pipe_fd_ = -1;  // the write end of ffmpeg's stdin
    int log_fd_ = -1;   // ffmpeg's stderr (a memfd)
    uint64_t frames_ = 0;
    bool finished_ = false;
};

}  // namespace app
