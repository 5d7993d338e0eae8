// app/cli/man_page.cpp — vkshade(1) in roff (app/cli/man_page.h).
#include "app/cli/man_page.h"

#include <algorithm>
#include <vector>

#include "app/cli/flag_docs.h"
#include "app/cli/subcommands.h"
#include "app/cli/version.h"

namespace app {
namespace {

std::string options_section() {
    const std::vector<FlagDoc> docs = flag_docs();
    std::vector<std::string> groups;  // in --help's order: first appearance
    for (const FlagDoc& doc : docs) {
        if (std::ranges::find(groups, doc.group) == groups.end()) {
            groups.push_back(doc.group);
        }
    }
    std::string text = ".SH OPTIONS\n";
    for (const std::string& group : groups) {
        text += ".SS " + roff_escape(group) + "\n";
        for (const FlagDoc& doc : docs) {
            if (doc.group != group) {
                continue;
            }
            text += ".TP\n\\fB" + roff_escape(doc.name) + "\\fR";
            // A long list of choices (--mistake) cannot wrap in the tag line: the tag says NAME
            // and the paragraph lists them, where troff can break and adjust the line.
            const std::vector<std::string> choices = value_choices(doc.value_name);
            const bool long_choices = doc.value_name.size() > 40 && !choices.empty();
            if (!doc.value_name.empty()) {
                text += " \\fI" +
                        (long_choices ? std::string("NAME") : roff_escape(doc.value_name)) + "\\fR";
            }
            text += "\n" + roff_escape(doc.help);
            if (long_choices) {
                std::string names;
                for (const std::string& choice : choices) {
                    names += (names.empty() ? "" : ", ") + choice;
                }
                text += "; NAME is one of " + roff_escape(names);
            }
            if (!doc.default_text.empty()) {
                text += " (default: " + roff_escape(doc.default_text) + ")";
            }
            text += "\n";
        }
    }
    return text;
}

std::string subcommands_section() {
    std::string text = ".SH SUBCOMMANDS\n";
    for (const SubcommandInfo& s : subcommands()) {
        text += ".TP\n\\fBvkshade " + roff_escape(std::string(s.name)) + "\\fR\n" +
                roff_escape(std::string(s.summary)) + "\n";
    }
    return text + "Each one's flags: \\fBvkshade help\\fR \\fISUBCOMMAND\\fR.\n";
}

std::string exit_status_section() {
    std::string text = ".SH EXIT STATUS\n";
    for (const ExitCodeInfo& e : exit_codes()) {
        text += ".TP\n\\fB" + std::to_string(e.code) + "\\fR\n" +
                roff_escape(std::string(e.meaning)) + "\n";
    }
    return text;
}

constexpr const char* kHead = R"(.SH NAME
vkshade \- Phong and Gouraud shading with Vulkan: viewer, headless capture, comparison
.SH SYNOPSIS
.B vkshade
[\fIOPTION\fR]...
.br
.B vkshade \-\-frames
\fIN\fR [\fIOPTION\fR]...
.br
.B vkshade
\fISUBCOMMAND\fR [\fIOPTION\fR]...
.SH DESCRIPTION
Without \fB\-\-frames\fR, \fBvkshade\fR opens a window that shows the scene and a panel of its
parameters. With \fB\-\-frames\fR \fIN\fR it renders \fIN\fR frames headless into \fB\-\-out\fR
(numbered images and capture.json: every parameter, the device, per-frame timings) and exits.
The scene starts from the defaults, then the \fB\-\-scene\fR file, then the flags.
)";

constexpr const char* kTail = R"(.SH SCENE FILES
\fB\-\-scene\fR \fINAME\fR reads \fINAME\fR as a path; when no such file exists and \fINAME\fR is
a bare file name (no slash), the sample scene of that name is read from the installed scenes
folder instead, e.g. \fB\-\-scene teapot.json\fR.
.SH FILES
.TP
\fIPREFIX\fB/share/vkshade/scenes/\fR
the sample scenes (\fB/usr/share/vkshade/scenes\fR for the Debian package).
.TP
\fIPREFIX\fB/lib/vkshade/libvkshade_viewer.so\fR
the viewer (window, panel), loaded when the window opens; headless runs do not need it.
.TP
\fIPREFIX\fB/share/vkshade/report_plots.py\fR
the plots of \fBvkshade report\fR (python3 with matplotlib).
.SH SEE ALSO
\fBvkshade \-\-help\fR, \fBvkshade help\fR \fISUBCOMMAND\fR, \fBffmpeg\fR(1)
)";

}  // namespace

std::string roff_escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '\\') {
            out += "\\e";
        } else if (c == '-') {
            out += "\\-";
        } else {
            out += c;
        }
    }
    if (out.starts_with(".") || out.starts_with("'")) {
        out.insert(0, "\\&");
    }
    return out;
}

std::string man_page() {
    return ".TH VKSHADE 1 \"\" \"vkshade " + version_number() + "\" \"User Commands\"\n" + kHead +
           options_section() + subcommands_section() + exit_status_section() + kTail;
}

}  // namespace app
