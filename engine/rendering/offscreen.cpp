// engine/rendering/offscreen.cpp — frame slots, submission, fences, timestamps and read-back.
#include "engine/rendering/offscreen.h"

#include <cstdint>
#include <cstring>

namespace engine {

namespace {

// Before the render pass, after it, after the read-back copy.
constexpr uint32_t kTimestamps = 3;

}  // namespace

Result<OffscreenRenderer> OffscreenRenderer::create(const Context& context, ColorFormat format,
                                                    uint32_t width, uint32_t height,
                                                    uint32_t frames_in_flight, MeshLoader loader,
                                                    VkPipelineCache cache, ReadBack read_back) {
    // The images and read-back buffers a size needs, against the heaps they come from: a size
    // that cannot fit is bad input, refused before anything is allocated or written.
    const VkDeviceSize pixels = VkDeviceSize{width} * height;
    const VkDeviceSize image_bytes = pixels * (bytes_per_pixel(format) + 4);  // colour + depth
    const VkDeviceSize slot_bytes =
        read_back == ReadBack::kCopy ? pixels * bytes_per_pixel(format) : 0;
    const VkDeviceSize readback_bytes = slot_bytes * frames_in_flight;
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    const Context::Heap local = context.largest_heap_with(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    const Context::Heap host = context.largest_heap_with(VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    const bool fits = local.index == host.index
                          ? image_bytes + readback_bytes <= local.bytes
                          : image_bytes <= local.bytes && readback_bytes <= host.bytes;
    if (!fits) {
        return fail_input(Param::kImageSize,
                          size + " needs " + mebibytes(image_bytes) + " of device memory for its " +
                              "images and " + mebibytes(readback_bytes) + " for " +
                              std::to_string(frames_in_flight) +
                              " read-back buffers; the device's largest heap has " +
                              mebibytes(local.bytes));
    }
    // Running out anyway (other programs hold memory) names the size too.
    const auto with_size = [&](Error e) {
        if (is_out_of_memory(e)) {
            e.message += " (the image size " + size + " needs " +
                         mebibytes(image_bytes + readback_bytes) +
                         " for its images and read-back buffers)";
        }
        return std::unexpected(std::move(e));
    };
    OffscreenRenderer r;
    r.context_ = &context;
    r.read_back_ = read_back;
    auto target = RenderTarget::create(context, format, width, height);
    if (!target) {
        return with_size(target.error());
    }
    r.target_ = std::move(*target);
    auto scene = SceneRenderer::create(context, r.target_.render_pass(), frames_in_flight,
                                       std::move(loader), cache);
    if (!scene) {
        return std::unexpected(scene.error());
    }
    r.scene_ = std::move(*scene);
    for (uint32_t i = 0; i < frames_in_flight; ++i) {
        if (auto slot = r.create_slot(slot_bytes); !slot) {
            return with_size(slot.error());
        }
    }
    return r;
}

Result<void> OffscreenRenderer::create_slot(VkDeviceSize readback_bytes) {
    auto frame = FrameSlot::create(*context_, 2, kTimestamps);
    if (!frame) {
        return std::unexpected(frame.error());
    }
    slots_.emplace_back();
    Slot& s = slots_.back();
    s.frame = std::move(*frame);
    if (readback_bytes > 0) {
        auto readback = Buffer::create(*context_, readback_bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       MemoryUse::kReadback);
        if (!readback) {
            return std::unexpected(readback.error());
        }
        s.readback = std::move(*readback);
    }
    return {};
}

OffscreenRenderer::~OffscreenRenderer() {
    if (context_ == nullptr || slots_.empty()) {
        return;  // moved from (the defaulted move leaves context_ set, but slots_ empty)
    }
    // Everything this renderer submitted must finish before its buffers, images and command
    // buffers (the slots', freed with slots_ after this) go: also work whose vkQueueSubmit
    // reported an error (after VK_ERROR_DEVICE_LOST the submission may still run), which no
    // slot's fence would cover. A lost device returns from the wait in finite time; its result
    // changes nothing here, in teardown.
    (void)vkQueueWaitIdle(context_->queue());
}

Result<uint32_t> OffscreenRenderer::submit(const SceneParams& params, double t,
                                           FrameContent content, GpuTime gpu) {
    const uint32_t index = next_slot_;
    Slot& s = slots_[index];
    if (s.frame.pending()) {
        if (auto waited = wait(index); !waited) {
            return std::unexpected(waited.error());
        }
    }
    const bool timed = gpu == GpuTime::kMeasure && s.frame.can_time();
    Recording& rec = s.recordings[timed ? 1 : 0];
    std::optional<CoveredFrame> covered;  // this frame, for the next one's kept colour
    if (frame_pass_ != nullptr) {
        // The pass writes this frame's uniforms and annotations while it records.
        auto recorded = record_slot(index, timed, [&](VkCommandBuffer cmd) {
            return frame_pass_->record(cmd, index, target_, params, t);
        });
        if (!recorded) {
            return std::unexpected(recorded.error());
        }
    } else {
        if (auto prepared = scene_.prepare(params, t); !prepared) {
            return std::unexpected(prepared.error());
        }
        RecordedPass pass = scene_.pass_for(target_.framebuffer(), target_.extent());
        if (content == FrameContent::kClearOnly) {
            pass.object_pipeline = VK_NULL_HANDLE;
            pass.lamp_pipeline = VK_NULL_HANDLE;
            pass.overlays = {};
        }
        const uint64_t version = scene_.params_version();
        pass.keep_colour = keeps_colour(shortcuts_, pass, version, covered_);
        covered = covered_frame(pass, version);
        if (!resubmits(shortcuts_, rec.recorded, pass)) {
            auto recorded = record_slot(index, timed, [&](VkCommandBuffer cmd) -> Result<void> {
                scene_.record_pass(cmd, index, pass);
                return {};
            });
            if (!recorded) {
                return std::unexpected(recorded.error());
            }
            rec.recorded = pass;
        }
        scene_.update_uniforms(index);
    }
    if (auto submitted = s.frame.submit(context_->queue(), timed ? 1 : 0); !submitted) {
        covered_.reset();  // what the colour image holds may be unknown: the next frame clears
        return std::unexpected(submitted.error());
    }
    if (rec.recorded && rec.recorded->keep_colour) {
        ++counters_.colour_kept_frames;
    }
    covered_ = covered;
    ++counters_.frames_submitted;
    next_slot_ = (next_slot_ + 1) % static_cast<uint32_t>(slots_.size());
    return index;
}

void OffscreenRenderer::set_shortcuts(const Shortcuts& shortcuts) {
    shortcuts_ = shortcuts;
    scene_.set_shortcuts(shortcuts, target_.depth_free_pass(), target_.kept_colour_pass());
    covered_.reset();
}

template <typename Draw>
Result<void> OffscreenRenderer::record_slot(uint32_t index, bool timed, Draw&& draw) {
    Slot& s = slots_[index];
    const uint32_t buffer = timed ? 1 : 0;
    s.recordings[buffer].recorded.reset();
    // Not ONE_TIME_SUBMIT: with re-submission the buffer is submitted again for every frame with
    // the same pass.
    // GPU time brackets the render pass alone (clear, draws, store); the read-back copy has its
    // own pair, so a frame's "GPU ms" means the same with and without read-back.
    auto cmd = s.frame.begin(buffer, 0, timed);
    if (!cmd) {
        return std::unexpected(cmd.error());
    }
    if (auto drawn = draw(*cmd); !drawn) {
        return drawn;  // the slot holds no recording (its pass was reset)
    }
    s.frame.record_time(buffer, 1);
    if (s.readback) {
        target_.record_copy_to(*cmd, s.readback);
        s.frame.record_time(buffer, 2);
    }
    if (auto ended = s.frame.end(buffer, s.readback ? 3 : 2); !ended) {
        return ended;
    }
    ++counters_.command_buffers_recorded;
    return {};
}

Result<FrameTiming> OffscreenRenderer::wait(uint32_t index) {
    Slot& s = slots_[index];
    auto latency = s.frame.wait();
    if (!latency) {
        return std::unexpected(latency.error());
    }
    FrameTiming timing;
    timing.latency_ms = *latency;
    if (auto stamps = read_timestamps(s, timing); !stamps) {
        return std::unexpected(stamps.error());
    }
    return timing;
}

Result<void> OffscreenRenderer::read_timestamps(const Slot& s, FrameTiming& timing) const {
    auto gpu = s.frame.gpu_ms(0, 1);
    if (!gpu) {
        return std::unexpected(gpu.error());
    }
    if (*gpu) {
        timing.gpu_ms = **gpu;
    }
    if (s.readback) {
        auto copy = s.frame.gpu_ms(1, 2);
        if (!copy) {
            return std::unexpected(copy.error());
        }
        if (*copy) {
            timing.copy_ms = **copy;
        }
    }
    return {};
}

Result<ImageRgba8> OffscreenRenderer::read_rgba8(uint32_t slot) const {
    if (read_back_ == ReadBack::kNone) {
        return fail(Error::Kind::kVulkan, "read_rgba8 on a renderer without read-back");
    }
    return target_.read_rgba8(slots_[slot].readback);
}

Result<std::span<const uint8_t>> OffscreenRenderer::mapped_rgba8(uint32_t slot) const {
    if (read_back_ == ReadBack::kNone) {
        return fail(Error::Kind::kVulkan, "mapped_rgba8 on a renderer without read-back");
    }
    if (target_.format() == ColorFormat::kRgba32f) {
        return fail(Error::Kind::kVulkan, "mapped_rgba8 needs an 8-bit render target");
    }
    const Buffer& buffer = slots_[slot].readback;
    if (auto r = buffer.invalidate(); !r) {
        return std::unexpected(r.error());
    }
    return std::span<const uint8_t>(static_cast<const uint8_t*>(buffer.mapped()),
                                    static_cast<size_t>(target_.image_bytes()));
}

Result<ImageRgba32f> OffscreenRenderer::read_rgba32f(uint32_t slot) const {
    if (read_back_ == ReadBack::kNone) {
        return fail(Error::Kind::kVulkan, "read_rgba32f on a renderer without read-back");
    }
    return target_.read_rgba32f(slots_[slot].readback);
}

Result<ImageRgba32f> OffscreenRenderer::render_rgba32f(const SceneParams& params, double t) {
    auto slot = submit(params, t);
    if (!slot) {
        return std::unexpected(slot.error());
    }
    if (auto timing = wait(*slot); !timing) {
        return std::unexpected(timing.error());
    }
    return read_rgba32f(*slot);
}

Result<ImageRgba8> OffscreenRenderer::render_rgba8(const SceneParams& params, double t) {
    auto slot = submit(params, t);
    if (!slot) {
        return std::unexpected(slot.error());
    }
    if (auto timing = wait(*slot); !timing) {
        return std::unexpected(timing.error());
    }
    return read_rgba8(*slot);
}

}  // namespace engine
