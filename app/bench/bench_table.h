// app/bench/bench_table.h — the bench's results, the cost fit, and their text, JSON and Markdown
// forms.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/bench/bench_measure.h"
#include "app/bench/bench_process.h"
#include "engine/core/context.h"
#include "engine/scene/scene_params.h"

namespace app {

struct Resolution {
    uint32_t width = 0;
    uint32_t height = 0;
    double megapixels() const { return double(width) * double(height) * 1e-6; }
};

struct GridRow {
    engine::Shading shading = engine::Shading::kPhong;
    Resolution size;
    std::string mesh;
    size_t triangles = 0;
    FrameStats stats;
    double floor_ms = 0.0;  ///< the clear-only median at this size
};

struct FloorRow {
    Resolution size;
    FrameStats stats;
};

struct TermsRow {
    engine::Shading shading = engine::Shading::kPhong;
    std::string label;    ///< "no specular"
    std::string variant;  ///< the pipeline it used: "phong[ambient+diffuse, ccw]"
    FrameStats stats;
};

/// ms above the floor ≈ intercept + per_megapixel · MP + per_mtriangle · Mtri, fitted by least
/// squares on relative error (each row weighted by 1 / its value²).
struct CostFit {
    engine::Shading shading = engine::Shading::kPhong;
    double intercept_ms = 0.0;
    double ms_per_megapixel = 0.0;
    double ms_per_mtriangle = 0.0;
    double rms_residual_ms = 0.0;
};

struct BenchResults {
    bool quick = false;
    nlohmann::json machine;
    std::vector<FloorRow> floors;
    std::vector<GridRow> grid;
    std::vector<CostFit> fits;
    Resolution terms_size;
    std::string terms_mesh;
    std::vector<TermsRow> terms;
    CaptureMemoryResult memory;
    std::vector<OverlapResult> overlap;
    TunablesResult tunables;
    RenderOnlyResult render_only;
    StartupResult startup;
};

/// CPU model and count, the Vulkan device and driver.
nlohmann::json describe_machine(const engine::Context& context);

/// One fit per shading mode over the grid rows of that mode.
std::vector<CostFit> fit_costs(const std::vector<GridRow>& grid);

std::string format_table(const BenchResults& results);
nlohmann::json to_json(const BenchResults& results);
std::string to_markdown(const BenchResults& results);

}  // namespace app
