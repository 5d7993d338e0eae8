// tests/gpu/test_validation_canaries.cpp — the validation checks the GPU tests rely on are on and
// can fail (issue 13.6): a deliberate mistake each must report.
//
// The GPU fixture fails a test for messages during it, every test for messages while the shared
// context is created, and the run for messages while it is destroyed (tests/support/
// gpu_fixture.h). These canaries prove that the last two kinds are seen at all, and that the
// gpu_tests_sync_validation run really has synchronization validation on.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "engine/core/buffer.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

TEST(ValidationCanary, AnObjectLeftAliveIsReportedWhenItsDeviceIsDestroyed) {
    uint32_t messages = 0;
    std::string first;
    engine::ContextOptions options = validating_context_options();
    options.print_messages = false;  // expected: kept out of the log
    options.on_message = [&](bool, std::string_view text) {
        if (messages++ == 0) {
            first = std::string(text);
        }
    };
    {
        auto context = engine::Context::create(options);
        ASSERT_TRUE(context.has_value()) << context.error().message;
        EXPECT_EQ(messages, 0u) << "creating a context is clean: " << first;
        VkSamplerCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
        VkSampler sampler = VK_NULL_HANDLE;
        ASSERT_EQ(vkCreateSampler(context->device(), &info, nullptr, &sampler), VK_SUCCESS);
        EXPECT_EQ(messages, 0u) << first;
        // The sampler is left alive on purpose: the context's destruction must report it.
    }
    EXPECT_GE(messages, 1u) << "vkDestroyDevice did not report the sampler left alive";
    EXPECT_NE(first.find("VkSampler"), std::string::npos) << first;
}

TEST_F(GpuTest, SynchronizationValidationReportsAHazardExactlyWhenItIsOn) {
    // Two transfer writes to one buffer with no barrier between them: a write-after-write hazard
    // that only synchronization validation reports.
    auto buffer = engine::Buffer::create(context(), 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                         engine::MemoryUse::kDeviceLocal);
    ASSERT_TRUE(buffer.has_value()) << buffer.error().message;
    const VkBuffer target = buffer->get();
    auto done = context().submit_and_wait([&](VkCommandBuffer cmd) {
        vkCmdFillBuffer(cmd, target, 0, 256, 1u);
        vkCmdFillBuffer(cmd, target, 0, 256, 2u);
    });
    ASSERT_TRUE(done.has_value()) << done.error().message;
    const engine::ValidationCounts seen = accept_expected_messages();
    if (synchronization_validation_requested()) {
        EXPECT_GE(seen.errors, 1u) << "VKSHADE_SYNC_VALIDATION=1, yet the hazard was not reported: "
                                      "synchronization validation is not on";
    } else {
        EXPECT_EQ(seen.total(), 0u) << "plain validation does not see hazards: that is why "
                                       "gpu_tests_sync_validation runs these tests again";
    }
}

}  // namespace
}  // namespace vkshade_test
