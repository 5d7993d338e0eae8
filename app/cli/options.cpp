// app/cli/options.cpp — argv into Options: the flag table (app/cli/flag_table.h) run through CLI11,
// with the scene file read between the defaults and the flags.
//
// CLI11 owns `--help` and the grammar (names, `=` forms, repeats); every value is taken as a
// string and converted by the table's setters, so each error is one line that names the flag, and
// no number is accepted unless the whole text is a finite number.
#include "app/cli/options.h"

// GCC 12 reports a -Wnull-dereference inside libstdc++'s string move when it inlines CLI11's
// CLI::detail::split into this file's parse (a false positive in a system header's code: the
// pointer is a std::string's own buffer). Only this file's inlining triggers it.
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>

#include <algorithm>
#include <string_view>
#include <utility>

#include "app/cli/flag_docs.h"
#include "app/cli/flag_table.h"
#include "app/cli/scene_command.h"
#include "app/cli/subcommands.h"
#include "app/cli/version.h"
#include "app/common/install_paths.h"
#include "app/common/text.h"
#include "app/scene_io/scene_file.h"

namespace app {
namespace {

using engine::Error;
using engine::Result;

// CLI11's messages can span lines and are phrased for developers; the user gets one line.
std::unexpected<Error> from_cli_error(const CLI::ParseError& e) {
    std::string message = e.what();
    std::ranges::replace(message, '\n', ' ');
    const size_t colon = message.find(": ");
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr && colon != std::string::npos) {
        message = message.substr(0, colon) + ": missing value";  // CLI11: "1 required K missing"
    }
    return engine::invalid_input(message + " (see --help)");
}

// Extras are allowed through CLI11 and reported here, after the values: in "--ambient --diffuse 1"
// CLI11 hands "--diffuse" to --ambient, and "--ambient: '--diffuse' is not a number" is the
// message that tells the user what happened, not "unexpected argument '1'".
Result<void> refuse_extras(const std::vector<std::string>& extras) {
    const auto it = std::ranges::find_if(extras, [](const std::string& e) { return e != "--"; });
    if (it == extras.end()) {
        return {};
    }
    const std::string& first = *it;
    const char* what = first.starts_with("-") ? "unknown option '" : "unexpected argument '";
    return engine::invalid_input(what + first + "' (see --help)");
}

struct Pending {
    const ValueFlag* flag;
    std::string text;
};

// The callbacks only record the text: conversion happens after CLI11 is done, so a bad value
// becomes our one-line error rather than a CLI11 exception.
void add_value_flags(CLI::App& cli, const std::vector<FlagGroup>& groups,
                     std::vector<Pending>& pending) {
    for (const FlagGroup& group : groups) {
        for (const ValueFlag& flag : group.flags) {
            auto record = [&pending, &flag](const std::string& text) {
                pending.push_back({&flag, text});
            };
            cli.add_option_function<std::string>(flag.name, record, flag.help)
                ->type_name(flag.value_name)
                ->default_str(flag.default_text)
                ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
                ->group(group.title);
        }
    }
}

// The scene command's parser keeps only the table's scene flags, then adds its own.
void restrict_to_scene_flags(CLI::App& cli) {
    std::vector<CLI::Option*> drop;
    for (CLI::Option* option : cli.get_options()) {
        const std::string name = option->get_name();
        if (option != cli.get_help_ptr() && !is_scene_flag(name, option->get_group())) {
            drop.push_back(option);
        }
    }
    for (CLI::Option* option : drop) {
        cli.remove_option(option);
    }
}

// Every flag of the table, or for a scene command its scene flags and its own.
void add_flags(CLI::App& cli, const std::vector<FlagGroup>& groups, const SceneCommand* command,
               Options& options, std::vector<Pending>& pending, bool& list_gpus) {
    cli.set_help_flag("-h,--help", "print this help and exit");
    cli.allow_extras();
    add_value_flags(cli, groups, pending);
    add_switches(cli, options, list_gpus);
    if (command == nullptr) {
        return;
    }
    restrict_to_scene_flags(cli);
    add_value_flags(cli, command->own_flags, pending);
    if (command->add_own) {
        command->add_own(cli);
    }
    cli.footer(command->footer);
}

constexpr const char* kMainDescription =
    "vkshade: Phong vs Gouraud shading with Vulkan. Without --frames it opens a window.";

/// The parser of `vkshade` (command == nullptr) or of a scene command, with every flag. The
/// parser's callbacks and `pending` point into `groups`: it must outlive them.
void configure(CLI::App& cli, const std::vector<FlagGroup>& groups, const SceneCommand* command,
               Options& options, std::vector<Pending>& pending, bool& list_gpus) {
    add_flags(cli, groups, command, options, pending, list_gpus);
    if (command == nullptr) {
        cli.set_version_flag("--version", version_line(), "print the version and exit");
        cli.footer(main_help_footer());
    }
}

/// An explicit --object-color, --specular or --shininess wins over an OBJ's MTL values: the flag
/// that sets the parameter marks it as the scene's (engine/scene/mesh_parts.h).
void prefer_over_materials(const std::vector<engine::Param>& params, engine::MtlUse& mtl) {
    const auto sets = [&](engine::Param param) {
        return std::ranges::find(params, param) != params.end();
    };
    mtl.scene_color = mtl.scene_color || sets(engine::Param::kObjectColor);
    mtl.scene_specular = mtl.scene_specular || sets(engine::Param::kSpecular);
    mtl.scene_shininess = mtl.scene_shininess || sets(engine::Param::kShininess);
}

/// --scene and --save-scene name one file each: given twice, empty or blank is refused (an unset
/// shell variable, `--scene "$S"`, must not quietly mean "no scene file").
Result<void> check_scene_file_flags(const CLI::App& cli, const Options& options) {
    const std::pair<const char*, const std::filesystem::path*> flags[] = {
        {"--scene", &options.scene_file}, {"--save-scene", &options.save_scene}};
    for (const auto& [flag, path] : flags) {
        const CLI::Option* option = cli.get_option_no_throw(flag);
        const size_t count = option != nullptr ? option->count() : 0;
        const std::string name = path->string();
        if (count > 1) {
            return engine::invalid_input(std::string(flag) + ": given " + std::to_string(count) +
                                         " times; it takes one file");
        }
        if (count == 1 && name.find_first_not_of(" \t") == std::string::npos) {
            return engine::invalid_input(std::string(flag) + ": the file name is " +
                                         (name.empty() ? "empty" : "blank ('" + name + "')"));
        }
    }
    return {};
}

/// defaults → scene file → flags (DESIGN.md): the file is read before any value flag is applied.
Result<void> apply_scene_file_and_flags(const CLI::App& cli, const std::vector<Pending>& pending,
                                        Options& options) {
    if (auto checked = check_scene_file_flags(cli, options); !checked) {
        return checked;
    }
    if (!options.scene_file.empty()) {
        // A bare name with no such file here is a sample scene (app/common/install_paths.h).
        options.scene_file = resolve_scene_path(options.scene_file);
        auto loaded = read_scene_file(options.scene_file, {}, &options.sources.from_scene_file);
        if (!loaded) {
            return std::unexpected(loaded.error());
        }
        reapply_scene_switches(cli, *loaded);
        options.scene = std::move(*loaded);
        options.sources.scene_file = options.scene_file;
    }
    for (const Pending& p : pending) {
        if (auto applied = p.flag->apply(p.flag->name, p.text, options); !applied) {
            return std::unexpected(applied.error());
        }
        prefer_over_materials(p.flag->params, options.scene.mtl);
        // From here on the flag, not the file, is what an error about these parameters names.
        std::erase_if(options.sources.from_scene_file, [&](engine::Param param) {
            return std::ranges::find(p.flag->params, param) != p.flag->params.end();
        });
    }
    return {};
}

/// parse_options (command == nullptr) or parse_scene_command, before the error message is made
/// one line.
Result<Options> parse_as_typed(int argc, const char* const* argv, const SceneCommand* command) {
    Options options;
    const std::vector<FlagGroup> groups = value_flag_groups();
    CLI::App cli{command != nullptr ? command->description : kMainDescription,
                 command != nullptr ? command->name : "vkshade"};
    std::vector<Pending> pending;
    bool list_gpus = false;
    configure(cli, groups, command, options, pending, list_gpus);
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        options.mode = Mode::kHelp;
        options.help_text = cli.help();
        return options;
    } catch (const CLI::CallForVersion&) {
        options.mode = Mode::kHelp;  // printed as --help is: a text on stdout, exit 0
        options.help_text = version_line() + "\n";
        return options;
    } catch (const CLI::ParseError& e) {
        return from_cli_error(e);
    }
    if (auto applied = apply_scene_file_and_flags(cli, pending, options); !applied) {
        return std::unexpected(applied.error());
    }
    if (auto extras = refuse_extras(cli.remaining()); !extras) {
        return std::unexpected(extras.error());
    }
    if (list_gpus) {
        options.mode = Mode::kListGpus;  // wins over --frames: listing is the cheaper request
    } else if (options.frames > 0) {
        options.mode = Mode::kCapture;
    }
    if (auto valid = engine::validate(options.scene); !valid) {
        return std::unexpected(for_command_line(valid.error(), options.sources));
    }
    if (options.resume && options.mode != Mode::kCapture) {
        return engine::invalid_input("--resume: needs --frames N (it continues a capture)");
    }
    if (options.overwrite && options.mode != Mode::kCapture) {
        return engine::invalid_input("--overwrite: needs --frames N (it replaces a capture)");
    }
    if (options.overwrite && options.resume) {
        return engine::invalid_input(
            "--overwrite: not with --resume (one replaces the capture, the other continues it)");
    }
    if (auto shard = check_shard_option(options); !shard) {
        return std::unexpected(shard.error());
    }
    if (auto present = check_present_option(options); !present) {
        return std::unexpected(present.error());
    }
    if (auto video = check_video_option(options); !video) {
        return std::unexpected(video.error());
    }
    return options;
}

