// app/capture/memory_limit.cpp — the memory limits a capture runs under (memory_limit.h).
#include "app/capture/memory_limit.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "app/capture/capture.h"
#include "engine/scene/mesh_size.h"

namespace app {
namespace {

constexpr uint64_t kMiB = uint64_t{1} << 20;

// A one-frame 64x48 capture on lavapipe (Mesa 22.3, 2 CPUs) worked in 8 runs out of 8 under
// `ulimit -v` of 512 MiB, and failed in most runs between 330 and 500 MiB (glibc then still maps
// a 64 MiB arena per busy thread, and LLVM's next mapping fails); each lavapipe thread reserves
// more (its stack, its arena): 64 MiB per thread over a base of 384 MiB covers the measured runs.
constexpr uint64_t kBaseAddressSpace = 384 * kMiB;
constexpr uint64_t kAddressSpacePerThread = 64 * kMiB;
// Its peak resident memory was 84 MiB (capture.json's summary.peak_rss_mib).
constexpr uint64_t kBaseResident = 128 * kMiB;
// llvmpipe starts at most this many threads (LP_MAX_THREADS in Mesa 22.3).
constexpr unsigned kMaxLavapipeThreads = 32;

/// The host memory the frames and the mesh take: each frame slot's render target, read-back and
/// encode buffers, and a generated mesh twice (made on the host, then in lavapipe's device
/// memory, which is host memory too).
uint64_t frames_and_mesh_bytes(const Options& options) {
    const uint64_t frame = uint64_t{options.scene.width} * options.scene.height * 4;
    uint64_t bytes = frame * 3 * (capture_frame_slots() + 1);
    if (const auto mesh = engine::generated_mesh_size(options.scene.mesh)) {
        bytes += 2 * mesh->device_bytes();
    }
    return bytes;
}

/// A cgroup memory file's limit; std::nullopt for "max", v1's "no limit" (close to 2^63) or an
/// unreadable file.
std::optional<uint64_t> read_limit(const std::string& path) {
    std::ifstream in(path);
    std::string text;
    if (!(in >> text) || text == "max") {
        return std::nullopt;
    }
    char* end = nullptr;
    const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
    if (end == text.c_str() || value >= (uint64_t{1} << 62)) {
        return std::nullopt;
    }
    return value;
}

std::string mebibytes(uint64_t bytes) {
    return std::to_string((bytes + kMiB / 2) / kMiB) + " MiB";
}

std::string frame_size(const Options& options) {
    return std::to_string(options.scene.width) + "x" + std::to_string(options.scene.height);
}

}  // namespace

unsigned lavapipe_threads() {
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    if (const char* set = std::getenv("LP_NUM_THREADS"); set != nullptr && *set != '\0') {
        threads = static_cast<unsigned>(std::strtoul(set, nullptr, 10));
    }
    return std::clamp(threads, 1u, kMaxLavapipeThreads);
}

std::optional<MemoryLimit> address_space_limit() {
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) {
        return std::nullopt;
    }
    return MemoryLimit{static_cast<uint64_t>(limit.rlim_cur), "ulimit -v"};
}

std::optional<MemoryLimit> cgroup_memory_limit(const std::string& cgroup_root) {
    std::ifstream cgroups("/proc/self/cgroup");
    std::string line;
    std::optional<MemoryLimit> lowest;
    while (std::getline(cgroups, line)) {
        // "0::/path" (v2), or "N:memory:/path" / "N:cpu,memory:/path" (v1).
        const size_t first = line.find(':');
        const size_t second = line.find(':', first + 1);
        if (first == std::string::npos || second == std::string::npos) {
            continue;
        }
        const std::string controllers = "," + line.substr(first + 1, second - first - 1) + ",";
        std::string dir;
        std::string file;
        if (controllers == ",,") {
            dir = cgroup_root;
            file = "memory.max";
        } else if (controllers.find(",memory,") != std::string::npos) {
            dir = cgroup_root + "/memory";
            file = "memory.limit_in_bytes";
        } else {
            continue;
        }
        // The process's own cgroup and each ancestor: a parent's limit binds its children too.
        std::string path = line.substr(second + 1);
        while (true) {
            const std::string limit_file = dir + (path == "/" ? "" : path) + "/" + file;
            if (const auto bytes = read_limit(limit_file);
                bytes && (!lowest || *bytes < lowest->bytes)) {
                lowest = MemoryLimit{*bytes, limit_file};
            }
            if (path.empty() || path == "/") {
                break;
            }
            path = path.substr(0, std::max<size_t>(1, path.rfind('/')));
        }
    }
    return lowest;
}

uint64_t address_space_needed(const Options& options, unsigned threads) {
    return kBaseAddressSpace + kAddressSpacePerThread * threads + frames_and_mesh_bytes(options);
}

uint64_t resident_needed(const Options& options) {
    return kBaseResident + frames_and_mesh_bytes(options);
}

engine::Result<void> check_memory_limits(const Options& options,
                                         const std::optional<MemoryLimit>& address_space,
                                         const std::optional<MemoryLimit>& cgroup,
                                         unsigned threads) {
    if (address_space) {
        if (const uint64_t need = address_space_needed(options, threads);
            address_space->bytes < need) {
            return engine::fail(engine::Error::Kind::kInvalidInput,
                                address_space->source + ": the address-space limit is " +
                                    mebibytes(address_space->bytes) + "; a capture of " +
                                    frame_size(options) + " frames needs about " + mebibytes(need) +
                                    " (lavapipe's LLVM and its " + std::to_string(threads) +
                                    " threads reserve most of it; docs/robustness.md)");
        }
    }
    if (cgroup) {
        if (const uint64_t need = resident_needed(options); cgroup->bytes < need) {
            return engine::fail(engine::Error::Kind::kInvalidInput,
                                cgroup->source + ": the cgroup's memory limit is " +
                                    mebibytes(cgroup->bytes) + "; a capture of " +
                                    frame_size(options) + " frames needs about " + mebibytes(need) +
                                    " (docs/robustness.md)");
        }
    }
    return {};
}

engine::Result<void> check_memory_limits(const Options& options) {
    return check_memory_limits(options, address_space_limit(), cgroup_memory_limit(),
                               lavapipe_threads());
}

}  // namespace app
