// tests/capture/test_capture_video.cpp — `--video FILE`: the frames piped into the ffmpeg on PATH.
// A 48-frame mp4 and gif hold 48 frames (ffprobe -count_frames) whose first is frame_0000.png
// within the codec's tolerance (the gif by its palette rule); an odd size is padded to even for
// yuv420p; a missing ffmpeg is bad input (exit 2, nothing written); a ffmpeg that dies mid-run
// ends the capture with exit 1, its last line quoted and the frames already written kept.
//
// ffmpeg and ffprobe are needed (cmake/install-deps.sh installs them): without them these tests
// fail, they never skip.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/capture/video_writer.h"
#include "engine/image/png.h"
#include "tests/support/capture_folder.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;
using vkshade_test::RunOutput;

RunOutput run_vkshade(const std::vector<std::string>& args,
                      std::vector<std::string> extra_env = {}) {
    vkshade_test::ChildOptions o;
    o.extra_env = std::move(extra_env);
    o.extra_env.push_back("XDG_CACHE_HOME=" + (vkshade_test::test_dir() / "cache").string());
    return vkshade_test::run_child(VKSHADE_BINARY, args, vkshade_test::test_dir() / "io", o);
}

fs::path tool(const std::string& name) {
    const auto found = app::find_on_path(name, std::getenv("PATH"));
    EXPECT_TRUE(found.has_value())
        << name << " is not on PATH: cmake/install-deps.sh installs ffmpeg";
    return found.value_or(fs::path("/usr/bin") / name);
}

/// Runs ffmpeg or ffprobe; its stdout.
std::string run_tool(const std::string& name, const std::vector<std::string>& args) {
    const RunOutput r = vkshade_test::run_child(tool(name), args, vkshade_test::test_dir() / name);
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    return r.out;
}

/// ffprobe's count of the decoded frames of the video's first stream, and its size.
struct Probe {
    int frames = 0;
    int width = 0;
    int height = 0;
    std::string pix_fmt;
};
Probe probe(const fs::path& video) {
    const std::string out = run_tool(
        "ffprobe", {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                    "stream=nb_read_frames,width,height,pix_fmt", "-of", "json", video.string()});
    const auto doc = nlohmann::json::parse(out, nullptr, false);
    Probe p;
    if (doc.is_discarded() || !doc.contains("streams") || doc["streams"].empty()) {
        ADD_FAILURE() << "ffprobe: " << out;
        return p;
    }
    const auto& s = doc["streams"][0];
    p.frames = std::stoi(s.value("nb_read_frames", "0"));
    p.width = s.value("width", 0);
    p.height = s.value("height", 0);
    p.pix_fmt = s.value("pix_fmt", "");
    return p;
}

struct Rgb {
    int width = 0, height = 0;
    std::vector<uint8_t> bytes;  // 3 a pixel
};

/// The video's first frame, decoded by ffmpeg to RGB.
Rgb first_frame(const fs::path& video, int width, int height) {
    const fs::path raw = vkshade_test::test_dir() / "first.rgb";
    run_tool("ffmpeg", {"-v", "error", "-y", "-i", video.string(), "-frames:v", "1", "-f",
                        "rawvideo", "-pix_fmt", "rgb24", raw.string()});
    std::ifstream in(raw, std::ios::binary);
    Rgb img{width, height, {std::istreambuf_iterator<char>(in), {}}};
    EXPECT_EQ(img.bytes.size(), size_t(width) * size_t(height) * 3) << video;
    return img;
}

Rgb png_rgb(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    auto decoded = engine::decode_png(bytes, path.string());
    EXPECT_TRUE(decoded.has_value()) << (decoded ? "" : decoded.error().message);
    Rgb img;
    if (!decoded) {
        return img;
    }
    img.width = int(decoded->image.width);
    img.height = int(decoded->image.height);
    for (size_t i = 0; i < decoded->image.bytes.size(); i += 4) {
        img.bytes.insert(img.bytes.end(), decoded->image.bytes.begin() + long(i),
                         decoded->image.bytes.begin() + long(i) + 3);
    }
    return img;
}

/// Mean |difference| in levels over the top-left width × height of both.
double mean_abs_diff(const Rgb& a, const Rgb& b, int width, int height) {
    double sum = 0.0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width * 3; ++x) {
            sum += std::abs(int(a.bytes[size_t(y * a.width * 3 + x)]) -
                            int(b.bytes[size_t(y * b.width * 3 + x)]));
        }
    }
    return sum / (double(width) * height * 3);
}

std::vector<std::string> capture_args(const fs::path& out, const std::string& video,
                                      const std::string& size = "160x120") {
    // Three lit faces from the first frame on (the orbit starts behind the front face's plane).
    std::vector<std::string> args{"--frames", "48", "--size", size, "--move-light"};
    args.insert(args.end(), {"--camera-pos", "2,2,3", "--fps", "24", "--quiet", "--validation"});
    args.insert(args.end(), {"--out", out.string(), "--video", (out / video).string()});
    return args;
}

