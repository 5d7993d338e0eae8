// engine/core/context.cpp — device choice, queue and command pool on the instance that
// engine/core/instance.cpp creates; teardown in reverse.
#include "engine/core/context.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdio>
#include <cstring>

#include "engine/core/device.h"
#include "engine/core/instance.h"
#include "engine/core/vk_function.h"

namespace engine {

namespace {

DeviceInfo describe(VkPhysicalDevice device, uint32_t index) {
    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(device, &props);
    DeviceInfo info;
    info.index = index;
    info.name = props.deviceName;
    info.type = props.deviceType;
    info.api_version = props.apiVersion;
    info.driver_version = props.driverVersion;
    info.max_image_dimension_2d = props.limits.maxImageDimension2D;
    info.timestamp_period_ns = props.limits.timestampPeriod;
    if (props.apiVersion >= VK_API_VERSION_1_2) {
        VkPhysicalDeviceDriverProperties driver{};
        driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
        VkPhysicalDeviceProperties2 props2{};
        props2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
        props2.pNext = &driver;
        vkGetPhysicalDeviceProperties2(device, &props2);
        info.driver_name = driver.driverName;
        info.driver_info = driver.driverInfo;
    }
    return info;
}

Result<std::vector<VkPhysicalDevice>> physical_devices(VkInstance instance) {
    uint32_t count = 0;
    if (VkResult r = vkEnumeratePhysicalDevices(instance, &count, nullptr); r != VK_SUCCESS) {
        return vk_fail("vkEnumeratePhysicalDevices", r);
    }
    std::vector<VkPhysicalDevice> devices(count);
    if (VkResult r = vkEnumeratePhysicalDevices(instance, &count, devices.data());
        r != VK_SUCCESS && r != VK_INCOMPLETE) {
        return vk_fail("vkEnumeratePhysicalDevices", r);
    }
    devices.resize(count);
    return devices;
}

std::optional<uint32_t> pick_queue_family(VkPhysicalDevice device, const ContextOptions& options) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (uint32_t i = 0; i < count; ++i) {
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0) {
            continue;
        }
        if (options.queue_filter && !options.queue_filter(device, i)) {
            continue;
        }
        return i;
    }
    return std::nullopt;
}

int type_rank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 3;
        default:
            return 4;
    }
}

struct Choice {
    VkPhysicalDevice device = VK_NULL_HANDLE;
    uint32_t index = 0;
    uint32_t family = 0;
};

Result<Choice> choose_device(VkInstance instance, const ContextOptions& options) {
    const auto listed = physical_devices(instance);
    if (!listed) {
        return std::unexpected(listed.error());
    }
    const std::vector<VkPhysicalDevice>& devices = *listed;
    if (devices.empty()) {
        return fail(Error::Kind::kNoDevice,
                    "no Vulkan device found; install mesa-vulkan-drivers for the CPU driver "
                    "lavapipe");
    }
    if (options.gpu_index) {
        const uint32_t i = *options.gpu_index;
        if (i >= devices.size()) {
            return fail_input(Param::kGpu,
                              "there is no device " + std::to_string(i) + " (there are " +
                                  std::to_string(devices.size()) + ", numbered from 0)",
                              double(devices.size() - 1));
        }
        const auto family = pick_queue_family(devices[i], options);
        if (!family) {
            return fail_input(Param::kGpu, "device " + std::to_string(i) + " ('" +
                                               describe(devices[i], i).name +
                                               "') has no suitable graphics queue");
        }
        return Choice{devices[i], i, *family};
    }
    std::optional<Choice> best;
    int best_rank = 99;
    for (uint32_t i = 0; i < devices.size(); ++i) {
        const auto family = pick_queue_family(devices[i], options);
        const int rank = type_rank(describe(devices[i], i).type);
        if (family && rank < best_rank) {
            best = Choice{devices[i], i, *family};
            best_rank = rank;
        }
    }
    if (!best) {
        return fail(Error::Kind::kNoDevice, "no Vulkan device with a suitable graphics queue");
    }
    return *best;
}

