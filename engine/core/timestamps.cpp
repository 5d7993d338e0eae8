// engine/core/timestamps.cpp — timestamp queries with their results copied by the command buffer.
#include "engine/core/timestamps.h"

#include <cstring>
#include <utility>

namespace engine {

namespace {

// `count` timestamp queries, or an empty handle where the queue has none.
Result<QueryPoolHandle> create_pool(const Context& context, uint32_t count) {
    if (context.device_info().timestamp_period_ns <= 0.0f) {
        return QueryPoolHandle{};
    }
    VkQueryPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = count;
    VkQueryPool pool = VK_NULL_HANDLE;
    if (VkResult r = vkCreateQueryPool(context.device(), &info, nullptr, &pool); r != VK_SUCCESS) {
        return vk_fail("vkCreateQueryPool", r);
    }
    return QueryPoolHandle(context.device(), pool);
}

}  // namespace

Result<TimestampQueries> TimestampQueries::create(const Context& context, uint32_t count) {
    if (count == 0 || count > kMaxCount) {
        return fail(Error::Kind::kVulkan, "TimestampQueries::create: count must be 1 to 4");
    }
    TimestampQueries q;
    auto pool = create_pool(context, count);
    if (!pool) {
        return std::unexpected(pool.error());
    }
    if (!*pool) {
        return q;  // no timestamps on this queue: frames have no GPU time
    }
    q.pool_ = std::move(*pool);
    auto results = Buffer::create(context, VkDeviceSize{count} * sizeof(uint64_t),
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::kReadback);
    if (!results) {
        return std::unexpected(results.error());
    }
    q.results_ = std::move(*results);
    // Zero until a frame writes them: a slot read before its first frame gives no time.
    std::memset(q.results_.mapped(), 0, count * sizeof(uint64_t));
    q.count_ = count;
    q.period_ms_ = double(context.device_info().timestamp_period_ns) * 1e-6;
    return q;
}

void TimestampQueries::record_reset(VkCommandBuffer cmd) const {
    vkCmdResetQueryPool(cmd, pool_.get(), 0, count_);
}

void TimestampQueries::record_write(VkCommandBuffer cmd, VkPipelineStageFlagBits stage,
                                    uint32_t query) const {
    vkCmdWriteTimestamp(cmd, stage, pool_.get(), query);
}

void TimestampQueries::record_copy(VkCommandBuffer cmd, uint32_t written) const {
    // WAIT: each result is complete when copied. The copy is a transfer, whose writes reach the
    // host through the buffer's barrier and the fence.
    vkCmdCopyQueryPoolResults(cmd, pool_.get(), 0, written, results_.get(), 0, sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
    results_.record_transfer_to_host(cmd);
}

Result<std::optional<double>> TimestampQueries::ms_between(uint32_t from, uint32_t to) const {
    if (!pool_ || from >= count_ || to >= count_) {
        return std::optional<double>{};
    }
    if (auto visible = results_.invalidate(); !visible) {
        return std::unexpected(visible.error());
    }
    uint64_t stamps[kMaxCount] = {};
    std::memcpy(stamps, results_.mapped(), count_ * sizeof(uint64_t));
    if (stamps[to] < stamps[from]) {
        return std::optional<double>{};
    }
    return std::optional<double>(double(stamps[to] - stamps[from]) * period_ms_);
}

}  // namespace engine
