// app/cli/flag_switches.cpp — the on/off switches (and the path options CLI11 stores directly):
// they carry no text to convert, so they are not in the value flag table (app/cli/flag_table.h).
// The scene's switches are the bool entries of the scene parameter table.
#include "app/cli/flag_table.h"

#include <variant>
#include <vector>

#include "app/params/scene_param_table.h"

namespace app {

using P = engine::Param;

namespace {

/// The scene parameter table's switches, in its order.
std::vector<const SceneParam*> scene_switches() {
    std::vector<const SceneParam*> switches;
    for (const SceneParam& entry : scene_params()) {
        if (*entry.flag != '\0' && std::holds_alternative<FieldOf<bool>>(entry.field)) {
            switches.push_back(&entry);
        }
    }
    return switches;
}

}  // namespace

const char* switch_of(engine::Param param) {
    if (param == P::kValidation) {
        return "--validation";
    }
    for (const SceneParam* entry : scene_switches()) {
        if (entry->param == param) {
            return entry->flag;
        }
    }
    return nullptr;
}

/// On/off flags write straight into Options: they carry no text to convert.
void add_switches(CLI::App& cli, Options& o, bool& list_gpus) {
    for (const SceneParam* entry : scene_switches()) {
        bool& value = field_in<bool>(*entry, o.scene);
        if (entry->switch_clears) {
            cli.add_flag_callback(
                   entry->flag, [&value] { value = false; }, entry->help)
                ->group(entry->group);
        } else {
            cli.add_flag(entry->flag, value, entry->help)->group(entry->group);
        }
    }
    cli.add_option("--scene", o.scene_file,
                   "read a scene file (or a capture.json) first; the other flags override it")
        ->type_name("FILE.json")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)  // twice: our error, not CLI11's
        ->group("Scene file");
    cli.add_option("--save-scene", o.save_scene,
                   "write the effective scene as JSON (after a capture; without --frames, write "
                   "and exit)")
        ->type_name("FILE.json")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
        ->group("Scene file");
    cli.add_flag("--list-gpus", list_gpus, "list Vulkan devices and exit")->group("Output");
    cli.add_flag("--validation", o.validation, "enable the Vulkan validation layers")
        ->group("Output");
    cli.add_flag("--quiet", o.quiet, "no progress line during capture")->group("Output");
    cli.add_flag("--resume", o.resume,
                 "continue the capture in --out from its first missing frame (same flags)")
        ->group("Output");
    cli.add_flag("--overwrite", o.overwrite,
                 "replace another capture's files in --out (frames, records), nothing else")
        ->group("Output");
    cli.add_flag("--verbose", o.verbose, "list the pipelines and resources the engine created")
        ->group("Output");
}

void reapply_scene_switches(const CLI::App& cli, engine::SceneParams& scene) {
    for (const SceneParam* entry : scene_switches()) {
        if (cli.count(entry->flag) > 0) {
            field_in<bool>(*entry, scene) = !entry->switch_clears;
        }
    }
}

}  // namespace app
