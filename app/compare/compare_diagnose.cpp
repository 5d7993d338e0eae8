// app/compare/compare_diagnose.cpp — the slips, and the search for the closest.
#include "app/compare/compare_diagnose.h"

namespace app {
namespace {

using engine::SceneParams;

void add(std::vector<Slip>& out, const SceneParams& scene, const std::string& id,
         const std::string& name, const std::function<void(SceneParams&)>& change) {
    SceneParams slipped = scene;
    change(slipped);
    // A slip the renderer would refuse (a strength doubled past its range) is not tried.
    if (!(slipped == scene) && engine::validate(slipped)) {
        out.push_back({id, name, std::move(slipped)});
    }
}

}  // namespace

std::vector<Slip> parameter_slips(const SceneParams& s) {
    std::vector<Slip> out;
    const glm::dvec3 white{1.0, 1.0, 1.0};
    add(out, s, "ambient-missing", "ambient term missing", [](auto& p) { p.material.ambient = 0; });
    add(out, s, "diffuse-missing", "diffuse term missing", [](auto& p) { p.material.diffuse = 0; });
    add(out, s, "specular-missing", "specular term missing",
        [](auto& p) { p.material.specular = 0; });
    add(out, s, "ambient-x2", "ambient x2", [](auto& p) { p.material.ambient *= 2; });
    add(out, s, "ambient-x0.5", "ambient x0.5", [](auto& p) { p.material.ambient *= 0.5; });
    add(out, s, "diffuse-x2", "diffuse x2", [](auto& p) { p.material.diffuse *= 2; });
    add(out, s, "diffuse-x0.5", "diffuse x0.5", [](auto& p) { p.material.diffuse *= 0.5; });
    add(out, s, "specular-x2", "specular x2", [](auto& p) { p.material.specular *= 2; });
    add(out, s, "specular-x0.5", "specular x0.5", [](auto& p) { p.material.specular *= 0.5; });
    add(out, s, "shininess-x2", "shininess x2", [](auto& p) { p.material.shininess *= 2; });
    add(out, s, "shininess-x0.5", "shininess x0.5", [](auto& p) { p.material.shininess *= 0.5; });
    if (s.shading == engine::Shading::kPhong) {
        add(out, s, "gouraud-for-phong", "Gouraud for Phong",
            [](auto& p) { p.shading = engine::Shading::kGouraud; });
    } else {
        add(out, s, "phong-for-gouraud", "Phong for Gouraud",
            [](auto& p) { p.shading = engine::Shading::kPhong; });
    }
    add(out, s, "light-color-forgotten", "light colour forgotten (white)",
        [&](auto& p) { p.light.color = white; });
    add(out, s, "object-color-forgotten", "object colour forgotten (white)",
        [&](auto& p) { p.object_color = white; });
    add(out, s, "lamp-missing", "lamp missing", [](auto& p) { p.light.draw_lamp = false; });
    // The classic mistakes (--mistake), for a scene drawn without one; one that cannot show in
    // this scene renders the scene itself and so is never the closest.
    if (s.mistake == engine::Mistake::kNone) {
        for (const engine::Mistake mistake : engine::kAllMistakes) {
            if (mistake != engine::Mistake::kNone) {
                const std::string name = engine::to_string(mistake);
                add(out, s, "mistake-" + name, "mistake " + name,
                    [mistake](auto& p) { p.mistake = mistake; });
            }
        }
    }
    return out;
}

engine::Result<Diagnosis> diagnose(const SceneParams& scene, const engine::ImageRgba8& candidate,
                                   const std::vector<uint8_t>& mask, const Thresholds& thresholds,
                                   double scene_mean, const SceneRender& render) {
    Diagnosis d;
    d.scene_mean = scene_mean;
    double best = scene_mean;
    for (const Slip& slip : parameter_slips(scene)) {
        auto image = render(slip.scene);
        if (!image) {
            return std::unexpected(image.error());
        }
        d.fits.push_back({slip.id, slip.name, judge(candidate, *image, mask, thresholds)});
        const double mean = d.fits.back().verdict.diff.mean_abs;
        if (mean < best) {
            best = mean;
            d.closest = static_cast<int>(d.fits.size()) - 1;
        }
    }
    return d;
}

}  // namespace app
