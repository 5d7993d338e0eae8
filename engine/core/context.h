// engine/core/context.h — the Vulkan instance, the chosen device, its queue and command pool.
//
// The context outlives every other engine object. It optionally enables the Khronos validation
// layer with a debug messenger that prints each message and counts errors and warnings, so tests
// can assert that a run produced none.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/error.h"

namespace engine {

/// What the user sees in `--list-gpus` and capture.json.
struct DeviceInfo {
    uint32_t index = 0;  ///< position in vkEnumeratePhysicalDevices order (`--gpu N`)
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    std::string driver_name;  ///< VkPhysicalDeviceDriverProperties (Vulkan 1.2), else ""
    std::string driver_info;
    uint32_t api_version = 0;
    uint32_t driver_version = 0;
    uint32_t max_image_dimension_2d = 0;
    float timestamp_period_ns = 0.0f;  ///< 0 when the queue has no timestamps
};

const char* to_string(VkPhysicalDeviceType type);
/// "1.3.230"
std::string version_string(uint32_t version);

struct ContextOptions {
    bool validation = false;                  ///< enable VK_LAYER_KHRONOS_validation + messenger
    bool synchronization_validation = false;  ///< also the layer's synchronization checks
    std::optional<uint32_t> gpu_index;        ///< default: discrete, then integrated, virtual, CPU
    std::vector<std::string> instance_extensions;  ///< e.g. what GLFW needs for a surface
    bool swapchain = false;                        ///< enable VK_KHR_swapchain on the device
    /// Device extensions enabled where the chosen device has them (device_extension_enabled()).
    std::vector<std::string> optional_device_extensions;
    /// Chooses the queue family: default any graphics family; the viewer also asks for present.
    std::function<bool(VkPhysicalDevice, uint32_t family)> queue_filter;
    bool print_messages = true;  ///< print validation messages to stderr
    /// Called for every message the layer or the loader reports, also during vkCreateInstance,
    /// vkDestroyDevice (objects left alive) and vkDestroyInstance, when validation_counts() cannot
    /// be asked: a test that outlives the Context counts them here.
    std::function<void(bool error, std::string_view message)> on_message;
};

/// Messages the validation layer reported so far.
struct ValidationCounts {
    uint32_t errors = 0;
    uint32_t warnings = 0;
    uint32_t total() const { return errors + warnings; }
};

class Context {
  public:
    /// Creates instance, messenger, device and command pool. kNoDevice when Vulkan has no usable
    /// device; kInvalidInput for a `--gpu` index out of range or a missing validation layer.
    static Result<Context> create(const ContextOptions& options);

    /// Every physical device, for `--list-gpus` (creates a temporary instance).
    static Result<std::vector<DeviceInfo>> list_devices();

    Context(Context&&) noexcept;
    Context& operator=(Context&&) noexcept;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    ~Context();

    VkInstance instance() const;
    VkPhysicalDevice physical_device() const;
    VkDevice device() const;
    VkQueue queue() const;
    uint32_t queue_family() const;
    VkCommandPool command_pool() const;
    const DeviceInfo& device_info() const;
    const VkPhysicalDeviceLimits& limits() const;
    ValidationCounts validation_counts() const;
    /// Whether the device was created with `name` (VK_KHR_swapchain or one of
    /// ContextOptions::optional_device_extensions the device has).
    bool device_extension_enabled(std::string_view name) const;

    /// A memory type index allowed by `type_bits` with all of `required` flags, preferring one that
    /// also has `preferred`; nullopt when none fits.
    std::optional<uint32_t> find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                             VkMemoryPropertyFlags preferred = 0) const;
    /// The size of the heap that memory type `type` allocates from.
    VkDeviceSize heap_bytes_of_type(uint32_t type) const;
    /// The largest heap that has a memory type with all of `flags` (0 when none has): where
    /// allocations with those flags can go at most.
    struct Heap {
        uint32_t index = 0;
        VkDeviceSize bytes = 0;
    };
    Heap largest_heap_with(VkMemoryPropertyFlags flags) const;

    /// Records `record` into a one-time command buffer, submits it and waits (uploads, set-up).
    Result<void> submit_and_wait(const std::function<void(VkCommandBuffer)>& record) const;

  private:
    struct State;
    explicit Context(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

}  // namespace engine
