// tests/unit/test_json_text.cpp — no JSON write throws, and UTF-8 is checked exactly (issue 13.3).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "app/common/json_text.h"

namespace {

const std::string kLatin1Path = "/models/caf\xe9.obj";  // é in Latin-1: not UTF-8

TEST(JsonText, WritesAStringThatIsNotUtf8WithoutThrowing) {
    const nlohmann::json doc = {{"obj_path", kLatin1Path}};
    EXPECT_THROW((void)doc.dump(), nlohmann::json::type_error) << "what every dump used to do";
    std::string text;
    EXPECT_NO_THROW(text = app::json_text(doc, 2));
    EXPECT_NE(text.find("/models/caf"), std::string::npos) << text;
    EXPECT_TRUE(app::is_utf8(text)) << "the bad byte became U+FFFD";
}

TEST(JsonText, IsUtf8AcceptsWellFormedTextOnly) {
    EXPECT_TRUE(app::is_utf8(""));
    EXPECT_TRUE(app::is_utf8("plain ascii"));
    EXPECT_TRUE(app::is_utf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));  // é € 😀
    EXPECT_FALSE(app::is_utf8(kLatin1Path));
    EXPECT_FALSE(app::is_utf8("\xc0\xaf"));          // overlong '/'
    EXPECT_FALSE(app::is_utf8("\xed\xa0\x80"));      // a surrogate, U+D800
    EXPECT_FALSE(app::is_utf8("\xf4\x90\x80\x80"));  // above U+10FFFF
    EXPECT_FALSE(app::is_utf8("\xe2\x82"));          // cut short
    EXPECT_FALSE(app::is_utf8("\x80"));              // a lone continuation byte
}

TEST(JsonText, Utf8OrEscapedKeepsGoodTextAndEscapesBadBytes) {
    EXPECT_EQ(app::utf8_or_escaped("caf\xc3\xa9"), "caf\xc3\xa9");
    EXPECT_EQ(app::utf8_or_escaped(kLatin1Path), "/models/caf\\xE9.obj");
    EXPECT_TRUE(app::is_utf8(app::utf8_or_escaped("\xff\xfe\xc3")));
}

}  // namespace
