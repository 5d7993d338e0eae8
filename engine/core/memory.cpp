// engine/core/memory.cpp — memory-type choice and allocation (engine/core/memory.h).
#include "engine/core/memory.h"

#include <string>

namespace engine {

Result<Allocation> allocate_memory(const Context& context, const VkMemoryRequirements& requirements,
                                   VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                   const char* what) {
    const auto type = context.find_memory_type(requirements.memoryTypeBits, required, preferred);
    if (!type) {
        return fail(Error::Kind::kVulkan, "no memory type for " + std::string(what) + " of " +
                                              mebibytes(requirements.size));
    }
    const std::string call = "vkAllocateMemory (" + std::string(what) + ")";
    if (const VkDeviceSize heap = context.heap_bytes_of_type(*type); requirements.size > heap) {
        return fail(Error::Kind::kVulkan,
                    call +
                        " failed: VK_ERROR_OUT_OF_DEVICE_MEMORY: " + mebibytes(requirements.size) +
                        " is more than the device's whole " + mebibytes(heap) + " memory heap",
                    VK_ERROR_OUT_OF_DEVICE_MEMORY);
    }
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex = *type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateMemory(context.device(), &alloc, nullptr, &memory);
        r != VK_SUCCESS) {
        return vk_fail(call.c_str(), r);
    }
    VkPhysicalDeviceMemoryProperties props{};
    vkGetPhysicalDeviceMemoryProperties(context.physical_device(), &props);
    return Allocation{MemoryHandle(context.device(), memory),
                      props.memoryTypes[*type].propertyFlags};
}

}  // namespace engine
