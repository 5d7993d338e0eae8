// app/cli/flag_docs.h — the flags of `vkshade` as --help describes them, for what is generated
// from the same table: the man page (app/cli/man_page.h) and the bash completion
// (app/cli/completion.h).
#pragma once

#include <string>
#include <vector>

namespace app {

/// One flag, as --help shows it.
struct FlagDoc {
    std::string name;          ///< "--shading"
    std::string value_name;    ///< "phong|gouraud"; empty for a switch
    std::string help;          ///< the description
    std::string default_text;  ///< "phong"; empty when none is shown
    std::string group;         ///< --help's group ("Mesh")
};

/// Every flag of `vkshade` in --help's order, read from the same CLI11 parser parse_options builds
/// (app/cli/options.cpp), --help and --version included.
std::vector<FlagDoc> flag_docs();

/// `vkshade --help`'s text.
std::string main_help_text();

/// A value name's enumerated choices: "png|ppm|none" gives {png, ppm, none}; in
/// "cube|...|FILE.obj" only the lower-case words count; "X,Y,Z" has none.
std::vector<std::string> value_choices(const std::string& value_name);

/// What a flag's value names, for completing it: nothing (a number, a word), a folder (DIR) or a
/// file (FILE, or FILE.obj: then `extension` is "obj").
struct PathValue {
    enum class Kind { kNone, kFile, kDir } kind = Kind::kNone;
    std::string extension;  ///< for kFile: the extension a matching file has, or "" for any
};

/// The path a value name takes: "DIR" a folder, "FILE" any file, "cube|...|FILE.obj" an .obj.
PathValue path_value(const std::string& value_name);

}  // namespace app
