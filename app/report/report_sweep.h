// app/report/report_sweep.h — the error-against-run-time sweep of `vkshade report`.
//
// One UV sphere of radius 1 per tessellation (rings r, segments 2r), rendered on the GPU to
// RGBA32F in both shading modes (Gouraud, Phong) at every shininess, plus two extra series at one
// shininess (extra_series_shininess): flat shading, and Blinn-Phong per fragment; each case is
// compared with the exact sphere shaded by its own reflection model
// (engine/reference/sphere_truth.h) on the pixels both cover minus a 1-pixel band at their
// silhouettes. Each case is also timed: GPU time from timestamp queries and CPU wall time per
// frame, the median of `frames` frames after one warm-up frame.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/shard_option.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/image/image_compare.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace app {

struct SweepConfig {
    std::vector<int> rings;  ///< latitude bands; segments are twice as many
    std::vector<double> shininess;
    uint32_t width = 800;
    uint32_t height = 600;
    int frames = 10;  ///< timed frames per case (the median is reported), >= 10
};

/// rings 8..512 × shininess 8, 32, 128, 512 at 800×600, 20 timed frames per case.
SweepConfig default_sweep();
/// The small sweep the tests run: rings 8..256 × shininess 32, 512 at 320×240.
SweepConfig quick_sweep();

/// The scene of every case: the default scene with the sphere mesh, no lamp, a black background
/// (so that the mesh's coverage is where the image is not black: the ambient term is > 0).
engine::SceneParams sweep_scene(int rings, double shininess, engine::Shading shading,
                                uint32_t width, uint32_t height,
                                engine::LightingModel lighting = engine::LightingModel::kPhong);

/// The shininess of the extra series (flat shading, Blinn-Phong): the config's nearest to 32.
double extra_series_shininess(const SweepConfig& config);

struct CaseResult {
    int rings = 0;
    int segments = 0;
    double shininess = 0.0;
    engine::Shading shading = engine::Shading::kPhong;
    engine::LightingModel lighting = engine::LightingModel::kPhong;
    uint64_t triangles = 0;
    engine::ImageErrorStats error;
    double band_fraction = 0.0;  ///< of the pixels either covers, the share left out of the metrics
    uint64_t non_finite = 0;
    double gpu_ms = 0.0;  ///< median over the timed frames
    double cpu_ms = 0.0;  ///< median wall time per frame: record, submit, wait, read back
    int frames = 0;
};

/// Angle between smooth vertex normals and the analytic sphere normals, in degrees.
struct NormalErrorRow {
    int rings = 0;
    engine::NormalWeighting weighting = engine::NormalWeighting::kUnweighted;
    double max_deg = 0.0;
    double mean_deg = 0.0;
};

/// Per-pixel error (max over RGB of |GPU − truth|, NaN where masked) of one case, for heat maps,
/// with the GPU image itself.
struct ErrorMap {
    int rings = 0;
    double shininess = 0.0;
    engine::Shading shading = engine::Shading::kPhong;
    uint32_t width = 0, height = 0;
    std::vector<float> error;
    engine::ImageRgba32f image;
};

struct SweepResult {
    SweepConfig config;
    std::vector<CaseResult> cases;
    std::vector<NormalErrorRow> normals;
    std::vector<ErrorMap> maps;
    double wall_s = 0.0;
};

/// Called after each case with (done, total) for progress output; may be empty.
using SweepProgress = std::function<void(size_t, size_t)>;

/// The number of cases of `config`: rings × (shininess × the two shading modes + the two extra
/// series).
size_t sweep_case_count(const SweepConfig& config);

/// Runs the sweep on `context` (only the cases numbered `cases`, in the sweep's order, when given:
/// a `vkshade report --shard`; normals are then left to the merge). Fails on a Vulkan error or
/// when the device has no timestamps.
engine::Result<SweepResult> run_sweep(const engine::Context& context, const SweepConfig& config,
                                      const SweepProgress& progress = {},
                                      const std::optional<Block>& cases = std::nullopt);

/// The angular error of each weighting's vertex normals on the sphere of every `rings`.
std::vector<NormalErrorRow> normal_errors(const std::vector<int>& rings);

/// The coarsest tessellation of `shading` (with the `lighting` model) at `shininess` whose RMSE is
/// <= threshold, if any: the cheapest way to reach it, since run time grows with the triangle
/// count (choosing by the measured times instead would let timing noise between neighbouring
/// tessellations pick the answer).
std::optional<CaseResult> coarsest_reaching(
    const SweepResult& result, double shininess, engine::Shading shading, double threshold,
    engine::LightingModel lighting = engine::LightingModel::kPhong);

/// Least-squares slope of log(RMSE) against log(rings) for `shading` (with the `lighting` model)
/// at `shininess` over the cases with rings >= min_rings; nullopt with fewer than two such cases.
std::optional<double> loglog_slope(const SweepResult& result, double shininess,
                                   engine::Shading shading, int min_rings,
                                   engine::LightingModel lighting = engine::LightingModel::kPhong);

/// A case's series as tables name it: "gouraud", "phong", "flat", "phong, blinn-phong".
std::string series_name(const CaseResult& c);

/// The first tessellation of the asymptotic range at `shininess`: where the ring spacing π/r is
/// below the highlight's angular half-width, about 1/√s, so the error's Taylor expansion holds.
int asymptotic_min_rings(double shininess);

const char* to_string(engine::NormalWeighting weighting);

}  // namespace app
