// engine/core/buffer.h — a VkBuffer with its own memory, and the memory-type choice for each use.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

/// Where a buffer's memory lives, which decides the memory type.
enum class MemoryUse {
    kDeviceLocal,  ///< GPU-only (vertex/index data, filled through a staging copy)
    kUpload,       ///< host-visible + coherent, persistently mapped (uniforms, staging)
    kReadback,     ///< host-visible, cached where possible (read-back of images), mapped
};

class Buffer {
  public:
    /// Creates a buffer of `size` bytes (> 0) for `usage` in memory suited to `use`.
    static Result<Buffer> create(const Context& context, VkDeviceSize size,
                                 VkBufferUsageFlags usage, MemoryUse use);

    /// A device-local buffer holding `bytes`, filled through a staging buffer (waits).
    static Result<Buffer> create_with_data(const Context& context, std::span<const std::byte> bytes,
                                           VkBufferUsageFlags usage);

    Buffer() = default;

    VkBuffer get() const { return buffer_.get(); }
    /// Whether this holds a buffer (a default-constructed or moved-from one does not).
    explicit operator bool() const { return static_cast<bool>(buffer_); }
    VkDeviceSize size() const { return size_; }
    /// The mapped pointer (kUpload, kReadback), or nullptr.
    void* mapped() const { return mapped_; }
    /// Makes device writes visible to the host for non-coherent read-back memory.
    Result<void> invalidate() const;
    /// Records the barrier that makes the transfer writes recorded before it (a copy into this
    /// buffer) available to the host once the submission's fence has signalled: the fence wait
    /// alone does not.
    void record_transfer_to_host(VkCommandBuffer cmd) const;

  private:
    VkDevice device_ = VK_NULL_HANDLE;
    MemoryHandle memory_;  // declared first: the buffer is destroyed before its memory is freed
    BufferHandle buffer_;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;  // unmapped implicitly when memory_ is freed
    bool coherent_ = true;
};

}  // namespace engine
