// app/common/install_paths.cpp — the executable's parts, found from its own path
// (app/common/install_paths.h).
#include "app/common/install_paths.h"

#include <system_error>

namespace app {

namespace fs = std::filesystem;

fs::path executable_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

namespace {

// The install's folders relative to the prefix, from cmake/Install.cmake.
constexpr std::string_view kModuleDir = VKSHADE_INSTALL_MODULE_DIR;
constexpr std::string_view kDataDir = VKSHADE_INSTALL_DATA_DIR;

fs::path find_part(std::string_view name, std::string_view installed) {
    const fs::path dir = executable_dir();
    const fs::path beside = dir / name;
    const fs::path under_prefix = dir.parent_path() / installed / name;
    std::error_code ec;
    if (!fs::exists(beside, ec) && fs::exists(under_prefix, ec)) {
        return under_prefix;
    }
    return beside;
}

}  // namespace

fs::path find_module(std::string_view name) {
    return find_part(name, kModuleDir);
}

fs::path find_data_file(std::string_view name) {
    return find_part(name, kDataDir);
}

fs::path installed_scenes_dir() {
    return executable_dir().parent_path() / kDataDir / "scenes";
}

fs::path resolve_scene_path(const fs::path& path) {
    std::error_code ec;
    if (path.empty() || path.has_parent_path() || fs::exists(path, ec) ||
        fs::is_symlink(path, ec)) {
        return path;
    }
    const fs::path installed = installed_scenes_dir() / path;
    return fs::is_regular_file(installed, ec) ? installed : path;
}

}  // namespace app
