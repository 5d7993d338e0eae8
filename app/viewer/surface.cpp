// app/viewer/surface.cpp — the surface's ownership, the present-support check, the MIT-SHM choice.
#include "app/viewer/surface.h"

#include <cstdio>
#include <string>
#include <utility>

#include "app/viewer/shm_present.h"

namespace viewer {

Surface::Surface(Surface&& other) noexcept
    : instance_(other.instance_), surface_(std::exchange(other.surface_, VK_NULL_HANDLE)) {}

Surface& Surface::operator=(Surface&& other) noexcept {
    if (this != &other) {
        if (surface_ != VK_NULL_HANDLE) {
            vkDestroySurfaceKHR(instance_, surface_, nullptr);
        }
        instance_ = other.instance_;
        surface_ = std::exchange(other.surface_, VK_NULL_HANDLE);
    }
    return *this;
}

Surface::~Surface() {
    if (surface_ != VK_NULL_HANDLE) {
        vkDestroySurfaceKHR(instance_, surface_, nullptr);
    }
}

engine::Result<Surface> create_surface(const engine::Context& context, const Window& window) {
    auto surface = window.create_surface(context.instance());
    if (!surface) {
        return std::unexpected(surface.error());
    }
    Surface owned(context.instance(), *surface);
    VkBool32 can_present = VK_FALSE;
    if (VkResult r = vkGetPhysicalDeviceSurfaceSupportKHR(
            context.physical_device(), context.queue_family(), owned.get(), &can_present);
        r != VK_SUCCESS) {
        return engine::vk_fail("vkGetPhysicalDeviceSurfaceSupportKHR", r);
    }
    if (can_present != VK_TRUE) {
        return engine::fail(engine::Error::Kind::kNoDevice,
                            "device '" + context.device_info().name +
                                "' cannot present to this window; try another --gpu");
    }
    return owned;
}

GLFWwindow* shm_window(const app::Options& options, const engine::Context& context,
                       const Window& window) {
    if (options.present == app::PresentChoice::kSwapchain ||
        (options.present == app::PresentChoice::kAuto && options.vsync.value_or(true))) {
        return nullptr;  // only the swapchain waits for the monitor (--vsync on)
    }
    const bool auto_choice = options.present == app::PresentChoice::kAuto;
    const std::string problem = shm_present_problem(context, window.get(), auto_choice);
    if (!problem.empty()) {
        if (auto_choice && options.verbose) {
            std::printf("vkshade: presenting through the swapchain: %s\n", problem.c_str());
        }
        return nullptr;
    }
    return window.get();
}

}  // namespace viewer
