// tests/support/scene_flags.h — the scene a list of command-line flags describes, through the
// same parser as vkshade's.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/options.h"
#include "engine/scene/scene_params.h"

namespace vkshade_test {

/// The scene `flags` describe, through the same parser as vkshade's (a parse error fails the test
/// and gives the default scene).
inline engine::SceneParams scene_of(const std::vector<std::string>& flags) {
    std::vector<const char*> argv{"vkshade"};
    for (const std::string& f : flags) {
        argv.push_back(f.c_str());
    }
    auto options = app::parse_options(static_cast<int>(argv.size()), argv.data());
    EXPECT_TRUE(options.has_value()) << options.error().message;
    return options ? options->scene : engine::SceneParams{};
}

}  // namespace vkshade_test
