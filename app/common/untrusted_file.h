// app/common/untrusted_file.h — reading a file from a folder that someone else may have filled: a
// shard folder handed to `vkshade merge`, a capture folder handed to --resume.
//
// Nothing read back from a folder is trusted (DESIGN.md, "Capture folders and scale-out"): the file
// is opened with O_NOFOLLOW, so a symbolic link planted in place of a frame or a record is refused
// rather than followed to /etc/passwd; only a regular file is read, and only up to a bound, so a
// hostile file the size of the disk is not read into memory.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "engine/core/error.h"

namespace app {

/// The bytes of the regular file at `path`, or nullopt when nothing by that name exists. A
/// symbolic link, a folder or other non-regular file, a file larger than `max_bytes` and one this
/// process may not read are kInvalidInput ("<prefix><path>: ..."); a read error is kIo. errno's
/// text is kept in every message.
engine::Result<std::optional<std::string>> read_untrusted_file(const std::filesystem::path& path,
                                                               size_t max_bytes,
                                                               const std::string& prefix);

}  // namespace app
