// app/capture/video_writer.cpp — ffmpeg started on a pipe, frames written with bounded waits, its
// last stderr line quoted on failure (app/capture/video_writer.h).
#include "app/capture/video_writer.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <utility>

#include "app/common/json_text.h"
#include "app/common/text.h"

namespace app {

namespace fs = std::filesystem;

namespace {

// A ffmpeg that takes no bytes for this long has stopped: the capture ends instead of hanging.
// ffmpeg reads ahead of its encoder (x264's look-ahead, a gif's palette buffers every frame), so
// a working one empties the pipe far sooner; failure() then gives it 5 s more to say why.
constexpr int kWriteStallMs = 10 * 1000;

std::string video_flag(const fs::path& file) {
    return "--video " + utf8_or_escaped(file.string());
}

std::string number_text(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
    return std::string(text, end);
}

/// The last non-empty line of what ffmpeg wrote to `fd` (at most its last 64 KiB).
std::string last_line(int fd) {
    struct stat st {};
    if (fd < 0 || fstat(fd, &st) != 0 || st.st_size <= 0) {
        return "";
    }
    const off_t size = std::min<off_t>(st.st_size, 64 * 1024);
    std::string text(static_cast<size_t>(size), '\0');
    const ssize_t n = pread(fd, text.data(), text.size(), st.st_size - size);
    text.resize(n > 0 ? static_cast<size_t>(n) : 0);
    std::replace(text.begin(), text.end(), '\r', '\n');
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) {
        text.pop_back();
    }
    const size_t start = text.rfind('\n');
    return one_line(utf8_or_escaped(start == std::string::npos ? text : text.substr(start + 1)));
}

}  // namespace

std::optional<VideoKind> video_kind(const fs::path& file) {
    const std::string ext = lower(file.extension().string());
    if (ext == ".mp4") {
        return VideoKind::kMp4;
    }
    if (ext == ".webm") {
        return VideoKind::kWebm;
    }
    if (ext == ".gif") {
        return VideoKind::kGif;
    }
    return std::nullopt;
}

std::optional<fs::path> find_on_path(const std::string& program, const char* path_env) {
    const std::string path = path_env != nullptr ? path_env : "/usr/bin:/bin";
    for (const std::string_view dir : split(path, ':')) {
        const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / program;
        struct stat st {};
        if (stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
            access(candidate.c_str(), X_OK) == 0) {
            return candidate;
        }
    }
    return std::nullopt;
}

std::vector<std::string> ffmpeg_arguments(VideoKind kind, uint32_t width, uint32_t height,
                                          double fps, const fs::path& output) {
    std::vector<std::string> args{
        "-hide_banner", "-loglevel",      "error",
        "-f",           "rawvideo",       "-pix_fmt",
        "rgba",         "-video_size",    std::to_string(width) + "x" + std::to_string(height),
        "-framerate",   number_text(fps), "-i",
        "pipe:0"};
    // yuv420p halves the chroma resolution: both sides must be even.
    const bool odd = width % 2 != 0 || height % 2 != 0;
    const std::vector<std::string> pad = {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"};
    switch (kind) {
        case VideoKind::kMp4:
            if (odd) {
                args.insert(args.end(), pad.begin(), pad.end());
            }
            args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18",
                                     "-movflags", "+faststart", "-f", "mp4"});
            break;
        case VideoKind::kWebm:
            if (odd) {
                args.insert(args.end(), pad.begin(), pad.end());
            }
            args.insert(args.end(),
                        {"-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-crf", "31", "-b:v", "0",
                         "-deadline", "realtime", "-cpu-used", "8", "-row-mt", "1", "-f", "webm"});
            break;
        case VideoKind::kGif:
            // One palette from every frame, each pixel mapped to its nearest palette colour.
            args.insert(args.end(),
                        {"-filter_complex",
                         "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse="
                         "dither=none",
                         "-f", "gif"});
            break;
    }
    args.insert(args.end(), {"-y", output.string()});
    return args;
}