TEST(CaptureVideo, Mp4Has48FramesAndItsFirstIsFrame0000WithinH264sTolerance) {
    const fs::path out = vkshade_test::fresh_dir("mp4");
    const RunOutput r = run_vkshade(capture_args(out, "light.mp4"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("-> " + out.string() + " and " + (out / "light.mp4").string()),
              std::string::npos)
        << r.out;
    EXPECT_TRUE(fs::exists(out / "frame_0047.png")) << "the images are still written";
    EXPECT_TRUE(vkshade_test::leftover_temporaries(out).empty());
    const Probe p = probe(out / "light.mp4");
    EXPECT_EQ(p.frames, 48);
    EXPECT_EQ(p.width, 160);
    EXPECT_EQ(p.height, 120);
    EXPECT_EQ(p.pix_fmt, "yuv420p");
    // H.264 at CRF 18 in yuv420p (chroma at half resolution, BT.601 there and back): measured
    // 1.27 levels mean on this scene; 3 allows other x264 builds, a wrong frame or channel order
    // is tens of levels off.
    const double mean = mean_abs_diff(first_frame(out / "light.mp4", 160, 120),
                                      png_rgb(out / "frame_0000.png"), 160, 120);
    std::printf("mp4 first frame: mean |diff| %.3f levels\n", mean);
    EXPECT_LE(mean, 3.0);
    EXPECT_EQ(vkshade_test::read_json(out / "capture.json")["video"], (out / "light.mp4").string());
}

// A gif holds at most 256 colours: ffmpeg makes one palette from all the frames and maps each
// pixel to its nearest palette colour without dithering. So every pixel of the decoded first
// frame is, among the colours that frame uses, one nearest (squared RGB distance) to the PNG's
// pixel: a palette colour nearer to it would have been chosen, and so would appear in the frame.
TEST(CaptureVideo, GifHas48FramesEachPixelItsNearestPaletteColour) {
    const fs::path out = vkshade_test::fresh_dir("gif");
    const RunOutput r = run_vkshade(capture_args(out, "light.gif"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(probe(out / "light.gif").frames, 48);
    const Rgb gif = first_frame(out / "light.gif", 160, 120);
    const Rgb png = png_rgb(out / "frame_0000.png");
    ASSERT_EQ(gif.bytes.size(), png.bytes.size());
    std::set<std::array<int, 3>> palette;
    for (size_t i = 0; i < gif.bytes.size(); i += 3) {
        palette.insert({gif.bytes[i], gif.bytes[i + 1], gif.bytes[i + 2]});
    }
    EXPECT_LE(palette.size(), 256u);
    int not_nearest = 0;
    for (size_t i = 0; i < png.bytes.size(); i += 3) {
        const auto dist = [&](const std::array<int, 3>& c) {
            int d = 0;
            for (size_t k = 0; k < 3; ++k) {
                d += (c[k] - png.bytes[i + k]) * (c[k] - png.bytes[i + k]);
            }
            return d;
        };
        int best = 1 << 30;
        for (const auto& c : palette) {
            best = std::min(best, dist(c));
        }
        not_nearest += dist({gif.bytes[i], gif.bytes[i + 1], gif.bytes[i + 2]}) != best;
    }
    EXPECT_EQ(not_nearest, 0) << "pixels not mapped to their nearest palette colour";
    const double mean = mean_abs_diff(gif, png, 160, 120);
    std::printf("gif first frame: %zu colours, mean |diff| %.3f levels\n", palette.size(), mean);
    EXPECT_LE(mean, 3.0);
}

// yuv420p needs even sides: a 161x121 capture's mp4 is 162x122, its extra column and row black,
// the rest the frames.
TEST(CaptureVideo, OddSizesArePaddedToEvenForYuv420p) {
    const fs::path out = vkshade_test::fresh_dir("odd");
    std::vector<std::string> args = capture_args(out, "odd.mp4", "161x121");
    args[1] = "2";
    const RunOutput r = run_vkshade(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Probe p = probe(out / "odd.mp4");
    EXPECT_EQ(p.frames, 2);
    EXPECT_EQ(p.width, 162);
    EXPECT_EQ(p.height, 122);
    const Rgb video = first_frame(out / "odd.mp4", 162, 122);
    EXPECT_LE(mean_abs_diff(video, png_rgb(out / "frame_0000.png"), 161, 121), 2.0);
}

TEST(CaptureVideo, WebmWithFormatNoneWritesOnlyTheVideoAndCaptureJson) {
    const fs::path out = vkshade_test::fresh_dir("webm");
    std::vector<std::string> args = capture_args(out, "light.webm");
    args[1] = "12";
    args.insert(args.end(), {"--format", "none"});
    const RunOutput r = run_vkshade(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(fs::exists(out / "frame_0000.png"));
    EXPECT_EQ(probe(out / "light.webm").frames, 12);
}

TEST(CaptureVideo, MissingFfmpegIsBadInputNamingTheProgramAndWritesNothing) {
    const fs::path out = vkshade_test::fresh_dir("missing");
    const fs::path empty = vkshade_test::fresh_dir("empty_bin");
    fs::create_directories(empty);
    const RunOutput r = run_vkshade(capture_args(out, "light.mp4"), {"PATH=" + empty.string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--video"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("ffmpeg was not found on PATH"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written";
}

TEST(CaptureVideo, OtherExtensionsAreRefusedNamingTheFlag) {
    const fs::path out = vkshade_test::fresh_dir("avi");
    const RunOutput r = run_vkshade(capture_args(out, "light.avi"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--video: '" + (out / "light.avi").string() +
                         "' must end in .mp4, .webm or .gif"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
}

// An unwritable video path is bad input found before any frame is rendered: exit 2, one line
// naming --video, and neither the --out folder nor a temporary file left behind.
TEST(CaptureVideo, AnUnwritableVideoPathIsRefusedBeforeAnyFrame) {
    const fs::path out = vkshade_test::fresh_dir("unwritable");
    const fs::path folder = vkshade_test::fresh_dir("a_folder.mp4");
    fs::create_directories(folder);
    const fs::path file = vkshade_test::fresh_dir("a_file");
    std::ofstream(file) << "not a folder";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"/proc/v.mp4", "cannot write a file there ("},
        {folder.string(), "is a folder, not a file"},
        {(file / "sub" / "v.mp4").string(), "cannot create the folder " + (file / "sub").string()},
    };
    for (const auto& [video, why] : cases) {
        std::vector<std::string> args = capture_args(out, "light.mp4");
        args.back() = video;
        const RunOutput r = run_vkshade(args);
        EXPECT_EQ(r.exit_code, 2) << video << ": " << r.err;
        EXPECT_TRUE(r.err.starts_with("vkshade: error: --video " + video + ": " + why)) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(out)) << video << ": nothing is written";
    }
    EXPECT_TRUE(fs::is_empty(folder)) << "no temporary file left in the folder";
    // A missing parent that can be made is made only for the probe, and again by the capture.
    const fs::path deep = vkshade_test::fresh_dir("deep");
    std::vector<std::string> args = capture_args(out, "light.mp4");
    args.back() = (deep / "a" / "b" / "v.mp4").string();
    args[1] = "2";
    const RunOutput made = run_vkshade(args);
    EXPECT_EQ(made.exit_code, 0) << made.err;
    EXPECT_TRUE(fs::exists(deep / "a" / "b" / "v.mp4"));
}

// A ffmpeg that never reads: the first write that makes no progress for 10 s ends the capture
// (exit 1) and the stuck ffmpeg is stopped 5 s later, so it returns within 15 s and some slack.
TEST(CaptureVideo, AFfmpegThatNeverReadsEndsTheCaptureWithinItsBound) {
    const fs::path out = vkshade_test::fresh_dir("never_reads");
    const fs::path bin = vkshade_test::fresh_dir("sleeping_bin");
    fs::create_directories(bin);
    std::ofstream(bin / "ffmpeg") << "#!/bin/sh\nexec sleep 600\n";
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    const auto start = std::chrono::steady_clock::now();
    const RunOutput r =
        run_vkshade(capture_args(out, "light.mp4"), {"PATH=" + bin.string() + ":/usr/bin:/bin"});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(": ffmpeg took no frame data for 10 s"), std::string::npos) << r.err;
    EXPECT_GE(seconds, 10.0);
    EXPECT_LT(seconds, 40.0) << "bounded: 10 s without progress, then 5 s for ffmpeg to exit";
    EXPECT_FALSE(fs::exists(out / "light.mp4"));
    EXPECT_TRUE(vkshade_test::leftover_temporaries(out).empty());
}

// A ffmpeg that reads a few frames' bytes, complains and exits: the capture stops with exit 1 and
// ffmpeg's last line, keeps the frames it had written, and marks capture.json partial.
TEST(CaptureVideo, FfmpegDyingMidRunIsExit1WithItsLastLineAndKeepsTheFrames) {
    const fs::path out = vkshade_test::fresh_dir("dies");
    const fs::path bin = vkshade_test::fresh_dir("fake_bin");
    fs::create_directories(bin);
    {
        // 160x120 RGBA is 76,800 bytes a frame: it dies inside the fifth.
        std::ofstream script(bin / "ffmpeg");
        script << "#!/bin/sh\nhead -c 330000 > /dev/null\necho 'starting' >&2\n"
                  "echo 'fake ffmpeg: no space left for the video' >&2\nexit 1\n";
    }
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    const RunOutput r =
        run_vkshade(capture_args(out, "light.mp4"), {"PATH=" + bin.string() + ":/usr/bin:/bin"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("--video " + (out / "light.mp4").string() + ": ffmpeg"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("(exit code 1): fake ffmpeg: no space left for the video"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(vkshade_test::is_complete_png(out / "frame_0000.png")) << "frames kept";
    EXPECT_FALSE(fs::exists(out / "light.mp4"));
    EXPECT_TRUE(vkshade_test::leftover_temporaries(out).empty());
    const auto doc = vkshade_test::read_json(out / "capture.json");
    EXPECT_EQ(doc["partial"], true);
    EXPECT_GE(doc["frames_completed"].get<int>(), 1);
    EXPECT_LT(doc["frames_completed"].get<int>(), 48);
}

}  // namespace
