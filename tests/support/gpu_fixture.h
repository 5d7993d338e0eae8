// tests/support/gpu_fixture.h — the shared lavapipe context with validation, and image assertions.
//
// Every GPU test derives from GpuTest: one Vulkan context (validation layer on) serves the whole
// binary, and TearDown fails the test if the layer reported anything while it ran. Messages while
// the context is created fail every test; messages while it is destroyed after the last test
// (objects left alive) fail the run. No device is a failure, never a skip.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "engine/core/context.h"
#include "engine/image/image.h"
#include "engine/image/image_compare.h"
#include "engine/reference/reference_renderer.h"
#include "engine/rendering/offscreen.h"
#include "engine/scene/scene_params.h"

namespace vkshade_test {

class GpuTest : public ::testing::Test {
  public:
    static void SetUpTestSuite();
    void SetUp() override;
    void TearDown() override;

    /// The shared context; valid once SetUp succeeded.
    static engine::Context& context();

    /// Renders `params` at time t into a fresh RGBA32F target (or 8-bit with `format`).
    engine::ImageRgba32f render_float(const engine::SceneParams& params, double t = 0.0);
    engine::ImageRgba8 render_8bit(const engine::SceneParams& params, double t = 0.0);

    /// Writes actual, expected and difference PNGs for a failed comparison next to the test log
    /// and returns the folder. The files are named by the test and the comparison:
    /// VKSHADE_TEST_OUTPUT_DIR/<suite>.<test>.<what>_{actual,expected,difference}.png, `what`
    /// reduced to letters, digits, '-' and '_'; an empty `what` is numbered (comparison-2 for the
    /// test's second failure), so two failed comparisons in one test never overwrite each other.
    std::filesystem::path save_failure_images(const engine::ImageRgba32f& actual,
                                              const engine::ImageRgba32f& expected,
                                              const engine::ReferenceImage& ref,
                                              const std::string& what = {});
    std::filesystem::path save_failure_images(const engine::ImageRgba32f& actual,
                                              const engine::ImageRgba32f& expected,
                                              const std::vector<uint8_t>& mask = {},
                                              const std::string& what = {});

    /// Expects no NaN or infinity in `actual` and every compared channel (mask 0) within
    /// `tolerance` of `expected`; on failure writes the three PNGs and names the folder. Returns
    /// the statistics, printed with `what`.
    engine::ImageErrorStats expect_images_near(const engine::ImageRgba32f& actual,
                                               const engine::ImageRgba32f& expected,
                                               const std::vector<uint8_t>& mask, double tolerance,
                                               const std::string& what);
    /// Expects the images to differ somewhere by more than `at_least` (two modes, two times);
    /// on failure (they are alike) the PNGs as above.
    void expect_images_differ(const engine::ImageRgba32f& a, const engine::ImageRgba32f& b,
                              double at_least, const std::string& what);
    /// Byte-exact 8-bit images; on failure the PNGs as above, named by `what`.
    void expect_images_equal(const engine::ImageRgba8& actual, const engine::ImageRgba8& expected,
                             const std::string& what = {});

  protected:
    /// For a canary that provokes messages on purpose: returns how many arrived since SetUp (or
    /// the last call) and stops TearDown from failing the test for them.
    engine::ValidationCounts accept_expected_messages();

  private:
    engine::ValidationCounts before_{};
    int failure_images_ = 0;  ///< comparisons of this test that wrote failure images
};

/// Whether this run asked for synchronization validation (VKSHADE_SYNC_VALIDATION=1, set by the
/// gpu_tests_sync_validation ctest entry).
bool synchronization_validation_requested();

/// The options of the shared context: validation on, synchronization validation as requested.
engine::ContextOptions validating_context_options();

/// Average colour of the pixels in a square of side 2r+1 around (x, y).
glm::vec4 average(const engine::ImageRgba32f& image, uint32_t x, uint32_t y, uint32_t r = 1);

/// Sum of R+G+B over the image (a measure of total brightness).
double total_brightness(const engine::ImageRgba32f& image);

}  // namespace vkshade_test
