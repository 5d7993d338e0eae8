// app/common/install_paths.h — where the running vkshade finds its parts: next to the executable
// in a build tree, or under the install prefix (bin/vkshade, lib/vkshade/, share/vkshade/;
// cmake/Install.cmake installs them there), found relative to the executable, so an installed
// tree works from any prefix (a `dpkg -x` root, /usr, /opt/vkshade).
#pragma once

#include <filesystem>
#include <string_view>

namespace app {

/// The folder of the running executable (/proc/self/exe), or empty when it cannot be read.
std::filesystem::path executable_dir();

/// A module the executable loads (the viewer): `<executable dir>/name` when it exists (a build
/// tree), else `<executable dir>/../lib/vkshade/name` when that exists (an install), else the
/// first (for the error message).
std::filesystem::path find_module(std::string_view name);

/// A data file (report_plots.py): as find_module, under `../share/vkshade/`.
std::filesystem::path find_data_file(std::string_view name);

/// The installed sample scenes, `<executable dir>/../share/vkshade/scenes` (may not exist).
std::filesystem::path installed_scenes_dir();

/// Where `--scene` reads: `path` when it exists or names a folder (a/b.json, /x.json), else, for a
/// bare file name (teapot.json) that installed_scenes_dir() holds, that file; else `path`, so the
/// error names what the user typed.
std::filesystem::path resolve_scene_path(const std::filesystem::path& path);

}  // namespace app
