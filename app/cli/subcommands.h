// app/cli/subcommands.h — what `vkshade --help`, `vkshade help`, the man page and the bash
// completion say about the subcommands and the exit codes: one list of each, so none can drift.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace app {

/// A subcommand: `vkshade NAME ...`, with the one line --help shows for it.
struct SubcommandInfo {
    std::string_view name;
    std::string_view summary;
};

/// An exit status and what it means, for every command.
struct ExitCodeInfo {
    int code;
    std::string_view meaning;
};

/// report, compare, bench, merge, figures, probe, help, in the order --help lists them.
std::span<const SubcommandInfo> subcommands();

/// Every exit status vkshade and its subcommands return (the one list; README points to it).
std::span<const ExitCodeInfo> exit_codes();

/// The end of `vkshade --help`: the subcommands with their line each, then the exit codes.
std::string main_help_footer();

/// `vkshade help --help`: the help subcommand's own usage.
std::string help_command_usage();

}  // namespace app
