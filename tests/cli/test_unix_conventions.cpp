// tests/cli/test_unix_conventions.cpp — vkshade reads like a Unix tool: --version, `vkshade help
// [SUBCOMMAND]`, --help listing the subcommands and the exit codes, and --scene finding the
// installed sample scenes by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

using RunResult = vkshade_test::RunOutput;

RunResult run_vkshade(const std::vector<std::string>& args) {
    return vkshade_test::run_child(VKSHADE_BINARY, args, vkshade_test::test_dir("unix"));
}

bool is_version_number(const std::string& text) {
    // MAJOR.MINOR.PATCH, as project(VERSION) has it
    return std::ranges::count(text, '.') == 2 &&
           std::ranges::all_of(text, [](char c) { return c == '.' || (c >= '0' && c <= '9'); }) &&
           !text.starts_with(".") && text.find("..") == std::string::npos;
}

TEST(UnixConventions, VersionPrintsTheProjectVersionAndTheGitRevisionOfACheckout) {
    const RunResult r = run_vkshade({"--version"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    ASSERT_TRUE(r.out.starts_with("vkshade ")) << r.out;
    ASSERT_TRUE(r.out.ends_with("\n")) << r.out;
    EXPECT_EQ(std::ranges::count(r.out, '\n'), 1) << r.out;
    const std::string rest = r.out.substr(8, r.out.size() - 9);
    const std::string number = rest.substr(0, rest.find(' '));
    EXPECT_TRUE(is_version_number(number)) << r.out;
    EXPECT_EQ(number, VKSHADE_PROJECT_VERSION) << "project(vkshade VERSION ...) in CMakeLists.txt";
    const std::string tail = rest.substr(number.size());
    if (VKSHADE_SOURCE_IS_CHECKOUT == 0) {
        EXPECT_EQ(tail, "") << "a tree without .git has no revision to show: " << r.out;
        return;
    }
    // A checkout: "(git 1a2b3c4d5e6f)" or "(git 1a2b3c4d5e6f-dirty)". (The script's tarball case
    // is also the ctest entry git_revision_without_a_checkout.)
    ASSERT_TRUE(tail.starts_with(" (git ") && tail.ends_with(")")) << r.out;
    const std::string revision = tail.substr(6, tail.size() - 7);
    const std::string hex = revision.substr(0, revision.find('-'));
    EXPECT_EQ(hex.size(), 12u) << r.out;
    EXPECT_TRUE(std::ranges::all_of(hex, [](char c) {
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
    })) << r.out;
    EXPECT_TRUE(revision == hex || revision == hex + "-dirty") << r.out;
}

TEST(UnixConventions, VersionWinsOverOtherFlagsAsHelpDoes) {
    const RunResult r = run_vkshade({"--frames", "3", "--version"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.starts_with("vkshade ")) << r.out;
}

TEST(UnixConventions, HelpListsEverySubcommandWithOneLineAndTheExitCodes) {
    const RunResult r = run_vkshade({"--help"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* name : {"report", "compare", "bench", "merge", "figures", "help"}) {
        const std::string line_start = std::string("\n  ") + name + " ";
        const size_t at = r.out.find(line_start);
        ASSERT_NE(at, std::string::npos) << name << " has no line in:\n" << r.out;
        const size_t end = r.out.find('\n', at + 1);
        EXPECT_GT(end - at, line_start.size() + 10) << name << ": a summary follows the name";
    }
    EXPECT_NE(r.out.find("--version"), std::string::npos);
    const size_t codes = r.out.find("Exit codes");
    ASSERT_NE(codes, std::string::npos) << r.out;
    for (const char* code : {"\n  0 ", "\n  1 ", "\n  2 ", "\n  3 ", "\n  130 ", "\n  143 "}) {
        EXPECT_NE(r.out.find(code, codes), std::string::npos) << code;
    }
}

TEST(UnixConventions, HelpWithoutASubcommandIsDashDashHelp) {
    const RunResult help = run_vkshade({"help"});
    const RunResult dash = run_vkshade({"--help"});
    ASSERT_EQ(help.exit_code, 0) << help.err;
    EXPECT_EQ(help.out, dash.out);
}

TEST(UnixConventions, HelpSubcommandIsTheSameTextAsSubcommandDashDashHelp) {
    for (const char* name : {"report", "compare", "bench", "merge", "figures"}) {
        const RunResult help = run_vkshade({"help", name});
        const RunResult dash = run_vkshade({name, "--help"});
        ASSERT_EQ(help.exit_code, 0) << name << ": " << help.err;
        ASSERT_EQ(dash.exit_code, 0) << name << ": " << dash.err;
        EXPECT_FALSE(help.out.empty()) << name;
        EXPECT_EQ(help.out, dash.out) << name;
        EXPECT_NE(help.out.find(name), std::string::npos) << name << ": its usage names it";
    }
    const RunResult usage = run_vkshade({"help", "help"});
    ASSERT_EQ(usage.exit_code, 0) << usage.err;
    EXPECT_TRUE(usage.out.starts_with("usage: vkshade help [SUBCOMMAND]")) << usage.out;
}

TEST(UnixConventions, HelpRefusesAnUnknownSubcommandInOneLineWithExitCode2) {
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"help", "render"}, {"help", "--frames"}, {"help", "report", "compare"}}) {
        const RunResult r = run_vkshade(args);
        EXPECT_EQ(r.exit_code, 2) << args[1];
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_TRUE(r.err.starts_with("vkshade: error: help: ")) << r.err;
        EXPECT_EQ(std::ranges::count(r.err, '\n'), 1) << r.err;
        EXPECT_NE(r.err.find("'" + args.back() + "'"), std::string::npos) << r.err;
    }
}

TEST(ErrorLines, RawInvalidBytesAreEscaped) {
    const RunResult r = run_vkshade({"--frames", "1", "--shininess", "\xff\xfe"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "vkshade: error: --shininess: '\\xff\\xfe' is not a number\n");
}

TEST(ErrorLines, ReportAndBenchRefuseAnOutTheyCannotWriteWithExitCode2BeforeRunning) {
    const std::string dir = vkshade_test::test_dir("unix").string();
    // /proc/x: access(2) tells root it may write /proc; creating anything there fails.
    const std::vector<std::vector<std::string>> runs = {
        {"report", "--quick", "--out", "/proc/vkshade_report"},
        {"report", "--quick", "--out", VKSHADE_BINARY},  // a file, not a folder
        {"bench", "--quick", "--out", "/proc/vkshade_bench.json"},
        {"bench", "--quick", "--out", dir + "/no_such_folder/bench.json"}};
    for (const std::vector<std::string>& args : runs) {
        const RunResult r = run_vkshade(args);
        EXPECT_EQ(r.exit_code, 2) << args[0] << " " << args[3] << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << "refused before measuring: " << r.out;
        EXPECT_TRUE(r.err.starts_with("vkshade: error: --out " + args[3] + ": ")) << r.err;
        EXPECT_EQ(std::ranges::count(r.err, '\n'), 1) << r.err;
    }
}

}  // namespace