// Errors quote what the user typed; a fuzzer finding: a newline in it split the error line.
Result<Options> as_one_line(Result<Options> options) {
    if (!options) {
        options.error().message = one_line(options.error().message);
    }
    return options;
}

/// `read(cli)` of the parser parse_options builds (its flags write into a scratch Options).
template <typename Read>
auto with_main_parser(Read read) {
    Options options;
    const std::vector<FlagGroup> groups = value_flag_groups();
    CLI::App cli{kMainDescription, "vkshade"};
    std::vector<Pending> pending;
    bool list_gpus = false;
    configure(cli, groups, nullptr, options, pending, list_gpus);
    return read(std::as_const(cli));
}

}  // namespace

std::vector<FlagDoc> flag_docs() {
    return with_main_parser([](const CLI::App& cli) {
        std::vector<FlagDoc> docs;
        for (const CLI::Option* option : cli.get_options()) {
            const bool is_switch = option->get_type_size_max() == 0;
            docs.push_back({option->get_name(), is_switch ? "" : option->get_type_name(),
                            option->get_description(), option->get_default_str(),
                            option->get_group()});
        }
        return docs;
    });
}

std::string main_help_text() {
    return with_main_parser([](const CLI::App& cli) { return cli.help(); });
}

Result<Options> parse_options(int argc, const char* const* argv) {
    return as_one_line(parse_as_typed(argc, argv, nullptr));
}

Result<Options> parse_scene_command(int argc, const char* const* argv,
                                    const SceneCommand& command) {
    return as_one_line(parse_as_typed(argc, argv, &command));
}

}  // namespace app
