// app/viewer/screenshot.h — F12: the view without the panel as PNG, plus its parameters as JSON.
//
// The PNG is engine::view::render_view's image of the drawn scene: the single view is the image
// `--frames` writes for the same parameters, and the compare views are the same composite the
// window shows, rendered headless.
#pragma once

#include <filesystem>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/scene/scene_params.h"
#include "engine/view/view_settings.h"

namespace viewer {

struct ScreenshotInput {
    const engine::ImageRgba8* image = nullptr;
    engine::view::ViewSettings view;
    const engine::SceneParams* params = nullptr;
    const engine::DeviceInfo* device = nullptr;
};

/// Writes `dir`/screenshot_NNNN.png and .json (NNNN: the first number not used yet) and returns
/// the PNG's path.
engine::Result<std::filesystem::path> save_screenshot(const ScreenshotInput& input,
                                                      const std::filesystem::path& dir);

}  // namespace viewer
