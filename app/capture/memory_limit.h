// app/capture/memory_limit.h — whether a capture fits the memory limits it runs under, checked
// before the Vulkan device is opened.
//
// Under `ulimit -v` (RLIMIT_AS) lavapipe's LLVM compiler threads fail to map memory and the
// process aborts with std::bad_alloc thrown in a driver thread, which vkshade cannot catch. So
// the limits are read up front: RLIMIT_AS, and the memory.max (cgroup v2) or
// memory.limit_in_bytes (v1) of the process's cgroup and its ancestors, and a capture that cannot
// fit is refused with one line naming the limit and the estimate. The estimates are what a
// minimal lavapipe capture was measured to need (docs/robustness.md says how), plus its frames.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "app/cli/options.h"
#include "engine/core/error.h"

namespace app {

/// A memory limit in bytes, and what set it ("ulimit -v", or the cgroup file's path).
struct MemoryLimit {
    uint64_t bytes = 0;
    std::string source;
};

/// RLIMIT_AS's soft limit; std::nullopt when unlimited.
std::optional<MemoryLimit> address_space_limit();

/// The smallest memory.max / memory.limit_in_bytes of this process's cgroup and its ancestors,
/// as /proc/self/cgroup names them under `cgroup_root`; std::nullopt when none is set.
std::optional<MemoryLimit> cgroup_memory_limit(const std::string& cgroup_root = "/sys/fs/cgroup");

/// The address space and the resident memory a capture of `options` needs, in bytes, with
/// `threads` lavapipe threads.
uint64_t address_space_needed(const Options& options, unsigned threads);
uint64_t resident_needed(const Options& options);

/// lavapipe's thread count: LP_NUM_THREADS, or the machine's CPUs (not the affinity mask), at
/// most llvmpipe's 32.
unsigned lavapipe_threads();

/// kInvalidInput, one line naming the limit and the estimate, when a capture of `options` with
/// `threads` lavapipe threads cannot fit `address_space` or `cgroup`.
engine::Result<void> check_memory_limits(const Options& options,
                                         const std::optional<MemoryLimit>& address_space,
                                         const std::optional<MemoryLimit>& cgroup,
                                         unsigned threads);
/// The same with this process's limits and lavapipe_threads().
engine::Result<void> check_memory_limits(const Options& options);

}  // namespace app
