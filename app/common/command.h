// app/common/command.h — what every vkshade command does at its end: one error line on stderr and
// the exit code the error's kind means (README "Exit codes"); and what a subcommand does before it
// runs (a parse error or --help ends it).
#pragma once

#include <cstdio>
#include <exception>
#include <new>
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

/// A subcommand's edge: runs `body`, which returns the exit code or an error (reported as
/// report_error does), and makes whatever escapes it (a failed allocation, a library's exception)
/// one line "vkshade: error: NAME: out of memory[ (INPUT)]" or "NAME: WHAT" and exit code 1, never
/// std::terminate. `input` names what the command was reading, for the out-of-memory line.
template <typename Body>
int run_at_edge(const std::string& name, const std::string& input, Body body) {
    const auto internal = [&](const std::string& what) {
        return report_error(engine::fail(engine::Error::Kind::kIo, name + ": " + what).error());
    };
    try {
        const engine::Result<int> code = body();
        return code ? *code : report_error(code.error());
    } catch (const std::bad_alloc&) {
        return internal("out of memory" + (input.empty() ? std::string() : " (" + input + ")"));
    } catch (const std::exception& e) {
        return internal(e.what());
    } catch (...) {
        return internal("an unknown internal error");
    }
}

/// A command's last check under --validation: 1, with an error line, when the layer reported any
/// message; 0 when it reported none or `validation` is off.
int validation_exit_code(bool validation, const engine::ValidationCounts& counts);

/// "vkshade ARG ARG...": the command as typed, for the records a command writes. argv[0] is the
/// subcommand's name ("report"), not the program.
std::string command_line(int argc, const char* const* argv);

}  // namespace app
