// app/common/command.h — what every vkshade command does at its end: one error line on stderr and
// the exit code the error's kind means (README "Exit codes").
#pragma once

#include <string>

#include "engine/core/error.h"

namespace app {

/// 2 for bad input (kInvalidInput), 1 for everything else (no device, Vulkan, I/O).
int exit_code(const engine::Error& error);

/// Prints "vkshade: error: MESSAGE" as one line (control characters escaped: a file name with a
/// newline must not split it) and returns exit_code(error).
int report_error(const engine::Error& error);

/// "vkshade ARG ARG...": the command as typed, for the records a command writes. argv[0] is the
/// subcommand's name ("report"), not the program.
std::string command_line(int argc, const char* const* argv);

}  // namespace app
