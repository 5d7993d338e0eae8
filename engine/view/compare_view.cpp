// engine/view/compare_view.cpp — float targets per slot, both shading modes or each term, the
// composite.
#include "engine/view/compare_view.h"

#include <array>
#include <utility>

#include "engine/view/pair_layout.h"
#include "engine/view/terms_layout.h"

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

/// Image `index` of the view: Phong or Gouraud (or the mistake and the correct scene) in the
/// two-image views; the terms view's ambient, diffuse and specular alone, then all three (its
/// own shading mode).
SceneParams image_params(SceneParams p, const ViewSettings& settings, size_t index) {
    if (settings.mode != ViewMode::kTerms) {
        return sides(p)[index == 0 ? 0 : 1];
    }
    p.terms = index < 3 ? Terms{index == 0, index == 1, index == 2} : Terms{};
    return p;
}

/// The scene as each image of `settings`' view draws it: the pair and terms views' images are
/// their layout's size (and so its aspect), the others the whole region.
SceneParams as_drawn(SceneParams p, const ViewSettings& settings) {
    if (settings.mode == ViewMode::kPair) {
        const PairLayout pair = pair_layout(p.width, p.height);
        p.width = pair.image_width;
        p.height = pair.image_height;
    } else if (settings.mode == ViewMode::kTerms) {
        const TermsLayout terms = terms_layout(p.width, p.height);
        p.width = terms.image_width;
        p.height = terms.image_height;
    }
    return p;
}

/// How many scene images the view draws.
size_t image_count(const ViewSettings& settings) {
    switch (settings.mode) {
        case ViewMode::kSingle:
            return 1;
        case ViewMode::kTerms:
            return 4;
        case ViewMode::kSplit:
        case ViewMode::kDifference:
        case ViewMode::kPair:
            break;
    }
    return 2;
}

}  // namespace

bool needs_float_targets(const ViewSettings& settings, bool srgb) {
    return image_count(settings) > 1 || srgb;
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
    const size_t count = image_count(settings);
    if (count == 1) {
        return renderer_.prepare(params, t);
    }
    const SceneParams drawn = as_drawn(params, settings);
    for (size_t i = 0; i < count; ++i) {
        if (auto ready = renderer_.prepare(image_params(drawn, settings, i), t); !ready) {
            return ready;
        }
    }
    return {};
}

Result<void> CompareView::ensure_targets(uint32_t slot, VkExtent2D extent, size_t count) {
    SlotTargets& t = slots_[slot];
    const VkExtent2D have = t.images[0].extent();
    const bool resized =
        !t.images[0].exists() || have.width != extent.width || have.height != extent.height;
    bool changed = resized;
    // This slot's previous frame has finished: nothing in flight uses its images.
    for (size_t i = 0; i < t.images.size(); ++i) {
        SceneTarget& target = t.images[i];
        if (i >= count) {
            changed = changed || target.exists();
            target = SceneTarget{};
            continue;
        }
        if (!resized && target.exists()) {
            continue;
        }
        auto fresh = SceneTarget::create(*context_, scene_pass_.get(), depth_format_, extent);
        if (!fresh) {
            return std::unexpected(fresh.error());
        }
        target = std::move(*fresh);
        ++targets_created_;
        changed = true;
    }
    if (!changed) {
        return {};
    }
    // The views of fewer images bind their first image in the unused bindings: the shader reads
    // only those it draws.
    const auto view = [&](size_t i) { return t.images[i < count ? i : 0].view(); };
    composite_.bind_images(slot, view(0), view(1), view(2), view(3));
    return {};
}

Result<void> CompareView::record_scenes(VkCommandBuffer cmd, uint32_t slot,
                                        const SceneParams& params, const ViewSettings& settings,
                                        double t) {
    const size_t count = image_count(settings);
    const SceneParams drawn = as_drawn(params, settings);
    const VkExtent2D extent{drawn.width, drawn.height};
    if (auto ready = ensure_targets(slot, extent, count); !ready) {
        return ready;
    }
    SlotTargets& targets = slots_[slot];
    if (count == 1) {
        if (auto ready = renderer_.prepare(params, t); !ready) {
            return ready;
        }
        renderer_.record(cmd, slot, targets.images[0].framebuffer(), extent);
        return {};
    }
    // Every draw writes the same uniforms into the slot's buffer (only the pipeline differs: the
    // shading mode, the mistake, or the terms compiled in).
    targets.contrast = contrast_for(drawn.mistake != Mistake::kNone);
    for (size_t i = 0; i < count; ++i) {
        if (auto ready = renderer_.prepare(image_params(drawn, settings, i), t); !ready) {
            return ready;
        }
        renderer_.record(cmd, slot, targets.images[i].framebuffer(), extent);
    }
    return {};
}

void CompareView::record_composite(VkCommandBuffer cmd, uint32_t slot, VkRect2D region,
                                   const ViewSettings& settings, bool srgb) {
    ViewSettings drawn = settings;
    drawn.contrast = slots_[slot].contrast;
    composite_.record(cmd, slot, region, drawn, srgb);
}

}  // namespace engine::view
