// engine/core/buffer.cpp — buffers, memory-type choice and staging uploads.
#include "engine/core/buffer.h"

#include <cstring>
#include <utility>

#include "engine/core/memory.h"

namespace engine {

namespace {

struct MemoryFlags {
    VkMemoryPropertyFlags required;
    VkMemoryPropertyFlags preferred;
};

MemoryFlags flags_for(MemoryUse use) {
    switch (use) {
        case MemoryUse::kDeviceLocal:
            return {VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0};
        case MemoryUse::kUpload:
            return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, 0};
        case MemoryUse::kReadback:
            // Cached memory makes the CPU's reads of a read-back fast; uncached reads on discrete
            // GPUs are an order of magnitude slower.
            return {VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT, VK_MEMORY_PROPERTY_HOST_CACHED_BIT};
    }
    return {0, 0};
}

}  // namespace

Result<Buffer> Buffer::create(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage,
                              MemoryUse use) {
    VkDevice device = context.device();
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer raw = VK_NULL_HANDLE;
    if (VkResult r = vkCreateBuffer(device, &info, nullptr, &raw); r != VK_SUCCESS) {
        return vk_fail("vkCreateBuffer", r);
    }
    Buffer buffer;
    buffer.device_ = device;
    buffer.buffer_ = BufferHandle(device, raw);
    buffer.size_ = size;

    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(device, raw, &req);
    const MemoryFlags flags = flags_for(use);
    auto allocation = allocate_memory(context, req, flags.required, flags.preferred, "buffer");
    if (!allocation) {
        return std::unexpected(allocation.error());
    }
    const VkDeviceMemory memory = allocation->memory.get();
    buffer.memory_ = std::move(allocation->memory);
    buffer.coherent_ = (allocation->flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    if (VkResult r = vkBindBufferMemory(device, raw, memory, 0); r != VK_SUCCESS) {
        return vk_fail("vkBindBufferMemory", r);
    }
    if (use != MemoryUse::kDeviceLocal) {
        if (VkResult r = vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &buffer.mapped_);
            r != VK_SUCCESS) {
            return vk_fail("vkMapMemory", r);
        }
    }
    return buffer;
}

Result<Buffer> Buffer::create_with_data(const Context& context, std::span<const std::byte> bytes,
                                        VkBufferUsageFlags usage) {
    auto staging =
        create(context, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::kUpload);
    if (!staging) {
        return std::unexpected(staging.error());
    }
    std::memcpy(staging->mapped(), bytes.data(), bytes.size());
    auto buffer = create(context, bytes.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         MemoryUse::kDeviceLocal);
    if (!buffer) {
        return std::unexpected(buffer.error());
    }
    auto done = context.submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, 0, bytes.size()};
        vkCmdCopyBuffer(cmd, staging->get(), buffer->get(), 1, &region);
        // Waiting for the queue orders later submissions after the copy, but only a barrier
        // makes the transfer's writes visible to the vertex-input reads.
        VkMemoryBarrier barrier{};
        barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
        barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        barrier.dstAccessMask = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_INDEX_READ_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT,
                             VK_PIPELINE_STAGE_VERTEX_INPUT_BIT, 0, 1, &barrier, 0, nullptr, 0,
                             nullptr);
    });
    if (!done) {
        return std::unexpected(done.error());
    }
    return buffer;
}

Result<void> Buffer::invalidate() const {
    if (coherent_ || mapped_ == nullptr) {
        return {};
    }
    VkMappedMemoryRange range{};
    range.sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE;
    range.memory = memory_.get();
    range.offset = 0;
    range.size = VK_WHOLE_SIZE;
    if (VkResult r = vkInvalidateMappedMemoryRanges(device_, 1, &range); r != VK_SUCCESS) {
        return vk_fail("vkInvalidateMappedMemoryRanges", r);
    }
    return {};
}

void Buffer::record_transfer_to_host(VkCommandBuffer cmd) const {
    VkBufferMemoryBarrier barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = buffer_.get();
    barrier.offset = 0;
    barrier.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                         nullptr, 1, &barrier, 0, nullptr);
}

}  // namespace engine
