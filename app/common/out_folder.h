// app/common/out_folder.h — a command's --out folder, checked before any work is done.
#pragma once

#include <filesystem>

#include "engine/core/error.h"

namespace app {

/// --out tried without creating it: it is a folder or does not exist yet, and a file can be made
/// in it or in the nearest folder above it that exists. Refusals are kInvalidInput (exit 2) naming
/// the folder: "--out a.txt: not a folder", so a folder that cannot be written is bad input, not an
/// I/O failure after minutes of work.
engine::Result<void> check_out_dir(const std::filesystem::path& dir);

}  // namespace app
