// engine/core/device.cpp — extension query and vkCreateDevice.
#include "engine/core/device.h"

#include <algorithm>

namespace engine {

bool device_has_extension(VkPhysicalDevice device, const std::string& name) {
    uint32_t count = 0;
    if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr) != VK_SUCCESS) {
        return false;
    }
    std::vector<VkExtensionProperties> all(count);
    if (vkEnumerateDeviceExtensionProperties(device, nullptr, &count, all.data()) != VK_SUCCESS) {
        return false;
    }
    return std::any_of(all.begin(), all.end(),
                       [&](const VkExtensionProperties& e) { return name == e.extensionName; });
}

std::vector<std::string> device_extensions_to_enable(VkPhysicalDevice device, bool swapchain,
                                                     const std::vector<std::string>& optional) {
    std::vector<std::string> names;
    if (swapchain) {
        names.emplace_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    for (const std::string& name : optional) {
        if (device_has_extension(device, name)) {
            names.push_back(name);
        }
    }
    return names;
}

Result<VkDevice> create_device(VkPhysicalDevice physical, uint32_t family,
                               const std::vector<std::string>& names) {
    std::vector<const char*> extensions;
    for (const std::string& name : names) {
        extensions.push_back(name.c_str());
    }
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{};
    queue_info.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queue_info.queueFamilyIndex = family;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;
    VkDeviceCreateInfo device_info{};
    device_info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    device_info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    device_info.ppEnabledExtensionNames = extensions.data();
    VkDevice device = VK_NULL_HANDLE;
    if (VkResult r = vkCreateDevice(physical, &device_info, nullptr, &device); r != VK_SUCCESS) {
        return vk_fail("vkCreateDevice", r);
    }
    return device;
}

}  // namespace engine
