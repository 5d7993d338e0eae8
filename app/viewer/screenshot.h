// app/viewer/screenshot.h — F12: the current view without the overlay as PNG, plus its parameters
// as JSON.
//
// The PNG is composed on the CPU from the read-back float scene images with the same rules as
// composite.frag (engine::to_rgba8 for the output encoding, engine::difference_heat_map for the
// difference view), so a screenshot of the single view equals what `--frames` writes for the same
// parameters.
#pragma once

#include <filesystem>

#include "app/viewer/composite.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/scene/scene_params.h"

namespace viewer {

struct ScreenshotInput {
    const engine::ImageRgba32f* a = nullptr;  ///< the drawn mode (Phong in the compare views)
    const engine::ImageRgba32f* b = nullptr;  ///< Gouraud; compare views only
    ViewMode view = ViewMode::kSingle;
    float split_x = 0.0f;  ///< pixels
    float diff_scale = 0.1f;
    const engine::SceneParams* params = nullptr;
    const engine::DeviceInfo* device = nullptr;
};

/// The view as 8-bit pixels.
engine::ImageRgba8 compose_view(const ScreenshotInput& input);

/// Writes `dir`/screenshot_NNNN.png and .json (NNNN: the first number not used yet) and returns
/// the PNG's path.
engine::Result<std::filesystem::path> save_screenshot(const ScreenshotInput& input,
                                                      const std::filesystem::path& dir);

}  // namespace viewer
