// app/capture/frame_check.h — whether a frame file on disk is a whole frame of a capture.
//
// --resume and `vkshade merge` count a frame only once its file has been checked: a PNG's
// signature, every chunk's length and CRC, an IHDR of the capture's size (8-bit RGB, as
// app/capture/frame_encoder.h writes it) and an IEND with nothing after it; a PPM's header for the
// capture's size and exactly its pixel bytes. A zero-length file (a crash mid-write), a truncated
// one and random bytes are "damaged", never counted. The file is read by read_untrusted_file
// (app/common/untrusted_file.h): a symbolic link is an error naming it, not followed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

/// What a frame file holds.
struct FrameCheck {
    enum class State { kWhole, kMissing, kDamaged };
    State state = State::kMissing;
    std::string why;    ///< for kDamaged: what is wrong ("truncated", "bad CRC in chunk IDAT")
    std::string bytes;  ///< for kWhole: the file's content, so a copy writes what was checked
};

/// Whether `bytes` are a whole frame of `width` x `height` in `format` (png or ppm): "" when they
/// are, else what is wrong.
std::string frame_bytes_problem(std::string_view bytes, ImageFormat format, uint32_t width,
                                uint32_t height);

/// Reads and checks the frame file at `path`. A symbolic link or a non-regular file is
/// kInvalidInput naming it ("<prefix><path> is a symbolic link ..."); a read error is kIo.
engine::Result<FrameCheck> check_frame_file(const std::filesystem::path& path, ImageFormat format,
                                            uint32_t width, uint32_t height,
                                            const std::string& prefix);

}  // namespace app
