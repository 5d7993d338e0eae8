// app/common/command.h — what every vkshade command does at its end: one error line on stderr and
// the exit code the error's kind means (README "Exit codes"); and what a subcommand does before it
// runs (a parse error or --help ends it).
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "engine/core/context.h"
#include "engine/core/error.h"

namespace app {

/// 2 for bad input (kInvalidInput), 1 for everything else (no device, Vulkan, I/O).
int exit_code(const engine::Error& error);

/// Prints "vkshade: error: MESSAGE" as one line (control characters escaped: a file name with a
/// newline must not split it) and returns exit_code(error).
int report_error(const engine::Error& error);

/// A subcommand's start: when parsing its options failed, the error reported (report_error's exit
/// code); when `help_text(options)` is not null (--help), that text on stdout and 0; otherwise
/// nullopt, and the command runs.
template <typename Options, typename HelpText>
std::optional<int> exit_before_running(const engine::Result<Options>& options, HelpText help_text) {
    if (!options) {
        return report_error(options.error());
    }
    if (const char* text = help_text(*options); text != nullptr) {
        std::fputs(text, stdout);
        return 0;
    }
    return std::nullopt;
}

/// A command's last check under --validation: 1, with an error line, when the layer reported any
/// message; 0 when it reported none or `validation` is off.
int validation_exit_code(bool validation, const engine::ValidationCounts& counts);

/// "vkshade ARG ARG...": the command as typed, for the records a command writes. argv[0] is the
/// subcommand's name ("report"), not the program.
std::string command_line(int argc, const char* const* argv);

}  // namespace app
