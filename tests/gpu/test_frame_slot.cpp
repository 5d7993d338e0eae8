// tests/gpu/test_frame_slot.cpp — engine::FrameSlot, the frame in flight that the offscreen
// renderer and the viewer's frame loop share: a frame is submitted, waited for and timed; a wait
// with nothing submitted is an error, not a hang; a moved-from slot frees nothing (the validation
// layer, which fails a GpuTest for any message, would report a command buffer freed twice or used
// after it was freed).
#include <gtest/gtest.h>

#include <utility>

#include "engine/rendering/frame_slot.h"
#include "tests/support/gpu_fixture.h"

namespace vkshade_test {
namespace {

using engine::FrameSlot;

/// Records an empty frame into command buffer `index` (timestamps 0 and 1 where `timed`).
void record_empty_frame(FrameSlot& slot, uint32_t index, bool timed) {
    auto cmd = slot.begin(index, 0, timed);
    ASSERT_TRUE(cmd.has_value()) << cmd.error().message;
    ASSERT_NE(*cmd, VK_NULL_HANDLE);
    slot.record_time(index, 1);
    auto ended = slot.end(index, 2);
    ASSERT_TRUE(ended.has_value()) << ended.error().message;
}

/// Submits command buffer `index` and waits for it; returns the latency in ms.
double submit_and_wait(FrameSlot& slot, uint32_t index) {
    auto submitted = slot.submit(GpuTest::context().queue(), index);
    EXPECT_TRUE(submitted.has_value()) << submitted.error().message;
    EXPECT_TRUE(slot.pending());
    auto latency = slot.wait();
    EXPECT_TRUE(latency.has_value()) << latency.error().message;
    EXPECT_FALSE(slot.pending());
    return latency.value_or(-1.0);
}

TEST_F(GpuTest, FrameSlotTimesAnEmptyFrameAndReportsItsLatency) {
    auto slot = FrameSlot::create(context(), 1, 2);
    ASSERT_TRUE(slot.has_value()) << slot.error().message;
    ASSERT_TRUE(slot->can_time()) << "lavapipe's queue has timestamps";
    EXPECT_FALSE(slot->pending()) << "a new slot has nothing in flight";
    ASSERT_NO_FATAL_FAILURE(record_empty_frame(*slot, 0, /*timed=*/true));
    EXPECT_GE(submit_and_wait(*slot, 0), 0.0);
    auto gpu = slot->gpu_ms(0, 1);
    ASSERT_TRUE(gpu.has_value()) << gpu.error().message;
    ASSERT_TRUE(gpu->has_value()) << "a timed frame has a GPU time";
    EXPECT_GE(**gpu, 0.0);
    EXPECT_LT(**gpu, 60'000.0) << "an empty frame, timed in ms";
}

TEST_F(GpuTest, FrameSlotGpuTimeFollowsTheCommandBufferSubmittedLast) {
    // The offscreen renderer's layout: [0] untimed, [1] timed, each submitted again as recorded.
    auto slot = FrameSlot::create(context(), 2, 2);
    ASSERT_TRUE(slot.has_value()) << slot.error().message;
    ASSERT_NO_FATAL_FAILURE(record_empty_frame(*slot, 0, /*timed=*/false));
    ASSERT_NO_FATAL_FAILURE(record_empty_frame(*slot, 1, /*timed=*/true));
    for (int round = 0; round < 2; ++round) {
        EXPECT_GE(submit_and_wait(*slot, 1), 0.0);
        auto timed = slot->gpu_ms(0, 1);
        ASSERT_TRUE(timed.has_value()) << timed.error().message;
        EXPECT_TRUE(timed->has_value()) << "round " << round << ": buffer 1 writes timestamps";
        EXPECT_GE(submit_and_wait(*slot, 0), 0.0);
        auto untimed = slot->gpu_ms(0, 1);
        ASSERT_TRUE(untimed.has_value()) << untimed.error().message;
        EXPECT_FALSE(untimed->has_value()) << "round " << round << ": buffer 0 writes none";
    }
}

TEST_F(GpuTest, FrameSlotWaitWithNothingSubmittedIsAnErrorNotAHang) {
    auto slot = FrameSlot::create(context(), 1, 2);
    ASSERT_TRUE(slot.has_value()) << slot.error().message;
    auto never = slot->wait();
    ASSERT_FALSE(never.has_value()) << "a slot never submitted";
    EXPECT_NE(never.error().message.find("not submitted"), std::string::npos)
        << never.error().message;
    ASSERT_NO_FATAL_FAILURE(record_empty_frame(*slot, 0, /*timed=*/true));
    EXPECT_GE(submit_and_wait(*slot, 0), 0.0);
    auto again = slot->wait();
    ASSERT_FALSE(again.has_value()) << "its frame was collected already";
    EXPECT_NE(again.error().message.find("not submitted"), std::string::npos)
        << again.error().message;
}

TEST_F(GpuTest, FrameSlotMovedFromFreesNothing) {
    auto made = FrameSlot::create(context(), 2, 2);
    ASSERT_TRUE(made.has_value()) << made.error().message;
    FrameSlot moved_to;
    {
        FrameSlot first = std::move(*made);
        const VkCommandBuffer cmd = first.command_buffer(1);
        moved_to = std::move(first);  // move assignment into an empty slot
        // The moved-from state is what this test is about.
        EXPECT_EQ(first.command_buffer(0), VK_NULL_HANDLE);  // NOLINT(bugprone-use-after-move)
        EXPECT_EQ(first.command_buffer(1), VK_NULL_HANDLE);
        EXPECT_FALSE(first.pending());
        EXPECT_EQ(moved_to.command_buffer(1), cmd);
    }  // `first` and `*made` are destroyed here: moved from, they free nothing
    // Move assignment over a slot that owns command buffers frees those, and only those.
    auto other = FrameSlot::create(context(), 1, 2);
    ASSERT_TRUE(other.has_value()) << other.error().message;
    *other = std::move(moved_to);
    ASSERT_NO_FATAL_FAILURE(record_empty_frame(*other, 1, /*timed=*/true));
    EXPECT_GE(submit_and_wait(*other, 1), 0.0);
    auto gpu = other->gpu_ms(0, 1);
    ASSERT_TRUE(gpu.has_value()) << gpu.error().message;
    EXPECT_TRUE(gpu->has_value());
}

}  // namespace
}  // namespace vkshade_test