/// The messenger that counts (and prints) the validation layer's messages into `counter`.
Result<VkDebugUtilsMessengerEXT> create_messenger(VkInstance instance, MessageCounter* counter) {
    VkDebugUtilsMessengerCreateInfoEXT info = messenger_info(counter);
    const auto create = VkFunction<PFN_vkCreateDebugUtilsMessengerEXT>::load(
        instance, "vkCreateDebugUtilsMessengerEXT");
    if (!create) {
        return fail(Error::Kind::kVulkan, "vkCreateDebugUtilsMessengerEXT is not available");
    }
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    if (VkResult r = create(instance, &info, nullptr, &messenger); r != VK_SUCCESS) {
        return vk_fail("vkCreateDebugUtilsMessengerEXT", r);
    }
    return messenger;
}

/// The device with one queue of `family`, and VK_KHR_swapchain when `swapchain`.

}  // namespace

struct Context::State {
    // Declared in creation order; the destructor below tears down in reverse.
    std::unique_ptr<MessageCounter> counter = std::make_unique<MessageCounter>();
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    DeviceInfo info;
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory{};
    VkDevice device = VK_NULL_HANDLE;
    uint32_t family = 0;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool pool = VK_NULL_HANDLE;
    std::vector<std::string> device_extensions;  // what vkCreateDevice enabled

    ~State() {
        if (device != VK_NULL_HANDLE) {
            // Teardown: nothing is left to report a lost device to, and destroying is allowed
            // after a loss, so the result only decides nothing.
            (void)vkDeviceWaitIdle(device);
            if (pool != VK_NULL_HANDLE) {
                vkDestroyCommandPool(device, pool, nullptr);
            }
            vkDestroyDevice(device, nullptr);
        }
        if (messenger != VK_NULL_HANDLE) {
            const auto destroy = VkFunction<PFN_vkDestroyDebugUtilsMessengerEXT>::load(
                instance, "vkDestroyDebugUtilsMessengerEXT");
            if (destroy) {
                destroy(instance, messenger, nullptr);
            }
        }
        if (instance != VK_NULL_HANDLE) {
            vkDestroyInstance(instance, nullptr);
        }
    }
};

