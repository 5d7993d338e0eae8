// engine/core/device.h — the logical device: which extensions the physical device has, and
// vkCreateDevice with one graphics queue. Internal to engine/core (Context::create uses it).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/error.h"

namespace engine {

/// Whether `device` offers the device extension `name` (false when it cannot be asked).
bool device_has_extension(VkPhysicalDevice device, const std::string& name);

/// VK_KHR_swapchain when `swapchain`, and those of `optional` that `device` has.
std::vector<std::string> device_extensions_to_enable(VkPhysicalDevice device, bool swapchain,
                                                     const std::vector<std::string>& optional);

/// A device with one queue of `family` and `extensions` enabled.
Result<VkDevice> create_device(VkPhysicalDevice physical, uint32_t family,
                               const std::vector<std::string>& extensions);

}  // namespace engine
