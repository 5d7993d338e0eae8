// tests/compare/test_compare_axes.cpp — `vkshade compare` takes the reflection model, the shading
// frequency and the specular tint as scene flags: the CPU reference of each choice matches with
// the same flags and is a mismatch against the defaults.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/compare/compare_run.h"

namespace vkshade_test {
namespace {

TEST(CompareAxes, EachChoiceMatchesWithItsFlagsAndNotWithoutThem) {
    const std::vector<std::string> scene =
        kLampScene + std::vector<std::string>{"--mesh", "sphere", "--size", "400x300"};
    const struct {
        const char* name;
        std::vector<std::string> flags;
    } choices[] = {{"blinn-phong", {"--lighting", "blinn-phong"}},
                   {"flat", {"--shading", "flat"}},
                   {"light-tint", {"--specular-tint", "light"}}};
    for (const auto& choice : choices) {
        const std::vector<std::string> flags = scene + choice.flags;
        const fs::path image = save(reference_png(flags), std::string(choice.name) + ".png");
        const Outcome same = compare(image, flags, std::string(choice.name) + "_same");
        EXPECT_EQ(same.exit_code, 0) << choice.name << ": " << same.line << same.err;
        const Outcome other = compare(image, scene, std::string(choice.name) + "_default");
        EXPECT_EQ(other.exit_code, 3) << choice.name << ": " << other.line << other.err;
        EXPECT_EQ(other.record["result"], "mismatch") << choice.name;
    }
}

}  // namespace
}  // namespace vkshade_test
