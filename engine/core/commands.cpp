// engine/core/commands.cpp — command buffers, fences, semaphores, timestamp queries, bounded waits.
#include "engine/core/commands.h"

#include <array>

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

Result<QueryPoolHandle> create_timestamp_queries(const Context& context, uint32_t count) {
    if (context.device_info().timestamp_period_ns <= 0.0f) {
        return QueryPoolHandle{};
    }
    VkQueryPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = count;
    VkQueryPool pool = VK_NULL_HANDLE;
    if (VkResult r = vkCreateQueryPool(context.device(), &info, nullptr, &pool); r != VK_SUCCESS) {
        return vk_fail("vkCreateQueryPool", r);
    }
    return QueryPoolHandle(context.device(), pool);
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

Result<std::optional<double>> read_timestamps_ms(const Context& context, VkQueryPool queries) {
    std::array<uint64_t, 2> stamps{};
    const VkResult r =
        vkGetQueryPoolResults(context.device(), queries, 0, 2, sizeof(stamps), stamps.data(),
                              sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
    // Timestamps are optional (a frame without them has no GPU time); a lost device or exhausted
    // memory is not.
    if (r == VK_NOT_READY) {
        return std::optional<double>{};
    }
    if (r != VK_SUCCESS) {
        return vk_fail("vkGetQueryPoolResults (frame timestamps)", r);
    }
    if (stamps[1] < stamps[0]) {
        return std::optional<double>{};
    }
    return std::optional<double>(double(stamps[1] - stamps[0]) *
                                 double(context.device_info().timestamp_period_ns) * 1e-6);
}

void record_timestamp_start(VkCommandBuffer cmd, VkQueryPool queries) {
    vkCmdResetQueryPool(cmd, queries, 0, 2);
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, queries, 0);
}

void record_timestamp_end(VkCommandBuffer cmd, VkQueryPool queries) {
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, queries, 1);
}

}  // namespace engine
