// tests/unit/test_command_edge.cpp — a subcommand's edge (app/common/command.h run_at_edge): its
// exit code passes through, an error is one line with its kind's exit code, and whatever escapes
// the command is one line and exit code 1, never std::terminate.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

#include "app/common/command.h"

namespace {

using engine::Result;

struct Ended {
    int code;
    std::string err;
};

template <typename Body>
Ended run(const std::string& input, Body body) {
    testing::internal::CaptureStderr();
    const int code = app::run_at_edge("compare", input, body);
    return {code, testing::internal::GetCapturedStderr()};
}

TEST(CommandEdge, TheCommandsExitCodePassesThroughAndAnErrorIsItsLine) {
    const Ended three = run("a.png", []() -> Result<int> { return 3; });
    EXPECT_EQ(three.code, 3);
    EXPECT_EQ(three.err, "");
    const Ended refused = run("a.png", []() -> Result<int> {
        return engine::invalid_input("--size: must be WxH, got 'x'");
    });
    EXPECT_EQ(refused.code, 2) << "bad input";
    EXPECT_EQ(refused.err, "vkshade: error: --size: must be WxH, got 'x'\n");
}

TEST(CommandEdge, WhatEscapesTheCommandIsOneLineAndExitCode1) {
    const Ended memory = run("big.png", []() -> Result<int> { throw std::bad_alloc(); });
    EXPECT_EQ(memory.code, 1);
    EXPECT_EQ(memory.err, "vkshade: error: compare: out of memory (big.png)\n");
    const Ended no_input = run("", []() -> Result<int> { throw std::bad_alloc(); });
    EXPECT_EQ(no_input.err, "vkshade: error: compare: out of memory\n");
    const Ended library =
        run("a.png", []() -> Result<int> { throw std::runtime_error("basic_string::_M_create"); });
    EXPECT_EQ(library.code, 1);
    EXPECT_EQ(library.err, "vkshade: error: compare: basic_string::_M_create\n");
    const Ended anything = run("a.png", []() -> Result<int> { throw 7; });
    EXPECT_EQ(anything.code, 1);
    EXPECT_EQ(anything.err, "vkshade: error: compare: an unknown internal error\n");
}

}  // namespace
