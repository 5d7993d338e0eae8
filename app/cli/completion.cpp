// app/cli/completion.cpp — the bash completion script (app/cli/completion.h).
#include "app/cli/completion.h"

#include <vector>

#include "app/cli/flag_docs.h"
#include "app/cli/subcommands.h"

namespace app {
namespace {

std::string joined(const std::vector<std::string>& words, const char* separator) {
    std::string text;
    for (const std::string& word : words) {
        text += (text.empty() ? "" : separator) + word;
    }
    return text;
}

std::string words_reply(const std::vector<std::string>& words) {
    return "COMPREPLY+=($(compgen -W \"" + joined(words, " ") + "\" -- \"$cur\"))";
}

/// The `case "$prev"` arms: what follows each value flag.
std::string value_arms(const std::vector<FlagDoc>& docs) {
    std::string arms;
    std::vector<std::string> free_text;  // numbers, vectors, names: nothing to offer
    for (const FlagDoc& doc : docs) {
        if (doc.value_name.empty()) {
            continue;
        }
        const std::vector<std::string> choices = value_choices(doc.value_name);
        const PathValue path = path_value(doc.value_name);
        std::string reply;
        if (!choices.empty()) {
            reply += words_reply(choices) + "; ";
        }
        if (doc.name == "--scene") {
            reply += "_vkshade_sample_scenes; ";
        }
        if (path.kind == PathValue::Kind::kDir) {
            reply += "_vkshade_dirs; ";
        } else if (path.kind == PathValue::Kind::kFile) {
            reply += "_vkshade_files \"" + path.extension + "\"; ";
        }
        if (reply.empty()) {
            free_text.push_back(doc.name);
        } else {
            arms += "        " + doc.name + ") " + reply + "return 0 ;;\n";
        }
    }
    if (!free_text.empty()) {
        arms += "        " + joined(free_text, "|") + ") return 0 ;;\n";
    }
    return arms;
}

constexpr const char* kHelpers =
    R"(# bash completion for vkshade: generated from its flag table at build time; do not edit.
_vkshade_dirs() {
    local IFS=$'\n'
    COMPREPLY+=($(compgen -d -- "$cur"))
    compopt -o filenames 2>/dev/null
}
_vkshade_files() {
    local IFS=$'\n'
    COMPREPLY+=($(compgen -d -- "$cur"))
    if [[ -n $1 ]]; then
        COMPREPLY+=($(compgen -f -X "!*.$1" -- "$cur"))
    else
        COMPREPLY+=($(compgen -f -- "$cur"))
    fi
    compopt -o filenames 2>/dev/null
}
# --scene NAME.json also finds the sample scenes installed beside vkshade (bin/../share/vkshade/
# scenes; app/common/install_paths.h): offered for a bare name.
_vkshade_sample_scenes() {
    [[ $cur == */* ]] && return 0
    local exe=${COMP_WORDS[0]}
    [[ $exe == */* ]] || exe=$(command -v -- "$exe") || return 0
    exe=$(readlink -f -- "$exe") || return 0
    local dir=${exe%/*}/../share/vkshade/scenes
    [[ -d $dir ]] || return 0
    local IFS=$'\n'
    COMPREPLY+=($(cd "$dir" && compgen -f -X '!*.json' -- "$cur"))
}
_vkshade() {
    local cur=${COMP_WORDS[COMP_CWORD]} prev=""
    ((COMP_CWORD > 0)) && prev=${COMP_WORDS[COMP_CWORD - 1]}
    # --flag=value: bash splits the word at '=' (COMP_WORDBREAKS).
    if [[ $cur == "=" ]]; then
        cur=""
    elif [[ $prev == "=" ]] && ((COMP_CWORD > 1)); then
        prev=${COMP_WORDS[COMP_CWORD - 2]}
    fi
    COMPREPLY=()
)";

}  // namespace

std::string bash_completion() {
    const std::vector<FlagDoc> docs = flag_docs();
    std::vector<std::string> flags;
    for (const FlagDoc& doc : docs) {
        flags.push_back(doc.name);
    }
    std::vector<std::string> names;
    std::vector<std::string> others;  // the subcommands with flags of their own (not help)
    for (const SubcommandInfo& s : subcommands()) {
        names.emplace_back(s.name);
        if (s.name != "help") {
            others.emplace_back(s.name);
        }
    }
    std::string text = kHelpers;
    text += "    if ((COMP_CWORD == 1)) && [[ $cur != -* ]]; then\n        " + words_reply(names) +
            "\n        return 0\n    fi\n";
    text += "    case ${COMP_WORDS[1]} in\n        help) ((COMP_CWORD == 2)) && " +
            words_reply(names) + "; return 0 ;;\n";
    // Their flags are not in the table: after them, file names.
    text += "        " + joined(others, "|") + ") _vkshade_files \"\"; return 0 ;;\n    esac\n";
    text += "    case $prev in\n" + value_arms(docs) + "    esac\n";
    text += "    " + words_reply(flags) + "\n}\ncomplete -F _vkshade vkshade\n";
    return text;
}

}  // namespace app
