// tests/support/test_dir.h — a folder of its own for each test: ctest runs the tests in parallel
// processes, so two tests must never write into the same place.
//
// Include it where VKSHADE_TEST_OUTPUT_DIR is defined (tests/CMakeLists.txt sets one per test
// executable, under the build folder).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace vkshade_test {

/// "Suite_Name" of the running test; '/' (in parameterised tests' names) becomes '_'. The
/// synchronization-validation entries (VKSHADE_SYNC_VALIDATION=1) run the same tests again, in
/// parallel with the plain ones: their folders end in "_sync", so neither removes the other's
/// files (it did: a viewer test's jwm lost its log folder and never started).
inline std::string test_id() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string id = std::string(info->test_suite_name()) + "_" + info->name();
    std::ranges::replace(id, '/', '_');
    const char* sync = std::getenv("VKSHADE_SYNC_VALIDATION");
    if (sync != nullptr && std::string(sync) == "1") {
        id += "_sync";
    }
    return id;
}

#ifdef VKSHADE_TEST_OUTPUT_DIR
/// VKSHADE_TEST_OUTPUT_DIR[/group]/test_id(), created if missing; what an earlier run left stays.
inline std::filesystem::path test_dir(const std::string& group = "") {
    const std::filesystem::path dir =
        std::filesystem::path(VKSHADE_TEST_OUTPUT_DIR) / group / test_id();
    std::filesystem::create_directories(dir);
    return dir;
}

/// test_dir()/name with whatever an earlier run left there removed, and not created: a fresh
/// --out folder, for the tests that check what a run writes into it.
inline std::filesystem::path fresh_dir(const std::string& name) {
    const std::filesystem::path dir = test_dir() / name;
    std::filesystem::remove_all(dir);
    return dir;
}
#endif

}  // namespace vkshade_test
