// app/scene_io/input_file.h — reading a user's input file (OBJ, scene JSON) whole, within a size
// limit.
//
// A hostile or mistaken path must not make vkshade read forever or allocate what the machine
// does not have: devices (/dev/zero, /dev/urandom, a terminal) and folders are refused, and a file
// larger than the limit is refused from its size, before a byte of it is read. Pipes are read up
// to the limit, so `--scene <(generate)` still works.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "engine/core/error.h"

namespace app {

/// The whole of `path`, or kInvalidInput naming it: "m.obj: cannot open the OBJ file",
/// "m.obj: the OBJ file is too large (3221225472 bytes; the limit is 1073741824)". `what` names
/// the kind of file ("OBJ file", "scene file").
engine::Result<std::string> read_input_file(const std::filesystem::path& path, size_t max_bytes,
                                            const std::string& what);

}  // namespace app
