// app/cli/version.h — `vkshade --version`: the version of the CMake project(), and the git commit
// it was built from when it was built from a checkout (cmake/GitRevision.cmake).
#pragma once

#include <string>

namespace app {

/// "0.1.0", from project(vkshade VERSION ...).
std::string version_number();

/// The commit the binary was built from ("1a2b3c4d5e6f" or "1a2b3c4d5e6f-dirty"), or "" when it
/// was built from a tree without .git (a release tarball).
std::string git_revision();

/// `vkshade --version`'s line: "vkshade 0.1.0 (git 1a2b3c4d5e6f)", or "vkshade 0.1.0".
std::string version_line();

}  // namespace app
