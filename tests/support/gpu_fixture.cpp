// tests/support/gpu_fixture.cpp — the shared context, validation bookkeeping and failure images.
#include "tests/support/gpu_fixture.h"

#include <cstdlib>
#include <memory>
#include <optional>
#include <string_view>

#include "engine/image/png.h"

namespace vkshade_test {

namespace {

std::optional<engine::Context>& shared_context() {
    static std::optional<engine::Context> context;
    return context;
}
std::string& context_error() {
    static std::string error;
    return error;
}

/// Every message of the shared context, counted from outside it: those of vkCreateInstance and
/// vkCreateDevice come before the Context exists, those of vkDestroyDevice (objects left alive) and
/// vkDestroyInstance after it is gone.
struct MessageLog {
    uint32_t total = 0;
    std::string first;  ///< the first message, for the failure text
};
MessageLog& message_log() {
    static MessageLog log;
    return log;
}
uint32_t& messages_while_creating() {
    static uint32_t count = 0;
    return count;
}

/// Destroys the shared context after the last test and fails the run if the layer spoke while it
/// was torn down: a leaked buffer, image or pipeline is reported by vkDestroyDevice.
class SharedContextEnvironment : public ::testing::Environment {
  public:
    void TearDown() override {
        if (!shared_context()) {
            return;
        }
        const uint32_t before = message_log().total;
        const std::string first_before = message_log().first;
        shared_context().reset();
        const uint32_t during = message_log().total - before;
        EXPECT_EQ(during, 0u) << "validation messages while the shared context was destroyed "
                                 "(objects left alive?): "
                              << (first_before.empty() ? message_log().first : "see stderr");
    }
};
[[maybe_unused]] const ::testing::Environment* const kEnvironment =
    ::testing::AddGlobalTestEnvironment(new SharedContextEnvironment);

}  // namespace

bool synchronization_validation_requested() {
    const char* sync = std::getenv("VKSHADE_SYNC_VALIDATION");
    return sync != nullptr && std::string_view(sync) == "1";
}

engine::ContextOptions validating_context_options() {
    engine::ContextOptions options;
    options.validation = true;
    // ctest runs the GPU tests once more with VKSHADE_SYNC_VALIDATION=1
    // (gpu_tests_sync_validation): the layer then also reports hazards between commands, which
    // plain validation cannot see.
    options.synchronization_validation = synchronization_validation_requested();
    return options;
}

void GpuTest::SetUpTestSuite() {
    if (shared_context() || !context_error().empty()) {
        return;
    }
    engine::ContextOptions options = validating_context_options();
    options.on_message = [](bool, std::string_view text) {
        MessageLog& log = message_log();
        if (log.total++ == 0) {
            log.first = std::string(text.substr(0, 300));
        }
    };
    auto context = engine::Context::create(options);
    messages_while_creating() = message_log().total;
    if (context) {
        shared_context().emplace(std::move(*context));
    } else {
        context_error() = context.error().message;
    }
}

void GpuTest::SetUp() {
    // A missing device fails the test: CI always has lavapipe, so a skip would hide a broken setup.
    ASSERT_TRUE(shared_context().has_value())
        << "no Vulkan device with validation: " << context_error();
    EXPECT_EQ(messages_while_creating(), 0u)
        << "validation messages while the shared context was created: " << message_log().first;
    before_ = shared_context()->validation_counts();
}

void GpuTest::TearDown() {
    if (!shared_context()) {
        return;
    }
    const engine::ValidationCounts after = shared_context()->validation_counts();
    EXPECT_EQ(after.errors, before_.errors) << "validation errors during this test";
    EXPECT_EQ(after.warnings, before_.warnings) << "validation warnings during this test";
}

engine::ValidationCounts GpuTest::accept_expected_messages() {
    const engine::ValidationCounts now = shared_context()->validation_counts();
    const engine::ValidationCounts expected{now.errors - before_.errors,
                                            now.warnings - before_.warnings};
    before_ = now;
    return expected;
}

engine::Context& GpuTest::context() {
    return *shared_context();
}

engine::ImageRgba32f GpuTest::render_float(const engine::SceneParams& params, double t) {
    auto renderer = engine::OffscreenRenderer::create(context(), engine::ColorFormat::kRgba32f,
                                                      params.width, params.height, 1);
    EXPECT_TRUE(renderer.has_value()) << (renderer ? "" : renderer.error().message);
    if (!renderer) {
        return {};
    }
    auto image = renderer->render_rgba32f(params, t);
    EXPECT_TRUE(image.has_value()) << (image ? "" : image.error().message);
    return image ? std::move(*image) : engine::ImageRgba32f{};
}

engine::ImageRgba8 GpuTest::render_8bit(const engine::SceneParams& params, double t) {
    const auto format =
        params.srgb ? engine::ColorFormat::kRgba8Srgb : engine::ColorFormat::kRgba8Unorm;
    auto renderer =
        engine::OffscreenRenderer::create(context(), format, params.width, params.height, 1);
    EXPECT_TRUE(renderer.has_value()) << (renderer ? "" : renderer.error().message);
    if (!renderer) {
        return {};
    }
    auto image = renderer->render_rgba8(params, t);
    EXPECT_TRUE(image.has_value()) << (image ? "" : image.error().message);
    return image ? std::move(*image) : engine::ImageRgba8{};
}

std::filesystem::path GpuTest::save_failure_images(const engine::ImageRgba32f& actual,
                                                   const engine::ImageRgba32f& expected,
                                                   const engine::ReferenceImage& ref) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = VKSHADE_TEST_OUTPUT_DIR;
    std::filesystem::create_directories(dir);
    const std::string stem = std::string(info->test_suite_name()) + "." + info->name();
    (void)engine::write_png(dir / (stem + "_actual.png"), engine::to_rgba8(actual));
    (void)engine::write_png(dir / (stem + "_expected.png"), engine::to_rgba8(expected));
    (void)engine::write_png(dir / (stem + "_difference.png"),
                            engine::difference_heat_map(actual, expected, ref.mask, 0.05));
    return dir;
}

glm::vec4 average(const engine::ImageRgba32f& image, uint32_t x, uint32_t y, uint32_t r) {
    glm::vec4 sum(0.0f);
    int n = 0;
    for (uint32_t yy = y - r; yy <= y + r; ++yy) {
        for (uint32_t xx = x - r; xx <= x + r; ++xx) {
            sum += image.at(xx, yy);
            ++n;
        }
    }
    return sum / float(n);
}

double total_brightness(const engine::ImageRgba32f& image) {
    double sum = 0.0;
    for (const glm::vec4& p : image.pixels) {
        sum += double(p.r) + double(p.g) + double(p.b);
    }
    return sum;
}

}  // namespace vkshade_test
