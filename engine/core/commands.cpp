// engine/core/commands.cpp — command buffers, fences, semaphores, bounded waits.
#include "engine/core/commands.h"

namespace engine {

Result<VkCommandBuffer> allocate_command_buffer(const Context& context) {
    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = context.command_pool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateCommandBuffers(context.device(), &alloc, &cmd); r != VK_SUCCESS) {
        return vk_fail("vkAllocateCommandBuffers", r);
    }
    return cmd;
}

Result<FenceHandle> create_fence(VkDevice device, bool signaled) {
    VkFenceCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    info.flags = signaled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
    VkFence fence = VK_NULL_HANDLE;
    if (VkResult r = vkCreateFence(device, &info, nullptr, &fence); r != VK_SUCCESS) {
        return vk_fail("vkCreateFence", r);
    }
    return FenceHandle(device, fence);
}

Result<SemaphoreHandle> create_semaphore(VkDevice device) {
    VkSemaphoreCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore semaphore = VK_NULL_HANDLE;
    if (VkResult r = vkCreateSemaphore(device, &info, nullptr, &semaphore); r != VK_SUCCESS) {
        return vk_fail("vkCreateSemaphore", r);
    }
    return SemaphoreHandle(device, semaphore);
}

Result<void> wait_for_fences(VkDevice device, std::span<const VkFence> fences, const char* call) {
    if (fences.empty()) {
        return {};
    }
    const VkResult r = vkWaitForFences(device, static_cast<uint32_t>(fences.size()), fences.data(),
                                       VK_TRUE, kGpuTimeoutNs);
    if (r == VK_TIMEOUT) {
        return fail(Error::Kind::kVulkan, "a frame did not finish within 60 s (vkWaitForFences)",
                    r);
    }
    if (r != VK_SUCCESS) {
        return vk_fail(call, r);
    }
    return {};
}

}  // namespace engine
