// app/viewer/surface.h — the window's VkSurfaceKHR, and how the viewer's frames reach the window:
// a swapchain of the surface, or X11 MIT-SHM (shm_present.h) where that saves the socket copy.
#pragma once

#include <vulkan/vulkan.h>

struct GLFWwindow;

#include "app/cli/options.h"
#include "app/viewer/window.h"
#include "engine/core/context.h"
#include "engine/core/error.h"

namespace viewer {

/// Owns a VkSurfaceKHR (destroyed with the instance's vkDestroySurfaceKHR).
class Surface {
  public:
    Surface() = default;
    Surface(VkInstance instance, VkSurfaceKHR surface) : instance_(instance), surface_(surface) {}
    Surface(Surface&& other) noexcept;
    Surface& operator=(Surface&& other) noexcept;
    Surface(const Surface&) = delete;
    ~Surface();
    VkSurfaceKHR get() const { return surface_; }

  private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

/// A surface for `window` that the context's queue can present to (else kNoDevice, naming the
/// device).
engine::Result<Surface> create_surface(const engine::Context& context, const Window& window);

/// The window to present into through MIT-SHM (--present shm, or auto where it helps and works),
/// or nullptr for the swapchain. With --present auto and --verbose, says why not.
GLFWwindow* shm_window(const app::Options& options, const engine::Context& context,
                       const Window& window);

}  // namespace viewer
