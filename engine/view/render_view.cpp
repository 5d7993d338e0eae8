// engine/view/render_view.cpp — a view rendered into an offscreen target and read back.
#include "engine/view/render_view.h"

#include "engine/rendering/offscreen.h"
#include "engine/view/compare_view.h"
#include "engine/view/view_pass.h"

namespace engine::view {

Result<ImageRgba8> render_view(const Context& context, const SceneParams& params, double t,
                               const ViewSettings& settings, MeshLoader loader) {
    if (!needs_float_targets(settings, srgb_output(params))) {
        auto renderer = OffscreenRenderer::create(context, ColorFormat::kRgba8Unorm, params.width,
                                                  params.height, 1, std::move(loader));
        if (!renderer) {
            return std::unexpected(renderer.error());
        }
        return renderer->render_rgba8(params, t);
    }
    // The composite encodes sRGB itself: the target stays UNORM, as the viewer's swapchain image.
    auto renderer = OffscreenRenderer::create(context, ColorFormat::kRgba8Unorm, params.width,
                                              params.height, 1);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    auto pass =
        ViewPass::create(context, *renderer, settings, srgb_output(params), std::move(loader));
    if (!pass) {
        return std::unexpected(pass.error());
    }
    renderer->set_frame_pass(&*pass);
    if (auto ready = renderer->prepare(params, t); !ready) {
        return std::unexpected(ready.error());
    }
    auto image = renderer->render_rgba8(params, t);
    renderer->set_frame_pass(nullptr);
    return image;
}

}  // namespace engine::view
