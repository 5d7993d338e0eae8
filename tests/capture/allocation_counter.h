// tests/capture/allocation_counter.h — counts every C++ heap allocation in the test process.
//
// allocation_counter.cpp replaces the global operator new and delete (all forms) for the whole
// vkshade_capture_tests executable, and with it for every C++ library in the process: vkshade's
// code, libstdc++ (std::string, std::vector, std::filesystem), nlohmann::json. Snapshots taken
// between frames show whether the capture path allocates per frame.
#pragma once

#include <cstdint>

namespace vkshade_test {

struct AllocationCounts {
    uint64_t news = 0;     ///< operator new calls so far
    uint64_t deletes = 0;  ///< operator delete calls (of non-null pointers) so far
    uint64_t live() const { return news - deletes; }
};

AllocationCounts allocation_counts();

}  // namespace vkshade_test
