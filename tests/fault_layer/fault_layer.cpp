// tests/fault_layer/fault_layer.cpp — VK_LAYER_VKSHADE_fault, a Vulkan layer for the robustness
// tests: it makes one chosen call of one chosen Vulkan function fail, so a real vkshade run meets
// VK_ERROR_DEVICE_LOST or out-of-memory where a driver could return it.
//
// It is an implicit layer, so the loader puts it above the application's layers (between vkshade
// and the validation layer: validation sees only calls that really happened). A test enables it
// through the environment; its manifest is in <build>/tests/fault_layer/vulkan/implicit_layer.d:
//   XDG_DATA_HOME=<build>/tests/fault_layer   VKSHADE_FAULT_LAYER=1
// and chooses what fails:
//   VKSHADE_FAULT=vkQueueSubmit@7=VK_ERROR_DEVICE_LOST   the 7th vkQueueSubmit returns that
//   VKSHADE_FAULT_CALLS=FILE     at vkDestroyInstance, write "name count" for each hooked function
//                                the run called (how the tests find every call to fail)
//   VKSHADE_FAULT_HEAP_MB=N      report every memory heap as at most N MiB
//   VKSHADE_FAULT_SUBMIT_DELAY_MS=N  sleep N ms before each vkQueueSubmit: a slow device, so
//                                that a test can kill a capture mid-way without racing its end
//
// A failed creation or allocation does not reach the driver: nothing is created, as when the driver
// fails. VK_ERROR_DEVICE_LOST is sticky, as a real loss is: the failing call and every later
// submit, wait, query read and present still run in the driver (so the work the application
// submitted really finishes and validation's view stays true) but return VK_ERROR_DEVICE_LOST.
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace {

struct Fault {
    std::string function;
    uint64_t call = 0;
    VkResult result = VK_SUCCESS;
};

struct State {
    std::mutex mutex;
    std::optional<Fault> fault;
    bool lost = false;
    std::map<std::string, uint64_t> calls;
    std::string calls_file;
    VkDeviceSize heap_limit = 0;
    unsigned long submit_delay_ms = 0;
    PFN_vkGetInstanceProcAddr next_gipa = nullptr;
    PFN_vkGetDeviceProcAddr next_gdpa = nullptr;
    PFN_vkDestroyInstance next_destroy_instance = nullptr;
    PFN_vkDestroyDevice next_destroy_device = nullptr;
    PFN_vkGetPhysicalDeviceMemoryProperties next_memory_properties = nullptr;
};

State& state() {
    static State s;
    return s;
}

constexpr std::pair<const char*, VkResult> kResults[] = {
    {"VK_ERROR_DEVICE_LOST", VK_ERROR_DEVICE_LOST},
    {"VK_ERROR_OUT_OF_HOST_MEMORY", VK_ERROR_OUT_OF_HOST_MEMORY},
    {"VK_ERROR_OUT_OF_DEVICE_MEMORY", VK_ERROR_OUT_OF_DEVICE_MEMORY},
    {"VK_ERROR_INITIALIZATION_FAILED", VK_ERROR_INITIALIZATION_FAILED},
    {"VK_ERROR_SURFACE_LOST_KHR", VK_ERROR_SURFACE_LOST_KHR},
    {"VK_ERROR_OUT_OF_DATE_KHR", VK_ERROR_OUT_OF_DATE_KHR},
    {"VK_ERROR_TOO_MANY_OBJECTS", VK_ERROR_TOO_MANY_OBJECTS},
    {"VK_ERROR_MEMORY_MAP_FAILED", VK_ERROR_MEMORY_MAP_FAILED},
};

const char* result_name(VkResult r) {
    for (const auto& [name, value] : kResults) {
        if (value == r) {
            return name;
        }
    }
    return "?";
}

/// Reads VKSHADE_FAULT and friends; false (with a message) when VKSHADE_FAULT is malformed.
bool configure(State& s) {
    if (const char* file = std::getenv("VKSHADE_FAULT_CALLS")) {
        s.calls_file = file;
    }
    if (const char* mb = std::getenv("VKSHADE_FAULT_HEAP_MB")) {
        s.heap_limit = VkDeviceSize{std::strtoull(mb, nullptr, 10)} << 20;
    }
    if (const char* ms = std::getenv("VKSHADE_FAULT_SUBMIT_DELAY_MS")) {
        s.submit_delay_ms = std::strtoul(ms, nullptr, 10);
    }
    const char* spec = std::getenv("VKSHADE_FAULT");
    if (spec == nullptr || *spec == '\0') {
        return true;
    }
    const std::string text = spec;
    const size_t at = text.find('@');
    const size_t eq = text.find('=', at == std::string::npos ? 0 : at);
    Fault f;
    if (at != std::string::npos && eq != std::string::npos) {
        f.function = text.substr(0, at);
        f.call = std::strtoull(text.substr(at + 1, eq - at - 1).c_str(), nullptr, 10);
        const std::string result = text.substr(eq + 1);
        for (const auto& [name, value] : kResults) {
            if (result == name) {
                f.result = value;
            }
        }
    }
    if (f.function.empty() || f.call == 0 || f.result == VK_SUCCESS) {
        std::fprintf(
            stderr,
            "VK_LAYER_VKSHADE_fault: VKSHADE_FAULT=%s: expected FUNCTION@CALL=VK_ERROR_...\n",
            spec);
        return false;
    }
    s.fault = f;
    return true;
}

/// The functions a device loss keeps failing: the ones that wait on or hand work to the device.
bool fails_after_loss(const char* name) {
    static constexpr const char* kNames[] = {
        "vkQueueSubmit",    "vkWaitForFences",       "vkDeviceWaitIdle",      "vkQueueWaitIdle",
        "vkGetFenceStatus", "vkGetQueryPoolResults", "vkAcquireNextImageKHR", "vkQueuePresentKHR"};
    return std::any_of(std::begin(kNames), std::end(kNames),
                       [&](const char* n) { return std::strcmp(n, name) == 0; });
}

/// Counts a call of `name` and decides its fate: std::nullopt to pass it through untouched, or the
/// result to return, with `call_down` saying whether the driver still runs the call.
std::optional<VkResult> decide(const char* name, bool& call_down) {
    State& s = state();
    // Set once at instance creation, before any submit; slept outside the lock.
    if (s.submit_delay_ms != 0 && std::strcmp(name, "vkQueueSubmit") == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(s.submit_delay_ms));
    }
    const std::lock_guard lock(s.mutex);
    const uint64_t n = ++s.calls[name];
    const bool is_work = fails_after_loss(name);
    if (s.lost && is_work) {
        call_down = true;
        return VK_ERROR_DEVICE_LOST;
    }
    if (!s.fault || s.fault->call != n || s.fault->function != name) {
        return std::nullopt;
    }
    std::fprintf(stderr, "VK_LAYER_VKSHADE_fault: call %llu of %s returns %s\n",
                 static_cast<unsigned long long>(n), name, result_name(s.fault->result));
    if (s.fault->result == VK_ERROR_DEVICE_LOST) {
        s.lost = true;
        call_down = is_work;
    } else {
        call_down = false;
    }
    return s.fault->result;
}

