// tests/cli/test_headless_libraries.cpp — what a headless run loads (issue 13.7): no library of the
// viewer (GLFW, ImGui, the viewer module, Xlib, GL), and every window-system library in the process
// (libX*, libxcb*, libwayland*, ...) brought by the Vulkan driver or a layer, never by vkshade.
//
// The real binary runs a capture with the dynamic linker's LD_DEBUG=files log, which names each
// library it loads and who needed it ("file=libxcb.so.1; needed by .../libvulkan_lvp.so") or
// dlopened it; each window-system library's chain of parents is followed up to the executable.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;

std::string base_name(const std::string& path) {
    return fs::path(path).filename().string();
}

bool starts_with_any(const std::string& name, std::initializer_list<const char*> prefixes) {
    for (const char* p : prefixes) {
        if (name.starts_with(p)) {
            return true;
        }
    }
    return false;
}

/// Window-system libraries: X11 (Xlib, XCB and their extensions), Wayland, GL/EGL, GLFW, ImGui,
/// and the viewer module.
bool is_window_system(const std::string& name) {
    return starts_with_any(name, {"libX", "libxcb", "libwayland", "libxkbcommon", "libdecor",
                                  "libglfw", "libGL", "libEGL", "libimgui", "libvkshade_viewer"});
}

/// The viewer's own libraries, which a headless run must never load at all.
bool is_viewer_library(const std::string& name) {
    return starts_with_any(
        name, {"libglfw", "libimgui", "libvkshade_viewer", "libX11.so", "libGLX", "libGL.so"});
}

/// Vulkan drivers (ICDs) and layers: what the loader opens on the application's behalf.
bool is_vulkan_driver_or_layer(const std::string& name) {
    return starts_with_any(name, {"libvulkan_", "libVkLayer_"});
}

/// The first whitespace-delimited word of `text` at or after `from`.
std::string word_at(const std::string& text, std::size_t from) {
    const std::size_t begin = text.find_first_not_of(" \t", from);
    if (begin == std::string::npos) {
        return {};
    }
    const std::size_t end = text.find_first_of(" \t", begin);
    return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

/// Library base name -> base name of what needed or dlopened it, from an LD_DEBUG=files log.
/// A line reads "file=<path> [<ns>];  needed by <parent> [<ns>]" or "... dynamically loaded by
/// <parent> ...". (Parsed by hand: GCC 12's <regex> warns -Wmaybe-uninitialized under ASan.)
std::map<std::string, std::string> loaded_by(const fs::path& log_dir) {
    std::map<std::string, std::string> parents;
    for (const auto& entry : fs::directory_iterator(log_dir)) {
        std::ifstream in(entry.path());
        std::string text;
        while (std::getline(in, text)) {
            const std::size_t file = text.find("file=");
            if (file == std::string::npos) {
                continue;
            }
            std::size_t by = std::string::npos;
            for (const std::string_view marker : {"needed by ", "dynamically loaded by "}) {
                const std::size_t at = text.find(marker, file);
                if (at != std::string::npos) {
                    by = at + marker.size();
                    break;
                }
            }
            if (by == std::string::npos) {
                continue;
            }
            const std::string child = word_at(text, file + 5);
            const std::string parent = word_at(text, by);
            if (!child.empty() && !parent.empty()) {
                parents.emplace(base_name(child), base_name(parent));
            }
        }
    }
    return parents;
}

TEST(HeadlessLibraries, EveryWindowSystemLibraryComesWithTheVulkanDriverNeverWithVkshade) {
    const fs::path dir = vkshade_test::test_dir();
    const fs::path logs = dir / "ld_debug";
    fs::remove_all(logs);
    fs::create_directories(logs);
    vkshade_test::ChildOptions options;
    options.extra_env = {"LD_DEBUG=files", "LD_DEBUG_OUTPUT=" + (logs / "ld").string()};
    const auto r = vkshade_test::run_child(
        VKSHADE_BINARY,
        {"--frames", "2", "--size", "32x24", "--quiet", "--out", (dir / "out").string()},
        dir / "log", options);
    ASSERT_EQ(r.exit_code, 0) << r.err;

    const std::map<std::string, std::string> parents = loaded_by(logs);
    ASSERT_TRUE(parents.contains("libvulkan.so.1")) << "the log was read: the loader is in it";
    int window_system = 0;
    for (const auto& [name, parent] : parents) {
        EXPECT_FALSE(is_viewer_library(name)) << name << " was loaded, needed by " << parent;
        if (!is_window_system(name)) {
            continue;
        }
        ++window_system;
        // Up the chain: a driver or layer on the way is fine; reaching vkshade is not.
        std::string at = name;
        bool through_driver = false;
        for (int depth = 0; depth < 32 && parents.contains(at); ++depth) {
            at = parents.at(at);
            through_driver = through_driver || is_vulkan_driver_or_layer(at);
        }
        EXPECT_TRUE(through_driver) << name << " reached the process through " << parent
                                    << ", not through a Vulkan driver or layer";
    }
    // On Debian's lavapipe this is libxcb*, libX11-xcb, libXau, libXdmcp and libwayland-client:
    // the test would pass vacuously if the log named none of them.
    std::printf("[ %d window-system libraries, all the driver's ]\n", window_system);
}

}  // namespace
