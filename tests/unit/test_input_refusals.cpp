// tests/unit/test_input_refusals.cpp — inputs that said too little (issue 26.6): error lines send
// the terminal no raw invalid bytes, and --scene / --save-scene refuse an empty, blank or repeated
// file name with a line that names the flag.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "app/cli/options.h"
#include "app/common/text.h"

namespace {

engine::Result<app::Options> parse(std::initializer_list<const char*> args) {
    std::vector<const char*> argv = {"vkshade"};
    argv.insert(argv.end(), args.begin(), args.end());
    return app::parse_options(static_cast<int>(argv.size()), argv.data());
}

void expect_refused(std::initializer_list<const char*> args, const std::string& message) {
    const auto result = parse(args);
    ASSERT_FALSE(result.has_value()) << "accepted";
    EXPECT_EQ(result.error().kind, engine::Error::Kind::kInvalidInput);
    EXPECT_EQ(result.error().message, message);
}

TEST(OneLine, EscapesBytesThatAreNotUtf8AndKeepsThoseThatAre) {
    EXPECT_EQ(app::one_line("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82"),
              "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82")
        << "two-, three- and four-byte characters pass";
    EXPECT_EQ(app::one_line("a\xff"
                            "b\xfe"),
              "a\\xffb\\xfe");
    EXPECT_EQ(app::one_line("\xc3"), "\\xc3") << "a sequence cut short";
    EXPECT_EQ(app::one_line("\xc0\xaf"), "\\xc0\\xaf") << "an overlong '/'";
    EXPECT_EQ(app::one_line("\xed\xa0\x80"), "\\xed\\xa0\\x80") << "a UTF-16 surrogate";
    EXPECT_EQ(app::one_line("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80") << "above U+10FFFF";
    EXPECT_EQ(app::one_line("\xc2\x9b"
                            "31m"),
              "\\xc2\\x9b31m")
        << "C1 CSI starts an escape";
    EXPECT_EQ(app::one_line("a\nb\x1b[1m"), "a\\x0ab\\x1b[1m") << "C0 controls, as before";
}

TEST(SceneFileFlags, AnEmptyOrBlankNameIsRefusedNamingTheFlag) {
    // `--scene "$SCENE"` with SCENE unset must not quietly render the default scene.
    expect_refused({"--scene", ""}, "--scene: the file name is empty");
    expect_refused({"--scene", " "}, "--scene: the file name is blank (' ')");
    expect_refused({"--save-scene", ""}, "--save-scene: the file name is empty");
}

TEST(SceneFileFlags, GivenTwiceSaysSoRatherThanMissingValue) {
    expect_refused({"--scene", "a.json", "--scene", "b.json"},
                   "--scene: given 2 times; it takes one file");
    expect_refused({"--save-scene", "a.json", "--save-scene=b.json"},
                   "--save-scene: given 2 times; it takes one file");
}

}  // namespace
