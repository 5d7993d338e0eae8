// tests/support/view_render.h — a view rendered headless (engine/view/render_view.h) on the shared
// validating context, for the tests of the compare and pair views.
#pragma once

#include <gtest/gtest.h>

#include <utility>

#include "engine/image/image.h"
#include "engine/scene/scene_params.h"
#include "engine/view/render_view.h"
#include "engine/view/view_settings.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {

/// View settings with `mode` and every other setting at its default.
inline engine::view::ViewSettings view(engine::view::ViewMode mode) {
    engine::view::ViewSettings s;
    s.mode = mode;
    return s;
}

/// `p` rendered at t = 0 in view `s`; a render error fails the test and gives an empty image.
inline engine::ImageRgba8 render(const engine::SceneParams& p,
                                 const engine::view::ViewSettings& s) {
    auto image = engine::view::render_view(GpuTest::context(), p, 0.0, s);
    EXPECT_TRUE(image.has_value()) << (image ? "" : image.error().message);
    return image ? std::move(*image) : engine::ImageRgba8{};
}

}  // namespace vkshade_test