Result<Context> Context::create(const ContextOptions& options) {
    auto state = std::make_unique<State>();
    state->counter->print = options.print_messages;
    state->counter->observer = options.on_message;
    auto instance = create_instance(options, state->counter.get());
    if (!instance) {
        return std::unexpected(instance.error());
    }
    state->instance = *instance;
    if (options.validation) {
        auto messenger = create_messenger(state->instance, state->counter.get());
        if (!messenger) {
            return std::unexpected(messenger.error());
        }
        state->messenger = *messenger;
    }
    auto choice = choose_device(state->instance, options);
    if (!choice) {
        return std::unexpected(choice.error());
    }
    state->physical = choice->device;
    state->family = choice->family;
    state->info = describe(choice->device, choice->index);
    vkGetPhysicalDeviceProperties(state->physical, &state->properties);
    vkGetPhysicalDeviceMemoryProperties(state->physical, &state->memory);

    state->device_extensions = device_extensions_to_enable(state->physical, options.swapchain,
                                                           options.optional_device_extensions);
    auto device = create_device(state->physical, state->family, state->device_extensions);
    if (!device) {
        return std::unexpected(device.error());
    }
    state->device = *device;
    vkGetDeviceQueue(state->device, state->family, 0, &state->queue);

    // Timestamps are only meaningful where the queue family reports valid bits.
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(state->physical, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(state->physical, &count, families.data());
    if (families[state->family].timestampValidBits == 0) {
        state->info.timestamp_period_ns = 0.0f;
    }

    VkCommandPoolCreateInfo pool_info{};
    pool_info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = state->family;
    if (VkResult r = vkCreateCommandPool(state->device, &pool_info, nullptr, &state->pool);
        r != VK_SUCCESS) {
        return vk_fail("vkCreateCommandPool", r);
    }
    return Context(std::move(state));
}

Result<std::vector<DeviceInfo>> Context::list_devices() {
    MessageCounter counter;
    auto instance = create_instance(ContextOptions{}, &counter);
    if (!instance) {
        return std::unexpected(instance.error());
    }
    std::vector<DeviceInfo> infos;
    const auto devices = physical_devices(*instance);
    for (uint32_t i = 0; devices && i < devices->size(); ++i) {
        infos.push_back(describe((*devices)[i], i));
    }
    vkDestroyInstance(*instance, nullptr);
    if (!devices) {
        return std::unexpected(devices.error());
    }
    if (infos.empty()) {
        return fail(Error::Kind::kNoDevice,
                    "no Vulkan device found; install mesa-vulkan-drivers for the CPU driver "
                    "lavapipe");
    }
    return infos;
}

Context::Context(std::unique_ptr<State> state) : state_(std::move(state)) {}
Context::Context(Context&&) noexcept = default;
Context& Context::operator=(Context&&) noexcept = default;
Context::~Context() = default;

VkInstance Context::instance() const {
    return state_->instance;
}
VkPhysicalDevice Context::physical_device() const {
    return state_->physical;
}
VkDevice Context::device() const {
    return state_->device;
}
VkQueue Context::queue() const {
    return state_->queue;
}
uint32_t Context::queue_family() const {
    return state_->family;
}
VkCommandPool Context::command_pool() const {
    return state_->pool;
}
const DeviceInfo& Context::device_info() const {
    return state_->info;
}
const VkPhysicalDeviceLimits& Context::limits() const {
    return state_->properties.limits;
}
ValidationCounts Context::validation_counts() const {
    return state_->counter->counts;
}

bool Context::device_extension_enabled(std::string_view name) const {
    return std::find(state_->device_extensions.begin(), state_->device_extensions.end(), name) !=
           state_->device_extensions.end();
}

VkDeviceSize Context::heap_bytes_of_type(uint32_t type) const {
    return state_->memory.memoryHeaps[state_->memory.memoryTypes[type].heapIndex].size;
}

Context::Heap Context::largest_heap_with(VkMemoryPropertyFlags flags) const {
    Heap best;
    for (uint32_t i = 0; i < state_->memory.memoryTypeCount; ++i) {
        const VkMemoryType& t = state_->memory.memoryTypes[i];
        const VkDeviceSize bytes = state_->memory.memoryHeaps[t.heapIndex].size;
        if ((t.propertyFlags & flags) == flags && bytes > best.bytes) {
            best = {t.heapIndex, bytes};
        }
    }
    return best;
}

std::optional<uint32_t> Context::find_memory_type(uint32_t type_bits,
                                                  VkMemoryPropertyFlags required,
                                                  VkMemoryPropertyFlags preferred) const {
    std::optional<uint32_t> fallback;
    for (uint32_t i = 0; i < state_->memory.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags flags = state_->memory.memoryTypes[i].propertyFlags;
        if ((type_bits & (1u << i)) == 0 || (flags & required) != required) {
            continue;
        }
        if ((flags & preferred) == preferred) {
            return i;
        }
        if (!fallback) {
            fallback = i;
        }
    }
    return fallback;
}

Result<void> Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const {
    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = state_->pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateCommandBuffers(state_->device, &alloc, &cmd); r != VK_SUCCESS) {
        return vk_fail("vkAllocateCommandBuffers", r);
    }
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    // The first call that fails is the one named; the buffer is freed on every path.
    const char* failed = "vkBeginCommandBuffer (one-time commands)";
    VkResult r = vkBeginCommandBuffer(cmd, &begin);
    if (r == VK_SUCCESS) {
        record(cmd);
        failed = "vkEndCommandBuffer (one-time commands)";
        r = vkEndCommandBuffer(cmd);
    }
    if (r == VK_SUCCESS) {
        VkSubmitInfo submit{};
        submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        failed = "vkQueueSubmit (one-time commands)";
        r = vkQueueSubmit(state_->queue, 1, &submit, VK_NULL_HANDLE);
    }
    if (r == VK_SUCCESS) {
        failed = "vkQueueWaitIdle (one-time commands)";
        r = vkQueueWaitIdle(state_->queue);
    }
    if (r != VK_SUCCESS) {
        // After a failed submit or wait the buffer may still be pending (a lost device, too, may
        // still run it); the queue drains in finite time before it is freed. The first error is
        // the one reported.
        (void)vkQueueWaitIdle(state_->queue);
    }
    vkFreeCommandBuffers(state_->device, state_->pool, 1, &cmd);
    if (r != VK_SUCCESS) {
        return vk_fail(failed, r);
    }
    return {};
}

const char* to_string(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return "cpu";
        default:
            return "other";
    }
}

std::string version_string(uint32_t version) {
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
           std::to_string(VK_API_VERSION_MINOR(version)) + "." +
           std::to_string(VK_API_VERSION_PATCH(version));
}

}  // namespace engine