void write_calls(const State& s) {
    if (s.calls_file.empty()) {
        return;
    }
    if (std::FILE* f = std::fopen(s.calls_file.c_str(), "w")) {
        for (const auto& [name, count] : s.calls) {
            std::fprintf(f, "%s %llu\n", name.c_str(), static_cast<unsigned long long>(count));
        }
        std::fclose(f);
    }
}

// ---- the hooked functions: one wrapper per VkResult-returning function, from its prototype ----

template <typename F>
struct Hook;

template <typename... A>
struct Hook<VkResult(A...)> {
    template <typename Tag>
    static VKAPI_ATTR VkResult VKAPI_CALL call(A... args) {
        bool call_down = true;
        if (const auto forced = decide(Tag::kName, call_down)) {
            if (call_down) {
                (void)Tag::next(args...);  // the work happens; only its result is replaced
            }
            return *forced;
        }
        return Tag::next(args...);
    }
};

enum class Level { kInstance, kDevice };

struct HookEntry {
    const char* name;
    Level level;
    PFN_vkVoidFunction hook;
    PFN_vkVoidFunction* next;
};

#define VKSHADE_HOOK(fn)                          \
    struct Tag_##fn {                             \
        static constexpr const char* kName = #fn; \
        static inline PFN_##fn next = nullptr;    \
    };
