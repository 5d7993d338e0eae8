// app/report/report_extreme.h — the stiff and extreme cases: scenes at the edges of the input
// space.
//
// Each case is a scene and a mesh that a naive renderer gets wrong (NaN from a zero vector, pow of
// a negative base, lost depth precision, inward normals...). It is rendered on the GPU to RGBA32F
// and compared with the C++ reference (engine/reference/reference_renderer.h) — or, where the claim
// is an invariance ("scaling the scene and the camera together changes nothing"), with the GPU
// image of the baseline scene. tests/accuracy/test_extreme_cases.cpp asserts every case; `vkshade
// report` tabulates them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace app {

struct ExtremeCase {
    std::string name;  ///< snake_case, a valid test name
    std::string what;  ///< one line for the report's table
    engine::SceneParams params;
    engine::Mesh mesh;
    /// When set, the image is compared with the GPU image of this scene (same mesh), masked by the
    /// baseline reference's silhouette band, instead of with the reference of `params`.
    std::optional<engine::SceneParams> baseline;
    double tolerance = 1e-4;  ///< max |diff| per channel on compared pixels
    /// Share of compared pixels allowed above `tolerance`: non-zero only where the model has a
    /// documented discontinuity that float and double place on different sides of a pixel centre.
    double allowed_fraction = 0.0;
    std::string why;  ///< where the tolerance comes from
    /// The brightest compared pixel of the expected image (red) must reach this: a case about a
    /// highlight that is not on screen would pass without testing anything.
    double min_peak = 0.0;
};

struct ExtremeResult {
    std::string name;
    std::string what;
    double tolerance = 0.0;
    double allowed_fraction = 0.0;
    bool against_baseline = false;  ///< compared with the baseline's GPU image, not the reference
    double max_error = 0.0;
    double frac_over_tolerance = 0.0;
    uint64_t non_finite = 0;
    double masked_fraction = 0.0;
    double peak = 0.0;  ///< the expected image's brightest compared red value
    bool pass = false;
};

/// Every case, in the order of the report's table; `max_image_side` is the device's
/// maxImageDimension2D (the widest image case uses it).
std::vector<ExtremeCase> extreme_cases(uint32_t max_image_side = 16384);

/// The case called `name` (asserted to exist).
ExtremeCase extreme_case(const std::string& name, uint32_t max_image_side = 16384);

/// Renders `mesh` as `params` describe into a fresh RGBA32F target: the mesh reaches the renderer
/// through its loader hook, so any mesh can be drawn.
engine::Result<engine::ImageRgba32f> render_mesh(const engine::Context& context,
                                                 const engine::SceneParams& params,
                                                 const engine::Mesh& mesh);

/// What a case was compared from, for the failure images of a test.
struct ExtremeImages {
    engine::ImageRgba32f actual;
    engine::ImageRgba32f expected;
    std::vector<uint8_t> mask;
};

/// Renders the case and compares it as the case says; `images`, when given, receives both images.
engine::Result<ExtremeResult> run_extreme_case(const engine::Context& context, const ExtremeCase& c,
                                               ExtremeImages* images = nullptr);

/// A flag value that must be refused, for the report's table.
struct RefusedInput {
    std::string flag;
    std::string value;
};

/// What parse_options made of a RefusedInput (with --frames 1 added where needed).
struct RefusalResult {
    RefusedInput input;
    bool refused = false;
    std::string message;  ///< the one-line error, or "" when accepted
};

/// Runs app::parse_options on `--<flag> <value>` as the capture command line would.
RefusalResult check_refusal(const RefusedInput& input);

/// NaN, infinity and (where a negative value means nothing) a negative value for every numeric
/// flag of the capture command line.
std::vector<RefusedInput> refused_inputs();

/// Signed flags: a negative value is meaningful (a position, a mirror) and accepted.
std::vector<RefusedInput> accepted_negative_inputs();

}  // namespace app