engine::Result<fs::path> VideoWriter::find_ffmpeg(const fs::path& file) {
    auto ffmpeg = find_on_path("ffmpeg", std::getenv("PATH"));
    if (!ffmpeg) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            video_flag(file) +
                                ": the program ffmpeg was not found on PATH (Debian: apt-get "
                                "install ffmpeg)");
    }
    return *ffmpeg;
}

engine::Result<void> VideoWriter::check_path(const fs::path& file) {
    const auto refuse = [&](const std::string& why) {
        return engine::invalid_input(video_flag(file) + ": " + why);
    };
    std::error_code ec;
    if (fs::is_directory(file, ec)) {
        return refuse("is a folder, not a file");
    }
    const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    fs::path existing = folder;  // the nearest folder that is there: what is made below it goes
    while (!existing.empty() && !fs::exists(existing, ec)) {
        existing = existing.parent_path();
    }
    fs::create_directories(folder, ec);
    if (ec || !fs::is_directory(folder)) {
        return refuse("cannot create the folder " + utf8_or_escaped(folder.string()) + " (" +
                      (ec ? ec.message() : std::string("not a folder")) + ")");
    }
    const std::string probe = file.string() + ".tmp-" + std::to_string(::getpid());
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    const int why = fd < 0 ? errno : 0;
    if (fd >= 0) {
        ::close(fd);
        ::unlink(probe.c_str());
    }
    for (fs::path made = folder; !made.empty() && made != existing; made = made.parent_path()) {
        fs::remove(made, ec);  // only the empty folders made above
    }
    if (why != 0 && why != EEXIST) {
        return refuse(std::string("cannot write a file there (") + std::strerror(why) + ")");
    }
    return {};
}

engine::Result<VideoWriter> VideoWriter::start(const fs::path& ffmpeg, const fs::path& file,
                                               uint32_t width, uint32_t height, double fps) {
    const auto kind = video_kind(file);
    if (!kind) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            video_flag(file) + ": must end in .mp4, .webm or .gif");
    }
    // Like --out, the video's folder is made (it is often --out itself).
    if (const fs::path folder = file.parent_path(); !folder.empty()) {
        std::error_code ec;
        fs::create_directories(folder, ec);
        if (ec || !fs::is_directory(folder)) {
            return engine::fail(engine::Error::Kind::kIo,
                                video_flag(file) + ": cannot create the folder " +
                                    utf8_or_escaped(folder.string()) + " (" +
                                    (ec ? ec.message() : std::string("not a folder")) + ")");
        }
    }
    // A dead ffmpeg must be a write error (EPIPE) the capture reports, not a signal that kills it.
    std::signal(SIGPIPE, SIG_IGN);
    VideoWriter v;
    v.file_ = file;
    v.temp_ = file.string() + ".tmp-" + std::to_string(::getpid());
    v.log_fd_ = memfd_create("vkshade-ffmpeg-stderr", MFD_CLOEXEC);
    int fds[2] = {-1, -1};
    if (v.log_fd_ < 0 || pipe2(fds, O_CLOEXEC) != 0) {
        return engine::fail(engine::Error::Kind::kIo, video_flag(file) + ": cannot make a pipe (" +
                                                          std::strerror(errno) + ")");
    }
    v.pipe_fd_ = fds[1];
    SpawnRequest request;
    request.binary = ffmpeg;
    request.args = ffmpeg_arguments(*kind, width, height, fps, v.temp_);
    request.env = child_environment({}, {});
    request.stdin_fd = fds[0];
    request.stderr_fd = v.log_fd_;
    auto child = ChildProcess::spawn(request);
    ::close(fds[0]);
    if (!child) {
        return std::unexpected(child.error());
    }
    v.child_ = std::move(*child);
    // Non-blocking, so each write waits in poll() with a deadline.
    ::fcntl(v.pipe_fd_, F_SETFL, ::fcntl(v.pipe_fd_, F_GETFL) | O_NONBLOCK);
    return v;
}

VideoWriter::VideoWriter(VideoWriter&& other) noexcept
    : file_(std::move(other.file_)),
      temp_(std::exchange(other.temp_, fs::path())),
      child_(std::move(other.child_)),
      pipe_fd_(std::exchange(other.pipe_fd_, -1)),
      log_fd_(std::exchange(other.log_fd_, -1)),
      frames_(other.frames_),
      finished_(std::exchange(other.finished_, true)) {}

VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
    if (this != &other) {
        VideoWriter gone(std::move(*this));
        file_ = std::move(other.file_);
        temp_ = std::exchange(other.temp_, fs::path());
        child_ = std::move(other.child_);
        pipe_fd_ = std::exchange(other.pipe_fd_, -1);
        log_fd_ = std::exchange(other.log_fd_, -1);
        frames_ = other.frames_;
        finished_ = std::exchange(other.finished_, true);
    }
    return *this;
}

VideoWriter::~VideoWriter() {
    close_fds();
    child_ = ChildProcess();  // kills and reaps a ffmpeg still running
    if (!finished_ && !temp_.empty()) {
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

void VideoWriter::close_fds() {
    if (pipe_fd_ >= 0) {
        ::close(pipe_fd_);
        pipe_fd_ = -1;
    }
    if (log_fd_ >= 0) {
        ::close(log_fd_);
        log_fd_ = -1;
    }
}

std::unexpected<engine::Error> VideoWriter::failure(const std::string& what) {
    if (pipe_fd_ >= 0) {
        ::close(pipe_fd_);
        pipe_fd_ = -1;
    }
    // A ffmpeg that failed is exiting: give it a moment to say why, then stop it.
    const ChildExit exit = child_.wait(std::chrono::milliseconds(5000));
    child_ = ChildProcess();
    std::string message = video_flag(file_) + ": ffmpeg " + what;
    if (exit.code > 0) {
        message += " (exit code " + std::to_string(exit.code) + ")";
    }
    const std::string line = last_line(log_fd_);
    message += line.empty() ? "" : ": " + line;
    close_fds();
    std::error_code ec;
    fs::remove(temp_, ec);
    return engine::fail(engine::Error::Kind::kIo, message);
}

engine::Result<void> VideoWriter::write(std::span<const uint8_t> rgba) {
    if (pipe_fd_ < 0) {
        return engine::fail(engine::Error::Kind::kIo,
                            video_flag(file_) + ": ffmpeg is not running");
    }
    const uint8_t* at = rgba.data();
    size_t left = rgba.size();
    while (left > 0) {
        const ssize_t n = ::write(pipe_fd_, at, left);
        if (n > 0) {
            at += n;
            left -= static_cast<size_t>(n);
            continue;
        }
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0 && errno == EAGAIN) {
            pollfd p{pipe_fd_, POLLOUT, 0};
            const int ready = ::poll(&p, 1, kWriteStallMs);
            if (ready == 0) {
                return failure("took no frame data for " + std::to_string(kWriteStallMs / 1000) +
                               " s");
            }
            continue;  // writable, or an error the next write reports (EPIPE)
        }
        const int why = n < 0 ? errno : EIO;
        return failure(why == EPIPE
                           ? "stopped reading frames"
                           : std::string("could not be written to (") + std::strerror(why) + ")");
    }
    ++frames_;
    return {};
}

engine::Result<void> VideoWriter::finish(std::chrono::milliseconds limit) {
    if (finished_) {
        return {};
    }
    if (pipe_fd_ < 0) {
        return engine::fail(engine::Error::Kind::kIo,
                            video_flag(file_) + ": ffmpeg is not running");
    }
    ::close(pipe_fd_);  // end of input: ffmpeg writes what it has and exits
    pipe_fd_ = -1;
    const ChildExit exit = child_.wait(limit);
    if (exit.code < 0) {
        return failure("did not finish within " + std::to_string(limit.count() / 1000) + " s");
    }
    if (exit.code != 0) {
        return failure("failed");
    }
    if (std::rename(temp_.c_str(), file_.c_str()) != 0) {
        const int why = errno;
        std::error_code ec;
        fs::remove(temp_, ec);
        return engine::fail(engine::Error::Kind::kIo,
                            video_flag(file_) + ": " + std::strerror(why));
    }
    finished_ = true;
    close_fds();
    return {};
}

}  // namespace app
