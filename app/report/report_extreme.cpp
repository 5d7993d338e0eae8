// app/report/report_extreme.cpp — running and comparing the stiff and extreme cases (listed in
// app/report/report_extreme_cases.cpp), and the bad inputs that must be refused.
#include "app/report/report_extreme.h"

#include <algorithm>
#include <cassert>
#include <initializer_list>
#include <memory>
#include <utility>

#include "app/cli/options.h"
#include "engine/image/image_compare.h"
#include "engine/reference/reference_renderer.h"
#include "engine/rendering/offscreen.h"

namespace app {

engine::Result<engine::ImageRgba32f> render_mesh(const engine::Context& context,
                                                 const engine::SceneParams& params,
                                                 const engine::Mesh& mesh) {
    engine::SceneParams p = params;
    p.mesh.kind = engine::MeshKind::kObj;
    p.mesh.obj_path = "vkshade-extreme-case";  // names the loader's mesh; never opened
    auto shared = std::make_shared<const engine::Mesh>(mesh);
    auto renderer = engine::OffscreenRenderer::create(
        context, engine::ColorFormat::kRgba32f, p.width, p.height, 1,
        [shared](const engine::MeshParams&) -> engine::Result<engine::Mesh> { return *shared; });
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    return renderer->render_rgba32f(p);
}

engine::Result<ExtremeResult> run_extreme_case(const engine::Context& context, const ExtremeCase& c,
                                               ExtremeImages* images) {
    auto actual = render_mesh(context, c.params, c.mesh);
    if (!actual) {
        return std::unexpected(actual.error());
    }
    engine::ImageRgba32f expected;
    engine::ReferenceImage ref;
    if (c.baseline) {
        auto base = render_mesh(context, *c.baseline, c.mesh);
        if (!base) {
            return std::unexpected(base.error());
        }
        expected = std::move(*base);
        ref = engine::render_reference(*c.baseline, c.mesh);
    } else {
        ref = engine::render_reference(c.params, c.mesh);
        expected = ref.color;
    }
    ExtremeResult r;
    r.name = c.name;
    r.what = c.what;
    r.tolerance = c.tolerance;
    r.allowed_fraction = c.allowed_fraction;
    r.against_baseline = c.baseline.has_value();
    r.non_finite = engine::count_non_finite(*actual);
    r.masked_fraction = ref.masked_fraction();
    const engine::ImageErrorStats stats =
        engine::compare_images(*actual, expected, ref.mask, c.tolerance);
    r.max_error = stats.max_abs;
    r.frac_over_tolerance = stats.frac_over_tolerance;
    for (size_t i = 0; i < expected.pixels.size(); ++i) {
        if (ref.mask[i] == 0) {
            r.peak = std::max(r.peak, double(expected.pixels[i].r));
        }
    }
    r.pass =
        r.non_finite == 0 && r.frac_over_tolerance <= c.allowed_fraction && r.peak >= c.min_peak;
    if (images != nullptr) {
        *images = {std::move(*actual), std::move(expected), std::move(ref.mask)};
    }
    return r;
}

std::vector<RefusedInput> refused_inputs() {
    std::vector<RefusedInput> out;
    // Strengths, colours, sizes, counts, distances: NaN, infinity and negative values.
    for (const char* flag :
         {"--ambient", "--diffuse", "--specular", "--shininess", "--fov", "--near", "--far",
          "--fps", "--lamp-size", "--sphere-rings", "--sphere-segments", "--torus-rings",
          "--torus-segments", "--frames", "--gpu"}) {
        for (const char* v : {"nan", "inf", "-1"}) {
            out.push_back({flag, v});
        }
    }
    for (const char* flag : {"--object-color", "--light-color", "--clear-color"}) {
        for (const char* v : {"nan,0,0", "0,inf,0", "0,0,-1"}) {
            out.push_back({flag, v});
        }
    }
    for (const char* v : {"nan,0.1", "0.3,inf", "-0.3,0.1"}) {
        out.push_back({"--torus-radii", v});
    }
    for (const char* v : {"nanx600", "800xinf", "-800x600"}) {
        out.push_back({"--size", v});
    }
    // Signed values: NaN and infinity only (a negative position or scale means something).
    for (const char* flag :
         {"--light-pos", "--camera-pos", "--camera-target", "--camera-up", "--translate"}) {
        for (const char* v : {"nan,0,0", "0,inf,0", "0,0,-inf"}) {
            out.push_back({flag, v});
        }
    }
    for (const char* v : {"nan", "inf", "1,nan,1"}) {
        out.push_back({"--scale", v});
    }
    for (const char* v : {"nan", "-inf"}) {
        out.push_back({"--light-speed", v});
    }
    for (const char* v : {"nan:0,1,0", "inf:0,1,0", "30:0,nan,0"}) {
        out.push_back({"--rotate", v});
    }
    // Finite as double, infinite (or overflowing) as float: beyond the bounds of engine::limits.
    for (const auto& [flag, value] : std::initializer_list<std::pair<const char*, const char*>>{
             {"--specular", "1e300"},
             {"--light-color", "1e7,1,1"},
             {"--translate", "1e10,0,0"},
             {"--scale", "1e20"},
             {"--fov", "1e-5"},
             {"--fps", "1e-4"},
             {"--teapot-segments", "4096"}}) {
        out.push_back({flag, value});
    }
    return out;
}

RefusalResult check_refusal(const RefusedInput& input) {
    std::vector<const char*> argv{"vkshade", input.flag.c_str(), input.value.c_str()};
    if (input.flag != "--frames") {
        argv.insert(argv.end(), {"--frames", "1"});
    }
    const auto parsed = parse_options(static_cast<int>(argv.size()), argv.data());
    return RefusalResult{input, !parsed.has_value(), parsed ? "" : parsed.error().message};
}

std::vector<RefusedInput> accepted_negative_inputs() {
    return {{"--light-pos", "-1,-2,-3"}, {"--camera-pos", "-1,0.5,-3"}, {"--translate", "-1,-1,-1"},
            {"--scale", "-1,1,1"},       {"--rotate", "-30:0,1,0"},     {"--light-speed", "-2"},
            {"--camera-up", "0,-1,0"}};
}

}  // namespace app
