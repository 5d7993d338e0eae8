// engine/core/instance.h — the Vulkan instance and the validation messenger's counter; the part
// of engine/core/context.cpp that exists before a device is chosen. Internal to engine/core.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <string_view>

#include "engine/core/context.h"
#include "engine/core/error.h"

namespace engine {

/// The messenger's user data: heap-allocated so that moving the Context keeps the pointer valid.
struct MessageCounter {
    ValidationCounts counts;
    bool print = true;
    std::function<void(bool error, std::string_view message)> observer;  ///< ContextOptions's
};

/// The debug-utils messenger that counts into `counter` (warnings and errors of every type).
VkDebugUtilsMessengerCreateInfoEXT messenger_info(MessageCounter* counter);

/// vkCreateInstance with the validation layer (and its synchronization checks) when asked; the
/// messenger is chained so that messages of vkCreateInstance and vkDestroyInstance count too.
Result<VkInstance> create_instance(const ContextOptions& options, MessageCounter* counter);

}  // namespace engine
