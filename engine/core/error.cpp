// engine/core/error.cpp — names of VkResult codes for error messages.
#include "engine/core/error.h"

#include <cstdio>

namespace engine {

const char* vk_result_name(VkResult result) {
    switch (result) {
#define VKSHADE_CASE(x) \
    case x:             \
        return #x;
        VKSHADE_CASE(VK_SUCCESS)
        VKSHADE_CASE(VK_NOT_READY)
        VKSHADE_CASE(VK_TIMEOUT)
        VKSHADE_CASE(VK_EVENT_SET)
        VKSHADE_CASE(VK_EVENT_RESET)
        VKSHADE_CASE(VK_INCOMPLETE)
        VKSHADE_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        VKSHADE_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        VKSHADE_CASE(VK_ERROR_INITIALIZATION_FAILED)
        VKSHADE_CASE(VK_ERROR_DEVICE_LOST)
        VKSHADE_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        VKSHADE_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        VKSHADE_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        VKSHADE_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        VKSHADE_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        VKSHADE_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        VKSHADE_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        VKSHADE_CASE(VK_ERROR_FRAGMENTED_POOL)
        VKSHADE_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        VKSHADE_CASE(VK_ERROR_SURFACE_LOST_KHR)
        VKSHADE_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        VKSHADE_CASE(VK_SUBOPTIMAL_KHR)
        VKSHADE_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef VKSHADE_CASE
        default:
            return "VK_ERROR_UNKNOWN";
    }
}

std::string mebibytes(uint64_t bytes) {
    char text[48];
    if (bytes < (1u << 20)) {
        std::snprintf(text, sizeof text, "%.1f KiB", double(bytes) / 1024.0);
    } else {
        std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1u << 20));
    }
    return text;
}

bool is_out_of_memory(const Error& error) {
    return error.vk_result == VK_ERROR_OUT_OF_HOST_MEMORY ||
           error.vk_result == VK_ERROR_OUT_OF_DEVICE_MEMORY;
}

std::unexpected<Error> fail_input(Param param, std::string detail, std::optional<double> limit) {
    Error error;
    error.kind = Error::Kind::kInvalidInput;
    error.message = std::string(param_name(param)) + ": " + detail;
    error.param = param;
    error.detail = std::move(detail);
    error.limit = limit;
    return std::unexpected(std::move(error));
}

std::unexpected<Error> vk_fail(const char* call, VkResult result) {
    return fail(Error::Kind::kVulkan, std::string(call) + " failed: " + vk_result_name(result),
                result);
}

}  // namespace engine
