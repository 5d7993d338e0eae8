// engine/core/memory.h — device memory for one buffer or image: the memory-type choice, the check
// against the heap's size, and the allocation.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

struct Allocation {
    MemoryHandle memory;
    VkMemoryPropertyFlags flags = 0;  ///< the chosen type's properties (HOST_COHERENT, ...)
};

/// Memory for `requirements` in a type with all of `required` and, where one exists, `preferred`.
/// A size beyond the whole heap of that type is refused without asking the driver (it can never
/// succeed). `what` names the resource in errors: "vkAllocateMemory (image) failed: ...".
Result<Allocation> allocate_memory(const Context& context, const VkMemoryRequirements& requirements,
                                   VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred,
                                   const char* what);

}  // namespace engine
