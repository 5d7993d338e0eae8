// app/cli/subcommands.cpp — the list of subcommands and the list of exit codes
// (app/cli/subcommands.h).
#include "app/cli/subcommands.h"

#include <algorithm>
#include <array>

namespace app {
namespace {

constexpr std::array kSubcommands = {
    SubcommandInfo{"report", "the accuracy report: Gouraud's error against mesh size and GPU time"},
    SubcommandInfo{"compare", "check an image against the scene vkshade renders (3: a mismatch)"},
    SubcommandInfo{"bench", "the performance table: frame times over sizes, meshes and modes"},
    SubcommandInfo{"merge", "put the shards of a capture (--shard I/N) back together"},
    SubcommandInfo{"figures",
                   "the lecture figures (each term alone, factor pairs) and their sheet"},
    SubcommandInfo{"probe", "explain one pixel: its normal, L, V, R and terms, GPU and reference"},
    SubcommandInfo{"help", "vkshade help [SUBCOMMAND]: this text, or SUBCOMMAND's --help"},
};

constexpr std::array kExitCodes = {
    ExitCodeInfo{0, "success"},
    ExitCodeInfo{1, "no Vulkan device, no display for the viewer, a Vulkan or I/O failure"},
    ExitCodeInfo{2, "bad input: a flag, value, file or path refused (nothing written)"},
    ExitCodeInfo{3, "compare: the image does not match; report: an extreme case failed"},
    ExitCodeInfo{130, "a capture stopped by SIGINT (finished frames kept; --resume continues)"},
    ExitCodeInfo{143, "a capture stopped by SIGTERM (as for 130)"},
};

std::string padded(std::string_view text, size_t width) {
    std::string out(text);
    out.resize(std::max(width, text.size() + 1), ' ');
    return out;
}

}  // namespace

std::span<const SubcommandInfo> subcommands() {
    return kSubcommands;
}

std::span<const ExitCodeInfo> exit_codes() {
    return kExitCodes;
}

std::string main_help_footer() {
    std::string text = "Subcommands (vkshade SUBCOMMAND --help, or vkshade help SUBCOMMAND):\n";
    for (const SubcommandInfo& s : kSubcommands) {
        text += "  " + padded(s.name, 10) + std::string(s.summary) + "\n";
    }
    text += "\nExit codes (every command; man vkshade, EXIT STATUS):\n";
    for (const ExitCodeInfo& e : kExitCodes) {
        text += "  " + padded(std::to_string(e.code), 6) + std::string(e.meaning) + "\n";
    }
    return text;
}

std::string help_command_usage() {
    std::string text =
        "usage: vkshade help [SUBCOMMAND]\n"
        "  without SUBCOMMAND: vkshade --help; with one: the same text as vkshade SUBCOMMAND "
        "--help\n  SUBCOMMAND is one of:";
    for (const SubcommandInfo& s : kSubcommands) {
        text += " " + std::string(s.name);
    }
    return text + "\n";
}

}  // namespace app
