// app/cli/completion.h — bash completion for vkshade, made at build time from the flag table
// (app/cli/flag_docs.h) and the list of subcommands (app/cli/subcommands.h).
#pragma once

#include <string>

namespace app {

/// A bash script defining _vkshade and `complete -F _vkshade vkshade`: the flags; after a flag,
/// its enumerated values (--shading phong|gouraud), folders for DIR, files for FILE (only .obj for
/// --mesh, .json for --scene, with folders to walk into; for --scene also the sample scenes
/// installed beside the vkshade being completed, which it finds by name); the subcommands as the
/// first word, and after `vkshade help` the subcommands again. It needs plain bash only (not
/// bash-completion's helpers), so a test can source it and call _vkshade with COMP_WORDS and
/// COMP_CWORD set.
std::string bash_completion();

}  // namespace app
