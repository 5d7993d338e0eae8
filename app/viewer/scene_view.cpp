// app/viewer/scene_view.cpp — applying a candidate scene, the compare view's lifetime, recording.
#include "app/viewer/scene_view.h"

namespace viewer {

using engine::view::ViewSettings;

engine::Result<SceneView> SceneView::create(const engine::Context& context,
                                            VkRenderPass window_pass, engine::MeshLoader loader,
                                            const engine::SceneParams& first,
                                            const engine::Shortcuts& shortcuts) {
    SceneView v;
    v.context_ = &context;
    v.window_pass_ = window_pass;
    v.loader_ = loader;
    auto single = engine::SceneRenderer::create(context, window_pass, kFramesInFlight, loader);
    if (!single) {
        return std::unexpected(single.error());
    }
    v.single_ = std::move(*single);
    v.shortcuts_ = shortcuts;
    v.single_.set_shortcuts(shortcuts);
    v.applied_ = first;
    return v;
}

engine::Result<void> SceneView::sync_compare(bool needed, FrameLoop& loop) {
    if (needed == compare_.has_value()) {
        return {};
    }
    if (!needed) {
        // Frames in flight still sample its images.
        if (auto idle = loop.wait_idle(); !idle) {
            return idle;
        }
        counters_.float_targets_created += compare_->targets_created();
        compare_.reset();
        ++counters_.compare_views_destroyed;
        return {};
    }
    auto made =
        engine::view::CompareView::create(*context_, window_pass_, kFramesInFlight, loader_);
    if (!made) {
        return std::unexpected(made.error());
    }
    compare_.emplace(std::move(*made));
    compare_->set_shortcuts(shortcuts_);
    ++counters_.compare_views_created;
    return {};
}

engine::Result<std::optional<engine::Error>> SceneView::apply(const engine::SceneParams& candidate,
                                                              const ViewSettings& view, double t,
                                                              FrameLoop& loop) {
    using Refusal = std::optional<engine::Error>;
    if (auto valid = engine::validate(candidate); !valid) {
        return Refusal(valid.error());
    }
    if (!(candidate.mesh == applied_.mesh)) {
        // The old mesh's buffers may still be read by a frame in flight.
        if (auto idle = loop.wait_idle(); !idle) {
            return std::unexpected(idle.error());
        }
    }
    if (auto synced = sync_compare(
            engine::view::needs_float_targets(view, engine::srgb_output(candidate)), loop);
        !synced) {
        return std::unexpected(synced.error());
    }
    auto ready = compare_ ? compare_->prepare(candidate, view, t) : single_.prepare(candidate, t);
    if (!ready) {
        // Back to what was drawn: the renderers kept their mesh, and this re-selects pipelines.
        if (auto synced = sync_compare(
                engine::view::needs_float_targets(view_, engine::srgb_output(applied_)), loop);
            !synced) {
            return std::unexpected(synced.error());
        }
        if (compare_) {
            (void)compare_->prepare(applied_, view_, t);
        } else {
            (void)single_.prepare(applied_, t);
        }
        return Refusal(ready.error());
    }
    applied_ = candidate;
    view_ = view;
    update_description();
    return Refusal{};
}

engine::Result<void> SceneView::record_before_pass(const Frame& frame, double t) {
    if (!compare_) {
        return {};
    }
    return compare_->record_scenes(frame.cmd, frame.slot, applied_, view_, t);
}

void SceneView::record_in_pass(const Frame& frame, VkRect2D region, double /*t*/) {
    if (compare_) {
        compare_->record_composite(frame.cmd, frame.slot, region, view_,
                                   engine::srgb_output(applied_));
        return;
    }
    // apply() prepared applied_ at this t: the renderer records the frame it described then.
    single_.record_draws(frame.cmd, frame.slot, region);
}

const std::vector<engine::MeshPart>& SceneView::mesh_parts() const {
    return compare_ ? compare_->scene().mesh_parts() : single_.mesh_parts();
}

const engine::MeshBounds& SceneView::mesh_bounds() const {
    return compare_ ? compare_->scene().mesh_bounds() : single_.mesh_bounds();
}

size_t SceneView::triangle_count() const {
    return compare_ ? compare_->scene().triangle_count() : single_.triangle_count();
}

void SceneView::update_description() {
    const engine::PipelineKey& key =
        compare_ ? compare_->scene().object_key() : single_.object_key();
    if (described_key_ && *described_key_ == key && described_mode_ == view_.mode &&
        described_compare_ == compare_.has_value()) {
        return;
    }
    described_key_ = key;
    described_mode_ = view_.mode;
    described_compare_ = compare_.has_value();
    if (view_.mode == engine::view::ViewMode::kTerms) {
        description_ = std::string(engine::to_string(key.program == engine::Program::kGouraud
                                                         ? engine::Shading::kGouraud
                                                         : engine::Shading::kPhong)) +
                       ": ambient | diffuse | specular | sum, through the composite";
        return;
    }
    if (view_.mode != engine::view::ViewMode::kSingle) {
        description_ = "phong | gouraud (both), through the composite";
        return;
    }
    description_ = engine::describe(key);
    if (compare_) {
        description_ += ", sRGB through the composite";
    }
}

SceneViewCounters SceneView::counters() const {
    SceneViewCounters c = counters_;
    if (compare_) {
        c.float_targets_created += compare_->targets_created();
    }
    return c;
}

}  // namespace viewer
