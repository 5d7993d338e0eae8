// app/viewer/viewer_main.cpp — the viewer module's entry point: display check, window, device,
// run, and the exit code.
//
// Exit codes as everywhere in vkshade: 0 closed normally; 1 no display, no device, a Vulkan
// failure, or (with --validation) any validation message; 2 bad input.
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "app/cli/viewer_entry.h"
#include "app/common/command.h"
#include "app/viewer/panel.h"
#include "app/viewer/shm_present.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/window.h"
#include "engine/core/context.h"

namespace {

int report(const engine::Error& error) {
    std::fprintf(stderr, "vkshade: error: %s\n", error.message.c_str());
    return error.kind == engine::Error::Kind::kInvalidInput ? 2 : 1;
}

int run(const app::Options& options) {
    auto session = viewer::GlfwSession::create();
    if (!session) {
        return report(session.error());
    }
    const engine::Shading shading = options.scene.shading;
    const char* title = shading == engine::Shading::kPhong     ? "vkshade - Phong"
                        : shading == engine::Shading::kGouraud ? "vkshade - Gouraud"
                                                               : "vkshade - Flat";
    // Wider than --size by the panel, so the 3D view beside it starts at the scene's size.
    const int panel = viewer::default_panel_width(viewer::GlfwSession::content_scale());
    auto window =
        viewer::Window::create(int(options.scene.width) + panel, int(options.scene.height), title);
    if (!window) {
        return report(window.error());
    }
    engine::ContextOptions context_options;
    context_options.validation = options.validation;
    // As for the GPU tests (tests/support/gpu_fixture.cpp): ctest runs the viewer tests once more
    // with the layer's synchronization checks, which plain validation does not make.
    const char* sync = std::getenv("VKSHADE_SYNC_VALIDATION");
    context_options.synchronization_validation =
        options.validation && sync != nullptr && std::string_view(sync) == "1";
    context_options.gpu_index = options.gpu_index;
    context_options.instance_extensions = viewer::GlfwSession::required_instance_extensions();
    context_options.swapchain = true;
    context_options.optional_device_extensions = {viewer::kShmDeviceExtension};
    auto context = engine::Context::create(context_options);
    if (!context) {
        return report(context.error());
    }
    if (options.verbose && options.validation) {
        std::printf("vkshade: validation layer on%s\n", context_options.synchronization_validation
                                                            ? ", with synchronization validation"
                                                            : "");
    }
    {
        auto v = viewer::Viewer::create(options, *context, *window);
        if (!v) {
            return report(v.error());
        }
        if (auto done = (*v)->run(); !done) {
            return report(done.error());
        }
    }  // every Vulkan object of the viewer is destroyed here, before the count below
    return app::validation_exit_code(options.validation, context->validation_counts());
}

}  // namespace

extern "C" int vkshade_run_viewer(const app::Options* options) {
    return run(*options);
}
