// app/probe/probe_options.cpp — probe's command line: the scene flags of the flag table, the pixel
// and --frame.
#include "app/probe/probe_options.h"

#include <memory>

#include "app/cli/scene_command.h"
#include "app/common/text.h"

namespace app {
namespace {

using engine::Result;

std::vector<FlagGroup> probe_flags(ProbeOptions& o) {
    return {{"Probe", {frame_flag(o.frame, "probe")}}};
}

/// X,Y: two integers, each inside the frame (0,0 is the top-left pixel).
Result<void> parse_pixel(ProbeOptions& o) {
    const std::vector<std::string_view> parts = split(o.pixel, ',');
    const std::string what = "X,Y '" + one_line(o.pixel) + "'";
    if (parts.size() != 2) {
        return engine::invalid_input(what + ": must be two integers X,Y (0,0 is the top-left)");
    }
    const uint32_t size[2] = {o.base.scene.width, o.base.scene.height};
    uint32_t* target[2] = {&o.x, &o.y};
    for (size_t i = 0; i < 2; ++i) {
        auto value = parse_number<long long>(what, parts[i]);
        if (!value) {
            return std::unexpected(value.error());
        }
        if (*value < 0 || *value >= static_cast<long long>(size[i])) {
            return engine::invalid_input(what + ": outside the " + std::to_string(size[0]) + "x" +
                                         std::to_string(size[1]) + " frame (X in 0.." +
                                         std::to_string(size[0] - 1) + ", Y in 0.." +
                                         std::to_string(size[1] - 1) + "; --size sets the frame)");
        }
        *target[i] = static_cast<uint32_t>(*value);
    }
    return {};
}

}  // namespace

Result<ProbeOptions> parse_probe_options(int argc, const char* const* argv) {
    // The setters write through this pointer: it must not move while the parser runs.
    auto o = std::make_unique<ProbeOptions>();
    SceneCommand command;
    command.name = "vkshade probe";
    command.description =
        "vkshade probe: explain the pixel X,Y of the frame the flags describe, GPU against the "
        "CPU reference.";
    command.footer =
        "Prints one JSON object: the surface point, the interpolated and re-normalised normal, L,\n"
        "V, R, n.l, the specular factor, each term and the final colour (linear and 8-bit), from\n"
        "the GPU (its fragment inputs read back) and from the CPU reference, and their difference\n"
        "(docs/probe.md). A pixel off the object says \"on_object\": false.\n"
        "Exit codes: 0 done, 2 bad input (flags, scene, X,Y outside the frame), 1 no device, "
        "Vulkan\nor I/O failure.";
    command.own_flags = probe_flags(*o);
    ProbeOptions* target = o.get();
    command.add_own = [target](CLI::App& cli) {
        cli.add_option("PIXEL", target->pixel,
                       "X,Y: the pixel's column and row (0,0 is the top-left)")
            ->type_name("X,Y")
            ->required();
    };
    auto base = parse_scene_command(argc, argv, command);
    if (!base) {
        return std::unexpected(base.error());
    }
    o->base = std::move(*base);
    if (o->base.mode != Mode::kHelp) {
        if (auto pixel = parse_pixel(*o); !pixel) {
            return std::unexpected(pixel.error());
        }
    }
    return std::move(*o);
}

}  // namespace app
