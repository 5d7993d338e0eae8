// app/cli/viewer_entry.h — the boundary between the vkshade executable and the viewer module.
//
// The viewer (GLFW, ImGui, swapchain) is built as a separate module, libvkshade_viewer.so, that
// the executable loads with dlopen only when it opens a window: a headless capture never maps a
// window-system library into the process.
#pragma once

#include "app/cli/options.h"

/// The viewer module's entry point; returns the process exit code (0, 1 on failure, 2 bad input).
extern "C" int vkshade_run_viewer(const app::Options* options);

namespace app {
inline constexpr const char* kViewerModuleName = "libvkshade_viewer.so";
inline constexpr const char* kViewerEntryName = "vkshade_run_viewer";
}  // namespace app
