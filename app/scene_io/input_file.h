// app/scene_io/input_file.h — reading a user's input file (OBJ, scene JSON) whole, within a size
// limit.
//
// A hostile or mistaken path must not make vkshade wait or read forever or allocate what the
// machine does not have: anything that is not a regular file (a named pipe, which would block in
// open() until a writer came; a device like /dev/zero or a terminal; a folder; a socket) is
// refused before it is opened, the open itself does not block, and a file larger than the limit
// is refused from its size, before a byte of it is read. (`--scene <(generate)` is a pipe too:
// write it to a file first.)
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "engine/core/error.h"

namespace app {

/// The whole of `path`, or kInvalidInput naming it: "m.obj: cannot open the OBJ file (No such
/// file or directory)", "p: a named pipe (FIFO), not a regular file; cannot read it as the OBJ
/// file", "m.obj: the OBJ file is too large (3221225472 bytes; the limit is 1073741824)". `what`
/// names the kind of file ("OBJ file", "scene file").
engine::Result<std::string> read_input_file(const std::filesystem::path& path, size_t max_bytes,
                                            const std::string& what);

}  // namespace app
