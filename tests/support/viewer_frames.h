// tests/support/viewer_frames.h — what the viewer tests compare a window with: the headless frame
// of the same scene and size, and the count of pixels that are not the clear colour.
#pragma once

#include <string>
#include <vector>

#include "tests/support/viewer_session.h"

namespace vkshade_viewer_test {

/// Pixels that are not the clear colour (26, 26, 26): the model (and the lamp, when in view).
inline size_t model_pixels(const Image& img) {
    size_t n = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            n += !near(img.at(x, y), 26, 26, 26, 2);
        }
    }
    return n;
}

/// A headless frame (`vkshade --frames 1`) of `flags`, as a user would render it.
inline Image headless_frame(const fs::path& dir, const std::vector<std::string>& flags) {
    fs::create_directories(dir);
    std::vector<std::string> args{VKSHADE_BINARY, "--frames", "1",
                                  "--quiet",      "--out",    (dir / "frames").string()};
    args.insert(args.end(), flags.begin(), flags.end());
    Child capture(args, environment_without_display(), dir / "capture.out", dir / "capture.err");
    EXPECT_TRUE(wait_until([&] { return !capture.running(); }, 30000ms));
    EXPECT_EQ(capture.exit_code(), 0) << read_file(dir / "capture.err");
    return load_png(dir / "frames" / "frame_0000.png");
}

}  // namespace vkshade_viewer_test
