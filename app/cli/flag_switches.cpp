// app/cli/flag_switches.cpp — the on/off switches (and the path options CLI11 stores directly):
// they carry no text to convert, so they are not in the value flag table (app/cli/flag_table.h).
#include "app/cli/flag_table.h"

namespace app {

using P = engine::Param;

const char* switch_of(engine::Param param) {
    switch (param) {
        case P::kLightMoving:
            return "--move-light";
        case P::kDrawLamp:
            return "--no-lamp";
        case P::kSrgb:
            return "--srgb";
        case P::kFit:
            return "--no-fit";
        case P::kTwoSided:
            return "--two-sided";
        case P::kValidation:
            return "--validation";
        default:
            return nullptr;
    }
}

/// On/off flags write straight into Options: they carry no text to convert.
void add_switches(CLI::App& cli, Options& o, bool& list_gpus) {
    cli.add_flag("--move-light", o.scene.light.moving,
                 "orbit the light: x = 1 + 2 sin(t), y = 1, z = 2 sin(t/2)")
        ->group("Light");
    cli.add_flag_callback(
           "--no-lamp", [&o] { o.scene.light.draw_lamp = false; }, "do not draw the lamp cube")
        ->group("Light");
    cli.add_flag("--srgb", o.scene.srgb, "gamma-correct output instead of linear values in UNORM")
        ->group("Output");
    cli.add_flag("--two-sided", o.scene.two_sided,
                 "draw back faces too, lit with the flipped normal (default: back faces culled)")
        ->group("Mesh");
    cli.add_flag_callback(
           "--no-fit", [&o] { o.scene.mesh.fit = false; },
           "keep an OBJ model's own position and size (default: centred, largest side 1)")
        ->group("Mesh");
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
    if (cli.count("--move-light") > 0) {
        scene.light.moving = true;
    }
    if (cli.count("--no-lamp") > 0) {
        scene.light.draw_lamp = false;
    }
    if (cli.count("--srgb") > 0) {
        scene.srgb = true;
    }
    if (cli.count("--no-fit") > 0) {
        scene.mesh.fit = false;
    }
    if (cli.count("--two-sided") > 0) {
        scene.two_sided = true;
    }
}

}  // namespace app
