// app/probe/probe.cpp — `vkshade probe X,Y [scene flags]`: why the pixel (X, Y) has its colour.
//
// Renders the frame as a capture does and reads the pixel back, with the fragment's inputs from
// the probe variants of the object's shaders (engine/rendering/probe_readback.h), evaluates the
// lighting model there with its C++ twin, and puts the CPU reference at the same pixel beside it
// (engine/reference/reference_renderer.h). Every input is checked before the device is asked
// for anything; the command writes nothing but its JSON object on stdout.
#include <exception>
#include <iostream>
#include <new>

#include "app/cli/commands.h"
#include "app/common/command.h"
#include "app/probe/probe_json.h"
#include "app/probe/probe_options.h"
#include "app/scene_io/obj_loader.h"
#include "engine/core/context.h"

namespace app {
namespace {

using engine::Error;
using engine::Result;

Result<engine::Mesh> scene_mesh(const engine::MeshParams& params) {
    return params.kind == engine::MeshKind::kObj ? load_obj_mesh(params)
                                                 : engine::make_mesh(params);
}

Result<engine::Context> make_context(const ProbeOptions& o) {
    engine::ContextOptions options;
    options.validation = o.base.validation;
    options.gpu_index = o.base.gpu_index;
    return engine::Context::create(options);
}

/// Probes and prints the JSON object.
Result<void> probe(const ProbeOptions& o) {
    const engine::SceneParams& scene = o.base.scene;
    if (auto valid = engine::validate(scene); !valid) {
        return valid;
    }
    auto mesh = scene_mesh(scene.mesh);
    if (!mesh) {
        return std::unexpected(mesh.error());
    }
    auto context = make_context(o);
    if (!context) {
        return std::unexpected(context.error());
    }
    const ProbeWhere where{o.x, o.y, o.frame, double(o.frame) / scene.fps};
    auto out = probe_pixel(*context, scene, *mesh, where);
    if (!out) {
        return std::unexpected(out.error());
    }
    if (o.base.validation && context->validation_counts().total() > 0) {
        return engine::fail(Error::Kind::kVulkan,
                            "the validation layer reported " +
                                std::to_string(context->validation_counts().total()) + " messages");
    }
    // Its strings are ASCII; `replace` keeps dump() from throwing whatever they were.
    std::cout << out->dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
    return {};
}

}  // namespace

int run_probe_command(int argc, const char* const* argv) {
    const auto options = parse_probe_options(argc, argv);
    if (const auto done = exit_before_running(options, [](const ProbeOptions& o) {
            return o.base.mode == Mode::kHelp ? o.base.help_text.c_str() : nullptr;
        })) {
        return *done;
    }
    return run_at_edge("probe", "", [&]() -> engine::Result<int> {
        if (auto done = probe(*options); !done) {
            return std::unexpected(done.error());
        }
        return 0;
    });
}

}  // namespace app
