// engine/view/compare_view.cpp — float targets per slot, both shading modes, the composite.
#include "engine/view/compare_view.h"

#include <array>
#include <utility>

#include "engine/view/pair_layout.h"

namespace engine::view {

namespace {

/// The two scenes a compare view draws: Phong and Gouraud, or the mistake and the correct
/// scene (contrast_for).
std::array<SceneParams, 2> sides(const SceneParams& drawn) {
    std::array<SceneParams, 2> both{drawn, drawn};
    if (contrast_for(drawn.mistake != Mistake::kNone) == Contrast::kMistake) {
        both[1].mistake = Mistake::kNone;
    } else {
        both[0].shading = Shading::kPhong;
        both[1].shading = Shading::kGouraud;
    }
    return both;
}

/// The scene as each image of `settings`' view draws it: the pair view's images are
/// pair_layout's size (and so its aspect), the others the whole region.
SceneParams as_drawn(SceneParams p, const ViewSettings& settings) {
    if (settings.mode == ViewMode::kPair) {
        const PairLayout pair = pair_layout(p.width, p.height);
        p.width = pair.image_width;
        p.height = pair.image_height;
    }
    return p;
}

bool compares(const ViewSettings& settings) {
    return settings.mode != ViewMode::kSingle;
}

}  // namespace

bool needs_float_targets(const ViewSettings& settings, bool srgb) {
    return compares(settings) || srgb;
}

Result<CompareView> CompareView::create(const Context& context, VkRenderPass output_pass,
                                        uint32_t slots, MeshLoader loader, VkPipelineCache cache) {
    CompareView v;
    v.context_ = &context;
    auto depth = choose_depth_format(context);
    if (!depth) {
        return std::unexpected(depth.error());
    }
    v.depth_format_ = *depth;
    auto pass = create_scene_pass(context, *depth);
    if (!pass) {
        return std::unexpected(pass.error());
    }
    v.scene_pass_ = std::move(*pass);
    auto renderer =
        SceneRenderer::create(context, v.scene_pass_.get(), slots, std::move(loader), cache);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    v.renderer_ = std::move(*renderer);
    auto composite = Composite::create(context, output_pass, slots);
    if (!composite) {
        return std::unexpected(composite.error());
    }
    v.composite_ = std::move(*composite);
    v.slots_.resize(slots);
    return v;
}

Result<void> CompareView::prepare(const SceneParams& params, const ViewSettings& settings,
                                  double t) {
    if (!compares(settings)) {
        return renderer_.prepare(params, t);
    }
    const std::array<SceneParams, 2> both = sides(as_drawn(params, settings));
    if (auto first = renderer_.prepare(both[0], t); !first) {
        return first;
    }
    return renderer_.prepare(both[1], t);
}

Result<void> CompareView::ensure_targets(uint32_t slot, VkExtent2D extent, bool both) {
    SlotTargets& t = slots_[slot];
    const VkExtent2D have = t.a.extent();
    const bool resized =
        !t.a.exists() || have.width != extent.width || have.height != extent.height;
    if (!resized && t.b.exists() == both) {
        return {};
    }
    // This slot's previous frame has finished: nothing in flight uses its images.
    for (SceneTarget* target : {&t.a, &t.b}) {
        if (target == &t.b && !both) {
            t.b = SceneTarget{};
            break;
        }
        if (!resized && target->exists()) {
            continue;
        }
        auto fresh = SceneTarget::create(*context_, scene_pass_.get(), depth_format_, extent);
        if (!fresh) {
            return std::unexpected(fresh.error());
        }
        *target = std::move(*fresh);
        ++targets_created_;
    }
    // The single view binds its one image twice: the shader reads only the first.
    composite_.bind_images(slot, t.a.view(), both ? t.b.view() : t.a.view());
    return {};
}

Result<void> CompareView::record_scenes(VkCommandBuffer cmd, uint32_t slot,
                                        const SceneParams& params, const ViewSettings& settings,
                                        double t) {
    const bool both = compares(settings);
    const SceneParams drawn = as_drawn(params, settings);
    const VkExtent2D extent{drawn.width, drawn.height};
    if (auto ready = ensure_targets(slot, extent, both); !ready) {
        return ready;
    }
    SlotTargets& targets = slots_[slot];
    if (!both) {
        if (auto ready = renderer_.prepare(params, t); !ready) {
            return ready;
        }
        renderer_.record(cmd, slot, targets.a.framebuffer(), extent);
        return {};
    }
    // Both draws write the same uniforms into the slot's buffer (only the pipeline differs: the
    // shading, or the mistake, is a pipeline choice).
    const std::array<SceneParams, 2> both_sides = sides(drawn);
    targets.contrast = contrast_for(drawn.mistake != Mistake::kNone);
    if (auto ready = renderer_.prepare(both_sides[0], t); !ready) {
        return ready;
    }
    renderer_.record(cmd, slot, targets.a.framebuffer(), extent);
    if (auto ready = renderer_.prepare(both_sides[1], t); !ready) {
        return ready;
    }
    renderer_.record(cmd, slot, targets.b.framebuffer(), extent);
    return {};
}

void CompareView::record_composite(VkCommandBuffer cmd, uint32_t slot, VkRect2D region,
                                   const ViewSettings& settings, bool srgb) {
    ViewSettings drawn = settings;
    drawn.contrast = slots_[slot].contrast;
    composite_.record(cmd, slot, region, drawn, srgb);
}

}  // namespace engine::view
