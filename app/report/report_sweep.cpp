// app/report/report_sweep.cpp — renders, times and measures every case of the report's sweep.
#include "app/report/report_sweep.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "app/common/stats.h"
#include "engine/reference/sphere_truth.h"
#include "engine/rendering/offscreen.h"

namespace app {
namespace {

using engine::Shading;

/// The extra series, at extra_series_shininess only: the third shading frequency and the second
/// reflection model.
struct ExtraSeries {
    Shading shading;
    engine::LightingModel lighting;
};
constexpr std::array<ExtraSeries, 2> kExtraSeries{
    {{Shading::kFlat, engine::LightingModel::kPhong},
     {Shading::kPhong, engine::LightingModel::kBlinnPhong}}};

double now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// The mesh of a sweep scene: the UV sphere of radius 1 (make_mesh would build radius 0.5).
engine::Result<engine::Mesh> load_sweep_mesh(const engine::MeshParams& params) {
    return engine::make_sphere(params.sphere_rings, params.sphere_segments, 1.0f);
}

/// Where the sweep keeps an error map: a coarse Gouraud sphere that misses the highest
/// shininess's highlight next to the Phong sphere of the same mesh, and a mid tessellation at
/// shininess 32.
bool wants_map(const SweepConfig& config, int rings, double shininess) {
    const double highest = *std::max_element(config.shininess.begin(), config.shininess.end());
    return (rings == 16 && shininess == highest) || (rings == 64 && shininess == 32.0);
}

ErrorMap make_map(const CaseResult& c, const engine::ImageRgba32f& gpu,
                  const engine::ImageRgba32f& truth, const std::vector<uint8_t>& mask) {
    ErrorMap map{c.rings, c.shininess, c.shading, gpu.width, gpu.height, {}, gpu};
    map.error.resize(gpu.pixels.size());
    for (size_t i = 0; i < gpu.pixels.size(); ++i) {
        float e = std::numeric_limits<float>::quiet_NaN();
        if (mask[i] == 0) {
            const glm::vec4 d = glm::abs(gpu.pixels[i] - truth.pixels[i]);
            e = std::max({d.r, d.g, d.b});
        }
        map.error[i] = e;
    }
    return map;
}

struct Timings {
    double gpu_ms = 0.0;
    double cpu_ms = 0.0;
};

/// One warm-up frame (mesh upload, pipeline creation), then `frames` timed ones; the pixels of
/// the last stay readable in `slot`.
engine::Result<Timings> time_frames(engine::OffscreenRenderer& renderer,
                                    const engine::SceneParams& params, int frames, uint32_t& slot) {
    std::vector<double> gpu, cpu;
    for (int i = 0; i <= frames; ++i) {
        const double start = now_s();
        auto submitted = renderer.submit(params, 0.0);
        if (!submitted) {
            return std::unexpected(submitted.error());
        }
        auto timing = renderer.wait(*submitted);
        if (!timing) {
            return std::unexpected(timing.error());
        }
        slot = *submitted;
        if (i == 0) {
            continue;
        }
        cpu.push_back((now_s() - start) * 1000.0);
        if (!timing->gpu_ms) {
            return engine::fail(engine::Error::Kind::kNoDevice,
                                "the device returned no timestamps; the report needs GPU times");
        }
        gpu.push_back(*timing->gpu_ms);
    }
    return Timings{median(gpu), median(cpu)};
}

/// Renders, times and measures one case against the exact sphere.
engine::Result<CaseResult> run_case(engine::OffscreenRenderer& renderer, const SweepConfig& config,
                                    const engine::SceneParams& params,
                                    const engine::SphereTruthImage& truth, SweepResult& out) {
    uint32_t slot = 0;
    auto timings = time_frames(renderer, params, config.frames, slot);
    if (!timings) {
        return std::unexpected(timings.error());
    }
    auto gpu = renderer.read_rgba32f(slot);
    if (!gpu) {
        return std::unexpected(gpu.error());
    }
    CaseResult c;
    c.rings = params.mesh.sphere_rings;
    c.segments = params.mesh.sphere_segments;
    c.shininess = params.material.shininess;
    c.shading = params.shading;
    c.lighting = params.lighting;
    c.triangles = renderer.scene().triangle_count();
    c.gpu_ms = timings->gpu_ms;
    c.cpu_ms = timings->cpu_ms;
    c.frames = config.frames;
    c.non_finite = engine::count_non_finite(*gpu);
    // The background is black and the ambient term is not: a pixel the mesh covers has red > 0.
    std::vector<uint8_t> covered(gpu->pixels.size());
    uint64_t either = 0;
    for (size_t i = 0; i < covered.size(); ++i) {
        covered[i] = gpu->pixels[i].r > 0.0f ? 1 : 0;
        either += (covered[i] != 0 || truth.covered[i] != 0) ? 1u : 0u;
    }
    const std::vector<uint8_t> mask =
        engine::both_covered_mask(covered, truth.covered, params.width, params.height);
    c.error = engine::compare_images(*gpu, truth.color, mask);
    c.band_fraction = either > 0 ? double(either - c.error.compared) / double(either) : 0.0;
    const bool base_series =
        c.shading != Shading::kFlat && c.lighting == engine::LightingModel::kPhong;
    if (base_series && wants_map(config, c.rings, c.shininess)) {
        out.maps.push_back(make_map(c, *gpu, truth.color, mask));
    }
    return c;
}

}  // namespace

SweepConfig default_sweep() {
    return SweepConfig{{8, 16, 32, 64, 128, 256, 512}, {8.0, 32.0, 128.0, 512.0}, 800, 600, 20};
}

SweepConfig quick_sweep() {
    return SweepConfig{{8, 16, 32, 64, 128, 256}, {32.0, 512.0}, 320, 240, 10};
}

engine::SceneParams sweep_scene(int rings, double shininess, Shading shading, uint32_t width,
                                uint32_t height, engine::LightingModel lighting) {
    engine::SceneParams p;
    p.shading = shading;
    p.lighting = lighting;
    // Built by load_sweep_mesh through the renderer's mesh-loader hook; the path only names it.
    p.mesh.kind = engine::MeshKind::kObj;
    p.mesh.obj_path = "vkshade-report:uv-sphere-radius-1";
    p.mesh.sphere_rings = rings;
    p.mesh.sphere_segments = 2 * rings;
    p.material.shininess = shininess;
    p.light.draw_lamp = false;
    p.clear_color = glm::dvec3(0.0);
    p.width = width;
    p.height = height;
    return p;
}

double extra_series_shininess(const SweepConfig& config) {
    double best = config.shininess.empty() ? 32.0 : config.shininess.front();
    for (double s : config.shininess) {
        best = std::abs(s - 32.0) < std::abs(best - 32.0) ? s : best;
    }
    return best;
}

size_t sweep_case_count(const SweepConfig& config) {
    return config.rings.size() * (config.shininess.size() * 2 + kExtraSeries.size());
}

std::string series_name(const CaseResult& c) {
    std::string name = engine::to_string(c.shading);
    if (c.lighting != engine::LightingModel::kPhong) {
        name += std::string(", ") + engine::to_string(c.lighting);
    }
    return name;
}

engine::Result<SweepResult> run_sweep(const engine::Context& context, const SweepConfig& config,
                                      const SweepProgress& progress,
                                      const std::optional<Block>& cases) {
    const double start = now_s();
    SweepResult out;
    out.config = config;
    auto renderer = engine::OffscreenRenderer::create(
        context, engine::ColorFormat::kRgba32f, config.width, config.height, 1, load_sweep_mesh);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    renderer->set_shortcuts(engine::Shortcuts::all());  // its times are the capture's
    // The truth depends on the shininess and the reflection model only: one ray-cast per
    // shininess (and one for Blinn-Phong) serves every mesh; a shard casts only those its cases
    // need.
    std::vector<std::optional<engine::SphereTruthImage>> truths(config.shininess.size());
    std::optional<engine::SphereTruthImage> blinn_truth;
    const Block block = cases.value_or(Block{0, static_cast<int>(sweep_case_count(config))});
    const auto total = static_cast<size_t>(block.size());
    int index = -1;
    const auto run = [&](const engine::SceneParams& params,
                         std::optional<engine::SphereTruthImage>& truth) -> engine::Result<void> {
        if (++index < block.begin || index >= block.end) {
            return {};
        }
        if (!truth) {
            engine::SceneParams truth_scene = params;
            truth_scene.shading = Shading::kPhong;
            truth = engine::render_sphere_truth(truth_scene, engine::Sphere{});
        }
        auto c = run_case(*renderer, config, params, *truth, out);
        if (!c) {
            return std::unexpected(c.error());
        }
        out.cases.push_back(*c);
        if (progress) {
            progress(out.cases.size(), total);
        }
        return {};
    };
    const double extra = extra_series_shininess(config);
    const size_t extra_k =
        static_cast<size_t>(std::find(config.shininess.begin(), config.shininess.end(), extra) -
                            config.shininess.begin());
    // Rings outermost: the renderer uploads each mesh once and reuses it for the other cases.
    for (int rings : config.rings) {
        for (Shading shading : {Shading::kGouraud, Shading::kPhong}) {
            for (size_t k = 0; k < config.shininess.size(); ++k) {
                if (auto done = run(sweep_scene(rings, config.shininess[k], shading, config.width,
                                                config.height),
                                    truths[k]);
                    !done) {
                    return std::unexpected(done.error());
                }
            }
        }
        for (const ExtraSeries& series : kExtraSeries) {
            const bool blinn = series.lighting == engine::LightingModel::kBlinnPhong;
            std::optional<engine::SphereTruthImage> none;
            std::optional<engine::SphereTruthImage>& truth =
                blinn ? blinn_truth : (extra_k < truths.size() ? truths[extra_k] : none);
            if (auto done = run(sweep_scene(rings, extra, series.shading, config.width,
                                            config.height, series.lighting),
                                truth);
                !done) {
                return std::unexpected(done.error());
            }
        }
    }
    if (!cases) {
        out.normals = normal_errors(config.rings);
    }
    out.wall_s = now_s() - start;
    return out;
}

std::vector<NormalErrorRow> normal_errors(const std::vector<int>& rings) {
    std::vector<NormalErrorRow> rows;
    for (int r : rings) {
        for (auto w : {engine::NormalWeighting::kUnweighted, engine::NormalWeighting::kArea,
                       engine::NormalWeighting::kAngle}) {
            const engine::Mesh mesh = engine::make_sphere(r, 2 * r, 1.0f, w);
            NormalErrorRow row{r, w, 0.0, 0.0};
            for (const engine::Vertex& v : mesh.vertices) {
                const glm::dvec3 n(v.normal);
                const glm::dvec3 exact(v.position);
                const double angle =
                    std::atan2(glm::length(glm::cross(n, exact)), glm::dot(n, exact));
                row.max_deg = std::max(row.max_deg, angle * 180.0 / std::numbers::pi);
                row.mean_deg += angle * 180.0 / std::numbers::pi;
            }
            row.mean_deg /= double(mesh.vertices.size());
            rows.push_back(row);
        }
    }
    return rows;
}

std::optional<CaseResult> coarsest_reaching(const SweepResult& result, double shininess,
                                            Shading shading, double threshold,
                                            engine::LightingModel lighting) {
    std::optional<CaseResult> best;
    for (const CaseResult& c : result.cases) {
        if (c.shininess == shininess && c.shading == shading && c.lighting == lighting &&
            c.error.rmse <= threshold && (!best || c.triangles < best->triangles)) {
            best = c;
        }
    }
    return best;
}

std::optional<double> loglog_slope(const SweepResult& result, double shininess, Shading shading,
                                   int min_rings, engine::LightingModel lighting) {
    std::vector<double> xs, ys;
    for (const CaseResult& c : result.cases) {
        if (c.shininess == shininess && c.shading == shading && c.lighting == lighting &&
            c.rings >= min_rings && c.error.rmse > 0.0) {
            xs.push_back(std::log(double(c.rings)));
            ys.push_back(std::log(c.error.rmse));
        }
    }
    if (xs.size() < 2) {
        return std::nullopt;
    }
    const double n = double(xs.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (size_t i = 0; i < xs.size(); ++i) {
        sx += xs[i];
        sy += ys[i];
        sxx += xs[i] * xs[i];
        sxy += xs[i] * ys[i];
    }
    // Error ~ rings^slope; the slope against h = π/rings is its negative.
    return -(n * sxy - sx * sy) / (n * sxx - sx * sx);
}

int asymptotic_min_rings(double shininess) {
    return static_cast<int>(std::ceil(std::numbers::pi * std::sqrt(std::max(shininess, 1.0))));
}

const char* to_string(engine::NormalWeighting weighting) {
    switch (weighting) {
        case engine::NormalWeighting::kUnweighted:
            return "unweighted";
        case engine::NormalWeighting::kArea:
            return "area";
        case engine::NormalWeighting::kAngle:
            return "angle";
    }
    return "unknown";
}

}  // namespace app
