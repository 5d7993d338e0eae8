// app/docgen/docgen_main.cpp — a build-time tool: writes vkshade's man page or its bash completion
// from the flag table (app/cli/man_page.h, app/cli/completion.h), so neither can drift from
// --help. Not installed.
//   vkshade_docgen man OUT.1 | vkshade_docgen completion OUT
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>

#include "app/cli/completion.h"
#include "app/cli/man_page.h"

int main(int argc, char** argv) {
    const std::string_view what = argc == 3 ? argv[1] : "";
    if (what != "man" && what != "completion") {
        std::fputs("usage: vkshade_docgen man|completion OUT_FILE\n", stderr);
        return 2;
    }
    const std::string text = what == "man" ? app::man_page() : app::bash_completion();
    std::ofstream out(argv[2], std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
        std::fprintf(stderr, "vkshade_docgen: error: cannot write %s\n", argv[2]);
        return 1;
    }
    return 0;
}
