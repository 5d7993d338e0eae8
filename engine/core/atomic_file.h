// engine/core/atomic_file.h — whole-file writes that a reader never sees half done.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/core/error.h"

namespace engine {

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename, so a reader
/// never sees a half-written file. The error names the file.
Result<void> write_file_atomic(const std::filesystem::path& path,
                               const std::vector<uint8_t>& bytes);

}  // namespace engine
