// app/cli/man_page.h — vkshade(1), made at build time from the flag table (app/cli/flag_docs.h) and
// the lists of subcommands and exit codes (app/cli/subcommands.h), so it says what --help says.
#pragma once

#include <string>

namespace app {

/// The man page in roff (man(7) macros): NAME, SYNOPSIS, DESCRIPTION, OPTIONS (--help's groups),
/// SUBCOMMANDS, SCENE FILES, FILES, EXIT STATUS, SEE ALSO.
std::string man_page();

/// `text` made safe for a roff line: backslashes and hyphens escaped, a leading '.' or '\'' kept
/// from being read as a request.
std::string roff_escape(const std::string& text);

}  // namespace app
