// app/capture/frame_name.h — the names of a capture's frame files.
//
// Frame k of a capture is frame_<k>.<ext>, k zero-padded to the width of the capture's last frame
// number and never to fewer than 4 digits: frame_0000.png … frame_0599.png for 600 frames,
// frame_00000.png … frame_12344.png for 12,345, so the names sort in frame order in any listing.
// A resumed capture keeps the width it started with (capture.json records it).
#pragma once

#include <string>

#include "app/cli/options.h"

namespace app {

/// The fewest digits a name is padded to.
inline constexpr int kMinFrameDigits = 4;

/// The padding a capture of `frames` frames uses: the digits of frames − 1, at least 4.
int frame_name_digits(long long frames);

/// "png", "ppm"; "" for ImageFormat::kNone (no files).
const char* format_extension(ImageFormat format);

/// Writes the name of `frame` into `name`, reusing its storage (no allocation once it has room).
void format_frame_name(std::string& name, int frame, int digits, ImageFormat format);

/// The name of `frame`: "frame_0007.png".
std::string frame_file_name(int frame, int digits, ImageFormat format);

}  // namespace app
