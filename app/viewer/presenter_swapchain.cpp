// app/viewer/presenter_swapchain.cpp — the swapchain's format, and a new swapchain per resize.
#include "app/viewer/presenter_swapchain.h"

#include <utility>

namespace viewer {

engine::Result<SwapchainPresenter> SwapchainPresenter::create(const engine::Context& context,
                                                              Surface surface, bool vsync) {
    SwapchainPresenter p;
    p.context_ = &context;
    p.vsync_ = vsync;
    // UNORM: the scene's shaders write values as they are (DESIGN.md's default encoding), as into
    // the capture's RGBA8 UNORM target, and ImGui's colours stay as ImGui means them.
    auto format = engine::choose_surface_format(
        context, surface.get(), {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM});
    if (!format) {
        return std::unexpected(format.error());
    }
    p.format_ = *format;
    p.surface_ = std::move(surface);
    return p;
}

engine::Result<bool> SwapchainPresenter::resize(VkExtent2D extent) {
    auto zero = engine::Swapchain::surface_is_zero_sized(*context_, surface_.get());
    if (!zero) {
        return std::unexpected(zero.error());
    }
    if (*zero) {
        return false;
    }
    engine::SwapchainConfig config;
    config.extent = extent;
    config.vsync = vsync_;
    config.format = format_;
    config.extra_usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;  // the panel's copy, where supported
    auto fresh = engine::Swapchain::create(*context_, surface_.get(), config, swapchain_.get());
    if (!fresh) {
        return std::unexpected(fresh.error());
    }
    swapchain_ = std::move(*fresh);  // retires and destroys the old one
    return true;
}

}  // namespace viewer
