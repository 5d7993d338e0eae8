// tests/support/gpu_fixture.cpp — the shared context, validation bookkeeping and failure images.
#include "tests/support/gpu_fixture.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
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
                                                   const engine::ReferenceImage& ref,
                                                   const std::string& what) {
    return save_failure_images(actual, expected, ref.mask, what);
}

namespace {
/// `what` as part of a file name: letters, digits, '-' and '_' kept, runs of anything else one '-'.
std::string file_part(const std::string& what) {
    std::string out;
    for (const char c : what) {
        const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
        if (keep) {
            out += c;
        } else if (!out.empty() && out.back() != '-') {
            out += '-';
        }
    }
    while (!out.empty() && out.back() == '-') {
        out.pop_back();
    }
    return out.substr(0, 80);
}
}  // namespace

std::filesystem::path GpuTest::save_failure_images(const engine::ImageRgba32f& actual,
                                                   const engine::ImageRgba32f& expected,
                                                   const std::vector<uint8_t>& mask,
                                                   const std::string& what) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = VKSHADE_TEST_OUTPUT_DIR;
    std::filesystem::create_directories(dir);
    std::string test = std::string(info->test_suite_name()) + "." + info->name();
    std::ranges::replace(test, '/', '_');
    const int failures = ++failure_images_;
    std::string part = file_part(what);
    if (part.empty()) {
        part = "comparison-" + std::to_string(failures);
    }
    const std::string stem = test + "." + part;
    (void)engine::write_png(dir / (stem + "_actual.png"), engine::to_rgba8(actual));
    (void)engine::write_png(dir / (stem + "_expected.png"), engine::to_rgba8(expected));
    (void)engine::write_png(dir / (stem + "_difference.png"),
                            engine::difference_heat_map(actual, expected, mask, 0.05));
    return dir;
}

engine::ImageErrorStats GpuTest::expect_images_near(const engine::ImageRgba32f& actual,
                                                    const engine::ImageRgba32f& expected,
                                                    const std::vector<uint8_t>& mask,
                                                    double tolerance, const std::string& what) {
    EXPECT_EQ(actual.width, expected.width) << what;
    EXPECT_EQ(actual.height, expected.height) << what;
    if (actual.pixels.size() != expected.pixels.size()) {
        return {};
    }
    const uint64_t non_finite = engine::count_non_finite(actual);
    const engine::ImageErrorStats stats = engine::compare_images(actual, expected, mask);
    std::printf("[ %s ] max |diff| %.3e (tolerance %.1e), rmse %.2e at (%d, %d), %llu compared\n",
                what.c_str(), stats.max_abs, tolerance, stats.rmse, stats.worst_x, stats.worst_y,
                static_cast<unsigned long long>(stats.compared));
    EXPECT_EQ(non_finite, 0u) << what;
    EXPECT_LE(stats.max_abs, tolerance)
        << what << ": worst pixel at (" << stats.worst_x << ", " << stats.worst_y << ")";
    if (stats.max_abs > tolerance || non_finite > 0) {
        ADD_FAILURE() << what << ": images written to "
                      << save_failure_images(actual, expected, mask, what);
    }
    return stats;
}

void GpuTest::expect_images_differ(const engine::ImageRgba32f& a, const engine::ImageRgba32f& b,
                                   double at_least, const std::string& what) {
    ASSERT_EQ(a.pixels.size(), b.pixels.size()) << what;
    const double max_abs = engine::compare_images(a, b, {}).max_abs;
    EXPECT_GT(max_abs, at_least) << what << ": the images are alike";
    if (!(max_abs > at_least)) {
        ADD_FAILURE() << what << ": images written to "
                      << save_failure_images(a, b, std::vector<uint8_t>{}, what);
    }
}

namespace {
engine::ImageRgba32f to_float(const engine::ImageRgba8& image) {
    engine::ImageRgba32f out;
    out.width = image.width;
    out.height = image.height;
    out.pixels.resize(size_t{image.width} * image.height);
    for (size_t i = 0; i < out.pixels.size() && 4 * i + 3 < image.bytes.size(); ++i) {
        for (int c = 0; c < 4; ++c) {
            out.pixels[i][c] = float(image.bytes[4 * i + size_t(c)]) / 255.0f;
        }
    }
    return out;
}
}  // namespace

void GpuTest::expect_images_equal(const engine::ImageRgba8& actual,
                                  const engine::ImageRgba8& expected, const std::string& what) {
    EXPECT_TRUE(actual.width == expected.width && actual.height == expected.height) << what;
    if (actual.bytes != expected.bytes) {
        ADD_FAILURE() << (what.empty() ? "the images" : what) << " differ; written to "
                      << save_failure_images(to_float(actual), to_float(expected),
                                             std::vector<uint8_t>{}, what);
    }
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
