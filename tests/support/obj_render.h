// tests/support/obj_render.h — rendering a scene whose mesh comes through the app's OBJ loader,
// as a capture does, for the scene tests (tests/scenes/).
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <utility>

#include <glm/vec4.hpp>

#include "app/scene_io/obj_loader.h"
#include "engine/rendering/offscreen.h"
#include "engine/rendering/pipelines.h"
#include "engine/scene/scene_params.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {

/// Renders `params` to RGBA32F with the app's mesh loader; an empty image (and a test failure)
/// when loading or rendering fails. `flat_max`: the flat-inputs shortcut's limit
/// (the other shortcuts on, as in a capture).
inline engine::ImageRgba32f render_with_loader(
    const engine::SceneParams& params, size_t flat_max = engine::kFlatLightingMaxTriangles) {
    auto loader = app::make_mesh_loader(params.mesh);
    EXPECT_TRUE(loader.has_value()) << loader.error().message;
    if (!loader) {
        return {};
    }
    auto renderer =
        engine::OffscreenRenderer::create(GpuTest::context(), engine::ColorFormat::kRgba32f,
                                          params.width, params.height, 1, std::move(*loader));
    EXPECT_TRUE(renderer.has_value()) << renderer.error().message;
    if (!renderer) {
        return {};
    }
    engine::Shortcuts shortcuts = engine::Shortcuts::all();  // as the capture renders
    shortcuts.flat_inputs_max_triangles = flat_max;
    renderer->set_shortcuts(shortcuts);
    auto image = renderer->render_rgba32f(params);
    EXPECT_TRUE(image.has_value()) << image.error().message;
    return image ? std::move(*image) : engine::ImageRgba32f{};
}

/// The pixels of `image` that are not the scene's clear colour.
inline size_t object_pixels(const engine::ImageRgba32f& image, const engine::SceneParams& params) {
    const glm::vec4 clear(glm::vec3(params.clear_color), 1.0f);
    size_t n = 0;
    for (const glm::vec4& p : image.pixels) {
        n += p != clear;
    }
    return n;
}

}  // namespace vkshade_test
