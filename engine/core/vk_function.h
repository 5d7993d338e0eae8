// engine/core/vk_function.h — Vulkan functions reached through vkGetInstanceProcAddr, with their
// VkResult as hard to drop as a linked function's.
//
// cmake/VulkanNodiscard.cmake declares every linked Vulkan function that returns VkResult again,
// [[nodiscard]]; a PFN_vk* pointer escapes that. VkFunction wraps one so that calling it is
// [[nodiscard]] too when it returns VkResult: a dropped result is a build error under
// VKSHADE_WERROR (tests/compile_checks/ proves it). Every function pointer in engine/ and app/
// goes through here (tests/compile_checks/no_raw_function_pointers.cmake checks).
#pragma once

#include <vulkan/vulkan.h>

#include <type_traits>

namespace engine {

template <typename Pfn>
class VkFunction;

template <typename R, typename... Args>
class VkFunction<R(VKAPI_PTR*)(Args...)> {
  public:
    using Pointer = R(VKAPI_PTR*)(Args...);

    /// vkGetInstanceProcAddr(instance, name): null when the loader or a layer lacks it.
    static VkFunction load(VkInstance instance, const char* name) {
        return VkFunction(reinterpret_cast<Pointer>(vkGetInstanceProcAddr(instance, name)));
    }

    /// vkGetDeviceProcAddr(device, name): null when the device lacks it (an extension not
    /// enabled).
    static VkFunction load_device(VkDevice device, const char* name) {
        return VkFunction(reinterpret_cast<Pointer>(vkGetDeviceProcAddr(device, name)));
    }
    explicit operator bool() const { return pointer_ != nullptr; }

    /// Calls the function; its VkResult, when it returns one, must be used.
    [[nodiscard]] R operator()(Args... args) const requires(!std::is_void_v<R>) {
        return pointer_(args...);
    }
    void operator()(Args... args) const requires std::is_void_v<R> { pointer_(args...); }

  private:
    explicit VkFunction(Pointer pointer) : pointer_(pointer) {}
    Pointer pointer_ = nullptr;
};

}  // namespace engine
