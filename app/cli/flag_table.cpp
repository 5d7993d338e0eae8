// app/cli/flag_table.cpp — the flag table: every value flag, its help and its default in the groups
// --help shows, with the setter that converts its text into Options (app/cli/flag_table.h). The
// scene's flags are generated from the scene parameter table (app/params/scene_param_table.h):
// a field's type gives the setter, a flag that sets several fields has its setter in
// app/cli/flag_setters.cpp. The on/off switches are in app/cli/flag_switches.cpp.
#include "app/cli/flag_table.h"

#include <algorithm>
#include <cassert>
#include <iterator>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "app/cli/flag_setters.h"
#include "app/cli/scene_command.h"
#include "app/common/text.h"
#include "app/params/scene_param_table.h"

namespace app {
namespace {

// --view's value name: the views' flag names joined by '|' ("single|split|diff|pair|terms").
std::string view_flags() {
    std::string names;
    for (const engine::view::ViewModeName& v : engine::view::kViewModeNames) {
        names += (names.empty() ? "" : "|") + std::string(v.flag);
    }
    return names;
}

using engine::Result;
using P = engine::Param;

// --- a table entry's flag: its setter follows from the field's type ---

/// Sets a choice field by name, or says which names there are.
Result<void> set_choice(const ChoiceField& choice, const std::string& flag, const std::string& text,
                        Options& o) {
    if (choice.set(o.scene, lower(text))) {
        return {};
    }
    return engine::invalid_input(flag + ": unknown " + choice.noun + " '" + text + "' (expected " +
                                 expected_names(choice) + ")");
}

/// The setter of a one-field entry: its text parsed as the field's type.
Setter field_setter(const SceneParam& entry) {
    return [&entry](const std::string& flag, const std::string& text, Options& o) {
        return std::visit(
            [&](const auto& get) -> Result<void> {
                using F = std::remove_cvref_t<decltype(get)>;
                if constexpr (std::is_same_v<F, ChoiceField>) {
                    return set_choice(get, flag, text, o);
                } else if constexpr (std::is_same_v<F, FieldOf<double>>) {
                    return store(parse_number<double>(flag, text),
                                 [&](double value) { get(o.scene) = value; });
                } else if constexpr (std::is_same_v<F, FieldOf<glm::dvec3>>) {
                    return store(parse_vec3(flag, text),
                                 [&](const glm::dvec3& value) { get(o.scene) = value; });
                } else if constexpr (std::is_same_v<F, FieldOf<engine::Terms>>) {
                    auto terms = engine::parse_terms(text);
                    if (!terms) {
                        return engine::invalid_input(flag + ": " + terms.error().message);
                    }
                    get(o.scene) = *terms;
                    return {};
                } else if constexpr (std::is_same_v<F, FieldOf<int>>) {
                    // Only the representable range here: the meaningful bounds live in
                    // engine::validate, which reports them for the scene file and the GUI too.
                    return store(parse_integer(flag, text, kIntMin, kIntMax),
                                 [&](long long value) { get(o.scene) = static_cast<int>(value); });
                } else {
                    assert(false && "a value flag of this type needs a custom setter");
                    return engine::invalid_input(flag + ": not a value flag");
                }
            },
            entry.field);
    };
}

/// A flag that sets several fields, or parses more than one type: its setter and default here.
ValueFlag custom_flag(const SceneParam& entry) {
    const engine::SceneParams d;
    const engine::Transform& t = d.transform;
    ValueFlag flag{entry.flag, value_name(entry), entry.help, "", nullptr, {entry.param}};
    switch (entry.param) {
        case P::kWidth:
            flag.default_text = std::to_string(d.width) + "x" + std::to_string(d.height);
            flag.apply = set_size;
            flag.params = {P::kWidth, P::kHeight, P::kImageSize};
            break;
        case P::kMeshKind:
            flag.default_text = engine::to_string(d.mesh.kind);
            flag.apply = set_mesh;
            flag.params = {P::kMeshKind, P::kObjPath};
            break;
        case P::kTorusMajor:
            flag.default_text = show(d.mesh.torus_major) + "," + show(d.mesh.torus_minor);
            flag.apply = set_torus_radii;
            flag.params = {P::kTorusMajor, P::kTorusMinor};
            break;
        case P::kRotateAngle:
            flag.default_text = show(t.rotate_deg) + ":" + show(t.rotate_axis);
            flag.apply = set_rotate;
            flag.params = {P::kRotateAngle, P::kRotateAxis};
            break;
        case P::kScale:
            flag.default_text = show(t.scale);
            flag.apply = set_scale;
            break;
        default:
            assert(false && "a custom flag without a setter in custom_flag()");
    }
    return flag;
}

bool is_switch(const SceneParam& entry) {
    return std::holds_alternative<FieldOf<bool>>(entry.field);
}

/// The value flags of the table's entries in `group`, in the table's order.
std::vector<ValueFlag> table_flags(std::string_view group) {
    std::vector<ValueFlag> flags;
    for (const SceneParam& entry : scene_params()) {
        if (entry.group != group || *entry.flag == '\0' || is_switch(entry)) {
            continue;
        }
        flags.push_back(entry.custom_flag ? custom_flag(entry)
                                          : ValueFlag{entry.flag,
                                                      value_name(entry),
                                                      entry.help,
                                                      default_text(entry),
                                                      field_setter(entry),
                                                      {entry.param}});
    }
    return flags;
}

// --- the flag table, in the groups --help shows ---

/// The capture's and viewer's own flags, with the scene's output parameters after --out.
FlagGroup output_flags() {
    const Options d;
    std::vector<ValueFlag> flags = {
        {"--frames", "N", "render N frames headless into --out and exit", "", set_frames},
        {"--out", "DIR", "folder for the frames and the timing JSON", d.out_dir.string(), set_out}};
    std::ranges::move(table_flags("Output"), std::back_inserter(flags));
    std::vector<ValueFlag> rest = {
        {"--format", "png|ppm|none",
         "image format of captured frames; none renders without reading back or writing images "
         "(only capture.json: timing and dry runs)",
         "png", set_format},
        {"--shard", "I/N",
         "render block I (from 0) of N of the --frames; I, N may be auto (Slurm, Kubernetes, "
         "GNU parallel)",
         "", set_shard},
        {"--gpu-time-every", "N",
         "GPU ms (timestamps around the render pass) in the first N frames and frames 0, N, "
         "2N, ... only: timestamps cost lavapipe ~0.1 ms a frame; 1 times every frame",
         std::to_string(d.gpu_time_every), set_gpu_time_every},
        {"--shortcuts", "on|off",
         "draw with the throughput shortcuts (flat inputs, depth-free and kept-colour frames, "
         "re-submitted commands: the same bytes, less work) or every frame the plain way, to "
         "measure them (the viewer's window takes the flat inputs and keeps its panel's pixels "
         "while they do not change)",
         "on", set_shortcuts},
        {"--view", view_flags(),
         "what each frame shows, as the viewer's views: one shading, Phong | Gouraud split at a "
         "line, |Phong - Gouraud| as a heat map with its scale, or whole Phong and Gouraud "
         "views side by side",
         engine::view::to_string(d.view.mode), set_view},
        {"--split", "F",
         "split view: Phong left of this fraction of the width, Gouraud right of it, 0..1",
         show_float(d.view.split), fraction_in(&engine::view::ViewSettings::split, 0.0, 1.0, true)},
        {"--diff-scale", "D",
         "diff view: the |Phong - Gouraud| drawn white, in linear colour (0.1 = 25.5/255), in "
         "[1e-6, 1e6]",
         show_float(d.view.diff_scale),
         fraction_in(&engine::view::ViewSettings::diff_scale, 1e-6, 1e6, true)},
        {"--video", "FILE",
         "also pipe the frames into ffmpeg (on PATH) at --fps: .mp4 (H.264, yuv420p), .webm "
         "(VP9) or .gif (its own palette)",
         "", set_video},
        {"--vsync", "on|off",
         "viewer: FIFO presentation (on) or MAILBOX/IMMEDIATE (off); on is refused with "
         "--present shm",
         "on (off with --present shm)", set_vsync},
        {"--present", "auto|swapchain|shm",
         "viewer: how frames reach the window; auto = X11 MIT-SHM for a CPU device on a server "
         "without DRI3 with --vsync off (no copy through the X socket), else the swapchain",
         "auto", set_present},
        {"--quit-after", "N",
         "viewer: draw N frames back to back, print a one-line summary (frame-to-frame ms, "
         "frames/s) and quit",
         "", set_quit_after},
        {"--gpu", "N", "use device N of --list-gpus", "the best device", set_gpu, {P::kGpu}}};
    std::ranges::move(rest, std::back_inserter(flags));
    return {"Output", std::move(flags)};
}

}  // namespace

Result<void> check_shard_option(const Options& options) {
    if (!options.shard) {
        return {};
    }
    if (options.mode != Mode::kCapture) {
        return engine::invalid_input(
            "--shard: needs --frames N (it renders a block of a capture's frames)");
    }
    return check_shard_fits(*options.shard, options.frames,
                            "--frames " + std::to_string(options.frames));
}

Result<void> check_present_option(const Options& options) {
    if (options.present == PresentChoice::kShm && options.vsync.value_or(false)) {
        return engine::invalid_input(
            "--vsync: on needs --present swapchain or auto (MIT-SHM does not wait for the "
            "monitor)");
    }
    return {};
}

Result<void> check_video_option(const Options& options) {
    if (options.video.empty()) {
        return {};
    }
    if (options.mode != Mode::kCapture) {
        return engine::invalid_input("--video: needs --frames N (it encodes a capture's frames)");
    }
    if (options.shard) {
        return engine::invalid_input(
            "--video: not with --shard (a shard has only its block of the frames)");
    }
    if (options.resume) {
        return engine::invalid_input(
            "--video: not with --resume (ffmpeg cannot append to a video)");
    }
    return {};
}

bool is_scene_flag(const std::string& name, const std::string& group) {
    static constexpr std::string_view kSceneGroups[] = {"Mesh", "Material", "Light",
                                                        "Camera and transform", "Scene file"};
    static constexpr std::string_view kDeviceFlags[] = {"--gpu", "--validation"};
    if (name == "--save-scene") {
        return false;
    }
    return std::ranges::find(kSceneGroups, group) != std::end(kSceneGroups) ||
           scene_param_of_flag(name) != nullptr ||
           std::ranges::find(kDeviceFlags, name) != std::end(kDeviceFlags);
}

std::vector<FlagGroup> value_flag_groups() {
    std::vector<FlagGroup> groups = {output_flags()};
    for (const char* title : {"Mesh", "Material", "Light", "Camera and transform"}) {
        groups.push_back({title, table_flags(title)});
    }
    return groups;
}

}  // namespace app
