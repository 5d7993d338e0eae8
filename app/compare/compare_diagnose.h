// app/compare/compare_diagnose.h — `vkshade compare --diagnose`: when an image does not match,
// which common parameter slip explains it best. Each slip is the scene with one parameter as a
// student typically gets it wrong (a term missing, a strength or the shininess off by a factor
// of two, the other shading frequency, the light or object colour left white, the lamp missing)
// or one of the classic mistakes (--mistake), rendered like the scene and measured against the
// image.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/compare/compare_rule.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/scene/scene_params.h"

namespace app {

/// One slip: a name for the line, an id for compare.json, and the scene with it.
struct Slip {
    std::string id;    ///< "specular-missing", "mistake-reflect-sign"
    std::string name;  ///< "specular term missing", "mistake reflect-sign"
    engine::SceneParams scene;
};

/// The slips that change `scene` (a term already 0 has no "missing" slip, a white light no
/// "light colour forgotten"), in a fixed order.
std::vector<Slip> parameter_slips(const engine::SceneParams& scene);

/// How one slip's rendering measures up against the image.
struct SlipFit {
    std::string id, name;
    Verdict verdict;  ///< the image judged against the slip's rendering, by the same rule
};

struct Diagnosis {
    std::vector<SlipFit> fits;  ///< every slip, in parameter_slips' order
    int closest = -1;           ///< index of the smallest mean |difference|; -1 when none is
                                ///< smaller than the scene's own
    double scene_mean = 0.0;    ///< the scene as given, for comparison
};

/// Renders each slip with `render` and judges `candidate` against it outside `mask` (the scene's
/// band) with `thresholds`.
using SceneRender = std::function<engine::Result<engine::ImageRgba8>(const engine::SceneParams&)>;
engine::Result<Diagnosis> diagnose(const engine::SceneParams& scene,
                                   const engine::ImageRgba8& candidate,
                                   const std::vector<uint8_t>& mask, const Thresholds& thresholds,
                                   double scene_mean, const SceneRender& render);

}  // namespace app
