// app/cli/version.cpp — the version line (app/cli/version.h). VKSHADE_VERSION comes from CMake on
// this file only, and the revision from a header written at build time, so a new commit or version
// recompiles this one file.
#include "app/cli/version.h"

#include "git_revision.h"

namespace app {

std::string version_number() {
    return VKSHADE_VERSION;
}

std::string git_revision() {
    return VKSHADE_GIT_REVISION;
}

std::string version_line() {
    const std::string revision = git_revision();
    return "vkshade " + version_number() + (revision.empty() ? "" : " (git " + revision + ")");
}

}  // namespace app
