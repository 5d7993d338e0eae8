// engine/core/instance.cpp — the Vulkan instance with the validation layer and the messenger
// that counts its messages (engine/core/instance.h).
#include "engine/core/instance.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/core/vk_function.h"

namespace engine {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT /*types*/,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user_data) {
    auto* counter = static_cast<MessageCounter*>(user_data);
    const bool error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    if (error) {
        ++counter->counts.errors;
    } else {
        ++counter->counts.warnings;
    }
    if (counter->observer) {
        counter->observer(error, data->pMessage != nullptr ? data->pMessage : "");
    }
    if (counter->print) {
        // The loader reports through the same messenger; its messages count the same, but are
        // labelled as the loader's.
        const bool loader = data->pMessageIdName != nullptr &&
                            std::strcmp(data->pMessageIdName, "Loader Message") == 0;
        std::fprintf(stderr, "vkshade: %s %s: %s\n", loader ? "loader" : "validation",
                     error ? "error" : "warning",
                     data->pMessage != nullptr ? data->pMessage : "(no message)");
    }
    return VK_FALSE;  // the call that triggered it goes on, as the spec requires
}

bool layer_available(const char* name) {
    uint32_t count = 0;
    if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) {
        return false;
    }
    std::vector<VkLayerProperties> layers(count);
    // VK_INCOMPLETE (a layer appeared in between) still lists the layers that fit.
    if (const VkResult r = vkEnumerateInstanceLayerProperties(&count, layers.data());
        r != VK_SUCCESS && r != VK_INCOMPLETE) {
        return false;
    }
    layers.resize(count);
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, name) == 0;
    });
}

uint32_t instance_api_version() {
    uint32_t version = VK_API_VERSION_1_0;
    // Absent in a Vulkan 1.0 loader; it can only fail for want of host memory. Either way the
    // instance asks for 1.0.
    const auto enumerate = VkFunction<PFN_vkEnumerateInstanceVersion>::load(
        VK_NULL_HANDLE, "vkEnumerateInstanceVersion");
    if (enumerate && enumerate(&version) != VK_SUCCESS) {
        version = VK_API_VERSION_1_0;
    }
    return version;
}

}  // namespace

VkDebugUtilsMessengerCreateInfoEXT messenger_info(MessageCounter* counter) {
    VkDebugUtilsMessengerCreateInfoEXT info{};
    info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = on_validation_message;
    info.pUserData = counter;
    return info;
}

Result<VkInstance> create_instance(const ContextOptions& options, MessageCounter* counter) {
    // Vulkan 1.2 where the loader has it, for VkPhysicalDeviceDriverProperties; the renderer
    // itself only uses 1.0 features.
    const uint32_t api = std::min(instance_api_version(), uint32_t{VK_API_VERSION_1_2});
    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = "vkshade";
    app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
    app.pEngineName = "vkshade";
    app.apiVersion = api;

    std::vector<const char*> extensions;
    for (const std::string& e : options.instance_extensions) {
        extensions.push_back(e.c_str());
    }
    std::vector<const char*> layers;
    VkDebugUtilsMessengerCreateInfoEXT debug_info = messenger_info(counter);
    VkValidationFeaturesEXT features{};
    const std::array<VkValidationFeatureEnableEXT, 1> sync_feature{
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    if (options.validation) {
        if (!layer_available(kValidationLayer)) {
            return fail_input(Param::kValidation,
                              "the Khronos validation layer is not installed "
                              "(Debian package vulkan-validationlayers)");
        }
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        if (options.synchronization_validation) {
            features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
            features.enabledValidationFeatureCount = static_cast<uint32_t>(sync_feature.size());
            features.pEnabledValidationFeatures = sync_feature.data();
            debug_info.pNext = &features;
        }
    }

    VkInstanceCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    // Chained so that messages from vkCreateInstance/vkDestroyInstance are counted too.
    info.pNext = options.validation ? &debug_info : nullptr;

    VkInstance instance = VK_NULL_HANDLE;
    const VkResult r = vkCreateInstance(&info, nullptr, &instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED) {
        return fail(Error::Kind::kNoDevice,
                    "no Vulkan driver found (vkCreateInstance: " + std::string(vk_result_name(r)) +
                        "); install mesa-vulkan-drivers for the CPU driver lavapipe",
                    r);
    }
    if (r != VK_SUCCESS) {
        return vk_fail("vkCreateInstance", r);
    }
    return instance;
}

}  // namespace engine
