// engine/view/render_view.h — one frame of a view, rendered headless: the pixels the viewer shows
// in its view region for the same scene, time and view settings.
//
// The single view without sRGB is what `--frames` renders (engine::OffscreenRenderer into
// RGBA8 UNORM); every other view goes through a CompareView into an RGBA8 UNORM target, as the
// viewer's go through one into its UNORM swapchain image. The viewer's F12 saves this image; a
// capture with `--view split|diff|pair` can call it (or keep a CompareView for its frame loop).
#pragma once

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/rendering/renderer.h"
#include "engine/scene/scene_params.h"
#include "engine/view/view_settings.h"

namespace engine::view {

/// `params` at time t (params.width × params.height pixels) as `settings` shows it.
Result<ImageRgba8> render_view(const Context& context, const SceneParams& params, double t,
                               const ViewSettings& settings, MeshLoader loader = {});

}  // namespace engine::view