#define VKSHADE_ENTRY(fn, level)                                                           \
    HookEntry {                                                                            \
#fn, Level::level,                                                                 \
            reinterpret_cast < PFN_vkVoidFunction>(&Hook <decltype(fn)>::call <Tag_##fn>), \
            reinterpret_cast < PFN_vkVoidFunction*>(&Tag_##fn::next)                       \
    }

#define VKSHADE_INSTANCE_HOOKS(X)                \
    X(vkEnumeratePhysicalDevices)                \
    X(vkCreateDebugUtilsMessengerEXT)            \
    X(vkGetPhysicalDeviceImageFormatProperties)  \
    X(vkGetPhysicalDeviceSurfaceSupportKHR)      \
    X(vkGetPhysicalDeviceSurfaceCapabilitiesKHR) \
    X(vkGetPhysicalDeviceSurfaceFormatsKHR)      \
    X(vkGetPhysicalDeviceSurfacePresentModesKHR)

#define VKSHADE_DEVICE_HOOKS(X)       \
    X(vkAllocateCommandBuffers)       \
    X(vkAllocateDescriptorSets)       \
    X(vkAllocateMemory)               \
    X(vkBeginCommandBuffer)           \
    X(vkBindBufferMemory)             \
    X(vkBindImageMemory)              \
    X(vkCreateBuffer)                 \
    X(vkCreateCommandPool)            \
    X(vkCreateDescriptorPool)         \
    X(vkCreateDescriptorSetLayout)    \
    X(vkCreateFence)                  \
    X(vkCreateFramebuffer)            \
    X(vkCreateGraphicsPipelines)      \
    X(vkCreateImage)                  \
    X(vkCreateImageView)              \
    X(vkCreatePipelineCache)          \
    X(vkCreatePipelineLayout)         \
    X(vkCreateQueryPool)              \
    X(vkCreateRenderPass)             \
    X(vkCreateSampler)                \
    X(vkCreateSemaphore)              \
    X(vkCreateShaderModule)           \
    X(vkCreateSwapchainKHR)           \
    X(vkDeviceWaitIdle)               \
    X(vkEndCommandBuffer)             \
    X(vkFlushMappedMemoryRanges)      \
    X(vkGetFenceStatus)               \
    X(vkGetPipelineCacheData)         \
    X(vkGetQueryPoolResults)          \
    X(vkGetSwapchainImagesKHR)        \
    X(vkInvalidateMappedMemoryRanges) \
    X(vkMapMemory)                    \
    X(vkQueuePresentKHR)              \
    X(vkQueueSubmit)                  \
    X(vkQueueWaitIdle)                \
    X(vkResetCommandBuffer)           \
    X(vkResetCommandPool)             \
    X(vkResetDescriptorPool)          \
    X(vkResetFences)                  \
    X(vkWaitForFences)                \
    X(vkAcquireNextImageKHR)

VKSHADE_INSTANCE_HOOKS(VKSHADE_HOOK)
VKSHADE_DEVICE_HOOKS(VKSHADE_HOOK)

#define VKSHADE_INSTANCE_ENTRY(fn) VKSHADE_ENTRY(fn, kInstance),
#define VKSHADE_DEVICE_ENTRY(fn) VKSHADE_ENTRY(fn, kDevice),

const HookEntry kHooks[] = {VKSHADE_INSTANCE_HOOKS(VKSHADE_INSTANCE_ENTRY)
                                VKSHADE_DEVICE_HOOKS(VKSHADE_DEVICE_ENTRY)};

const HookEntry* find_hook(const char* name) {
    for (const HookEntry& e : kHooks) {
        if (std::strcmp(e.name, name) == 0) {
            return &e;
        }
    }
    return nullptr;
}

// ---- the layer's own entry points ----

VKAPI_ATTR void VKAPI_CALL fault_GetPhysicalDeviceMemoryProperties(
    VkPhysicalDevice physical, VkPhysicalDeviceMemoryProperties* properties) {
    State& s = state();
    s.next_memory_properties(physical, properties);
    if (s.heap_limit != 0) {
        for (uint32_t i = 0; i < properties->memoryHeapCount; ++i) {
            properties->memoryHeaps[i].size =
                std::min(properties->memoryHeaps[i].size, s.heap_limit);
        }
    }
}

/// The loader's link to the next layer in a create-info chain (the VK_LAYER_LINK_INFO entry).
template <typename Link>
Link* find_link(const void* next, VkStructureType type) {
    auto* link = static_cast<Link*>(const_cast<void*>(next));
    while (link != nullptr && !(link->sType == type && link->function == VK_LAYER_LINK_INFO)) {
        link = static_cast<Link*>(const_cast<void*>(link->pNext));
    }
    return link;
}

VKAPI_ATTR VkResult VKAPI_CALL fault_CreateInstance(const VkInstanceCreateInfo* info,
                                                    const VkAllocationCallbacks* allocator,
                                                    VkInstance* instance) {
    auto* link = find_link<VkLayerInstanceCreateInfo>(
        info->pNext, VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO);
    if (link == nullptr) {
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    const PFN_vkGetInstanceProcAddr gipa = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;

    State& s = state();
    if (!configure(s)) {
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    bool call_down = false;
    if (const auto forced = decide("vkCreateInstance", call_down)) {
        return *forced;
    }
    const auto create =
        reinterpret_cast<PFN_vkCreateInstance>(gipa(VK_NULL_HANDLE, "vkCreateInstance"));
    const VkResult r = create(info, allocator, instance);
    if (r != VK_SUCCESS) {
        return r;
    }
    s.next_gipa = gipa;
    s.next_destroy_instance =
        reinterpret_cast<PFN_vkDestroyInstance>(gipa(*instance, "vkDestroyInstance"));
    s.next_memory_properties = reinterpret_cast<PFN_vkGetPhysicalDeviceMemoryProperties>(
        gipa(*instance, "vkGetPhysicalDeviceMemoryProperties"));
    for (const HookEntry& e : kHooks) {
        if (e.level == Level::kInstance) {
            *e.next = gipa(*instance, e.name);
        }
    }
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL fault_DestroyInstance(VkInstance instance,
                                                 const VkAllocationCallbacks* allocator) {
    State& s = state();
    write_calls(s);
    s.next_destroy_instance(instance, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL fault_CreateDevice(VkPhysicalDevice physical,
                                                  const VkDeviceCreateInfo* info,
                                                  const VkAllocationCallbacks* allocator,
                                                  VkDevice* device) {
    auto* link = find_link<VkLayerDeviceCreateInfo>(info->pNext,
                                                    VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO);
    if (link == nullptr) {
        return VK_ERROR_INITIALIZATION_FAILED;
    }
    const PFN_vkGetInstanceProcAddr gipa = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    const PFN_vkGetDeviceProcAddr gdpa = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;

    bool call_down = false;
    if (const auto forced = decide("vkCreateDevice", call_down)) {
        return *forced;
    }
    const auto create =
        reinterpret_cast<PFN_vkCreateDevice>(gipa(VK_NULL_HANDLE, "vkCreateDevice"));
    const VkResult r = create(physical, info, allocator, device);
    if (r != VK_SUCCESS) {
        return r;
    }
    State& s = state();
    s.next_gdpa = gdpa;
    s.next_destroy_device = reinterpret_cast<PFN_vkDestroyDevice>(gdpa(*device, "vkDestroyDevice"));
    for (const HookEntry& e : kHooks) {
        if (e.level == Level::kDevice) {
            *e.next = gdpa(*device, e.name);
        }
    }
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL fault_DestroyDevice(VkDevice device,
                                               const VkAllocationCallbacks* allocator) {
    state().next_destroy_device(device, allocator);
}

}  // namespace

extern "C" {

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkshade_fault_GetDeviceProcAddr(VkDevice device,
                                                                         const char* name);

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkshade_fault_GetInstanceProcAddr(VkInstance instance,
                                                                           const char* name) {
    const auto own = [&](const char* n, auto fn) {
        return std::strcmp(name, n) == 0 ? reinterpret_cast<PFN_vkVoidFunction>(fn) : nullptr;
    };
    for (PFN_vkVoidFunction f :
         {own("vkGetInstanceProcAddr", &vkshade_fault_GetInstanceProcAddr),
          own("vkGetDeviceProcAddr", &vkshade_fault_GetDeviceProcAddr),
          own("vkCreateInstance", &fault_CreateInstance),
          own("vkDestroyInstance", &fault_DestroyInstance),
          own("vkCreateDevice", &fault_CreateDevice), own("vkDestroyDevice", &fault_DestroyDevice),
          own("vkGetPhysicalDeviceMemoryProperties", &fault_GetPhysicalDeviceMemoryProperties)}) {
        if (f != nullptr) {
            return f;
        }
    }
    if (const HookEntry* e = find_hook(name); e != nullptr && *e->next != nullptr) {
        return e->hook;
    }
    const State& s = state();
    return s.next_gipa != nullptr ? s.next_gipa(instance, name) : nullptr;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkshade_fault_GetDeviceProcAddr(VkDevice device,
                                                                         const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) {
        return reinterpret_cast<PFN_vkVoidFunction>(&vkshade_fault_GetDeviceProcAddr);
    }
    if (std::strcmp(name, "vkDestroyDevice") == 0) {
        return reinterpret_cast<PFN_vkVoidFunction>(&fault_DestroyDevice);
    }
    if (const HookEntry* e = find_hook(name);
        e != nullptr && e->level == Level::kDevice && *e->next != nullptr) {
        return e->hook;
    }
    const State& s = state();
    return s.next_gdpa != nullptr ? s.next_gdpa(device, name) : nullptr;
}

}  // extern "C"
