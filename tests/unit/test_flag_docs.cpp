// tests/unit/test_flag_docs.cpp — what is generated from the flag table says what --help says: the
// man page lists every flag, its value and default; the completion offers every flag and exactly
// the values each enumerated flag accepts; the subcommands and exit codes come from one list.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/completion.h"
#include "app/cli/flag_docs.h"
#include "app/cli/man_page.h"
#include "app/cli/options.h"
#include "app/cli/subcommands.h"

namespace {

using app::FlagDoc;
using app::PathValue;

const FlagDoc* find_doc(const std::vector<FlagDoc>& docs, const std::string& name) {
    for (const FlagDoc& doc : docs) {
        if (doc.name == name) {
            return &doc;
        }
    }
    return nullptr;
}

TEST(FlagDocs, ListEveryFlagOfHelpWithItsValueAndDefault) {
    const std::vector<FlagDoc> docs = app::flag_docs();
    const std::string help = app::main_help_text();
    ASSERT_GT(docs.size(), 50u) << "the whole table";
    for (const FlagDoc& doc : docs) {
        EXPECT_NE(help.find(doc.name), std::string::npos) << doc.name;
        EXPECT_FALSE(doc.help.empty()) << doc.name;
    }
    const FlagDoc* shading = find_doc(docs, "--shading");
    ASSERT_NE(shading, nullptr);
    EXPECT_EQ(shading->value_name, "phong|gouraud|flat");
    EXPECT_EQ(shading->default_text, "phong");
    EXPECT_EQ(shading->group, "Mesh");
    const FlagDoc* srgb = find_doc(docs, "--srgb");
    ASSERT_NE(srgb, nullptr);
    EXPECT_TRUE(srgb->value_name.empty()) << "a switch takes no value";
    for (const char* name : {"--help", "--version", "--scene", "--save-scene", "--list-gpus"}) {
        EXPECT_NE(find_doc(docs, name), nullptr) << name;
    }
}

TEST(FlagDocs, EveryEnumeratedValueIsOneTheParserAccepts) {
    int enumerated = 0;
    for (const FlagDoc& doc : app::flag_docs()) {
        for (const std::string& choice : app::value_choices(doc.value_name)) {
            const std::vector<const char*> argv = {"vkshade", doc.name.c_str(), choice.c_str()};
            const auto parsed = app::parse_options(static_cast<int>(argv.size()), argv.data());
            EXPECT_TRUE(parsed.has_value())
                << doc.name << " " << choice << ": " << parsed.error().message;
            ++enumerated;
        }
    }
    EXPECT_GE(enumerated, 25) << "shading, mesh, format, view, vsync, present, normals, ...";
}

TEST(FlagDocs, ValueNamesGiveChoicesAndPaths) {
    EXPECT_EQ(app::value_choices("png|ppm|none"), (std::vector<std::string>{"png", "ppm", "none"}));
    EXPECT_EQ(app::value_choices("cube|sphere|FILE.obj"),
              (std::vector<std::string>{"cube", "sphere"}));
    EXPECT_TRUE(app::value_choices("X,Y,Z|S").empty());
    EXPECT_TRUE(app::value_choices("N").empty());
    EXPECT_EQ(app::path_value("DIR").kind, PathValue::Kind::kDir);
    EXPECT_EQ(app::path_value("FILE").kind, PathValue::Kind::kFile);
    EXPECT_EQ(app::path_value("FILE").extension, "");
    EXPECT_EQ(app::path_value("cube|FILE.obj").extension, "obj");
    EXPECT_EQ(app::path_value("WxH").kind, PathValue::Kind::kNone);
}

TEST(ManPage, HasEveryFlagEscapedForRoffWithItsDefault) {
    const std::string page = app::man_page();
    ASSERT_TRUE(page.starts_with(".TH VKSHADE 1 ")) << page.substr(0, 80);
    for (const FlagDoc& doc : app::flag_docs()) {
        EXPECT_NE(page.find("\\fB" + app::roff_escape(doc.name) + "\\fR"), std::string::npos)
            << doc.name;
    }
    EXPECT_NE(page.find("\\fB\\-\\-shininess\\fR \\fIN\\fR\nspecular exponent"), std::string::npos);
    EXPECT_NE(page.find("(default: 32)"), std::string::npos);
    for (const char* section : {".SH NAME", ".SH SYNOPSIS", ".SH OPTIONS", ".SS Mesh",
                                ".SH SUBCOMMANDS", ".SH EXIT STATUS", ".SH FILES"}) {
        EXPECT_NE(page.find(std::string("\n") + section + "\n"), std::string::npos) << section;
    }
    for (const app::ExitCodeInfo& e : app::exit_codes()) {
        EXPECT_NE(page.find(".TP\n\\fB" + std::to_string(e.code) + "\\fR\n"), std::string::npos)
            << e.code;
    }
}

TEST(ManPage, RoffEscapeKeepsTextFromBeingReadAsRequests) {
    EXPECT_EQ(app::roff_escape("--out"), "\\-\\-out");
    EXPECT_EQ(app::roff_escape("a\\b"), "a\\eb");
    EXPECT_EQ(app::roff_escape(".so /etc/passwd"), "\\&.so /etc/passwd");
    EXPECT_EQ(app::roff_escape("'x"), "\\&'x");
}

TEST(Completion, OffersTheEnumeratedValuesFilesAndSubcommands) {
    const std::string script = app::bash_completion();
    EXPECT_TRUE(script.ends_with("complete -F _vkshade vkshade\n"));
    EXPECT_NE(
        script.find("--shading) COMPREPLY+=($(compgen -W \"phong gouraud flat\" -- \"$cur\"))"),
        std::string::npos);
    EXPECT_NE(script.find("--mesh) COMPREPLY+=($(compgen -W \"cube sphere torus plane teapot\" "
                          "-- \"$cur\")); _vkshade_files \"obj\";"),
              std::string::npos);
    EXPECT_NE(script.find("--scene) _vkshade_sample_scenes; _vkshade_files \"json\";"),
              std::string::npos);
    EXPECT_NE(script.find("--out) _vkshade_dirs;"), std::string::npos);
    EXPECT_NE(script.find("compgen -W \"report compare bench merge figures probe help\""),
              std::string::npos);
    // The last reply, when nothing more specific applies, is every flag.
    const std::string key = "COMPREPLY+=($(compgen -W \"--";
    const size_t at = script.rfind(key);
    ASSERT_NE(at, std::string::npos);
    const size_t start = at + key.size() - 2;
    const std::string words = " " + script.substr(start, script.find('"', start) - start) + " ";
    for (const FlagDoc& doc : app::flag_docs()) {
        EXPECT_NE(words.find(" " + doc.name + " "), std::string::npos) << doc.name;
    }
}

TEST(Subcommands, AreTheSevenWithASummaryEach) {
    std::vector<std::string> names;
    for (const app::SubcommandInfo& s : app::subcommands()) {
        names.emplace_back(s.name);
        EXPECT_GT(s.summary.size(), 20u) << s.name;
    }
    EXPECT_EQ(names, (std::vector<std::string>{"report", "compare", "bench", "merge", "figures",
                                               "probe", "help"}));
}

}  // namespace
