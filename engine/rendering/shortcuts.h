// engine/rendering/shortcuts.h — the throughput shortcuts, one optional layer: four ways to draw
// a frame that give the image the plain way gives, byte for byte, with less work on a CPU
// rasteriser (docs/bench.md measures each on lavapipe).
//
// - flat inputs: a Phong mesh of at most `flat_inputs_max_triangles` triangles is drawn with the
//   phong_flat shaders, which hand the fragment stage its lighting inputs as flat varyings
//   (lighting.glsl): per-fragment loads traded for per-triangle setup, a win for light meshes;
// - depth-free: an object that covers each pixel at most once (single_coverage), drawn with no
//   lamp and no overlay, is drawn without the depth test, in a twin of the render pass that
//   neither clears nor stores depth (RenderTarget::depth_free_pass);
// - kept colour: a depth-free frame that covers exactly the pixels the frame before it covered
//   (same_coverage) loads the colour image instead of clearing it: the background is already
//   there and the object rewrites every pixel it covers;
// - re-submission: a frame slot submits its recorded command buffer again while the frame's
//   RecordedPass is unchanged, rewriting only the uniform buffer.
//
// Each decision is made by a function here and nowhere else: SceneRenderer asks flat_inputs() and
// depth_free() (of the FrameDesc) when it prepares a frame, OffscreenRenderer keeps_colour() and
// resubmits() when it submits one. Without the layer (Shortcuts::none(), every renderer's default)
// each frame is recorded afresh and drawn with the depth test into a cleared image. The capture,
// the bench, the report and the viewer turn it on; tests/gpu/test_shortcuts.cpp renders frame
// sequences both ways and compares the bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "engine/rendering/pipelines.h"
#include "engine/rendering/recorded_pass.h"
#include "engine/scene/frame_desc.h"

namespace engine {

/// The largest Phong mesh drawn with flat inputs under Shortcuts::all() (docs/bench.md, the
/// flat-lighting variant).
inline constexpr size_t kFlatLightingMaxTriangles = 8192;

struct Shortcuts {
    size_t flat_inputs_max_triangles = 0;  ///< with 0 no mesh gets flat inputs
    bool depth_free = false;
    bool keep_colour = false;  ///< applies to depth-free frames only
    bool resubmit = false;

    static constexpr Shortcuts none() { return {}; }
    static constexpr Shortcuts all() { return {kFlatLightingMaxTriangles, true, true, true}; }
    /// all() when `on` (`--shortcuts on`, the default), none() when not.
    static constexpr Shortcuts from(bool on) { return on ? all() : none(); }
    bool operator==(const Shortcuts&) const = default;
};

/// Whether the object of `frame` covers every pixel at most once with front faces, so that it can
/// be drawn without a depth test to the same image: a convex mesh (FrameDesc::convex) drawn
/// one-sided (back faces culled), under a model matrix that keeps it convex in float (the lengths
/// of its three axes, the scales of T·R·S, nonzero and within 1e3 of each other; the object's
/// origin within 1e3 times its largest scale from the eye).
bool single_coverage(const FrameDesc& frame);

/// Whether the object, drawn by `program` with `triangles` triangles, gets the flat-inputs variant.
bool flat_inputs(const Shortcuts& shortcuts, Program program, size_t triangles);

/// Whether the object of `frame` is drawn without the depth test: the layer's depth_free is on,
/// nothing else is drawn beside the object (no lamp in view, no overlay) and it covers each pixel
/// once (single_coverage, evaluated only when the rest holds).
bool depth_free(const Shortcuts& shortcuts, const FrameDesc& frame, bool lamp_in_view);

/// A frame a next frame may keep the colour of: its pass and the scene's params_version.
struct CoveredFrame {
    RecordedPass pass;
    uint64_t params_version = 0;
};

/// Whether a next frame on the same target may keep the colour `pass` leaves: the object drawn
/// depth-free and alone (no lamp).
bool may_be_kept(const RecordedPass& pass);

/// The frame `pass` as a CoveredFrame for the next frame on the same target, where it may be kept
/// (may_be_kept); nullopt otherwise.
std::optional<CoveredFrame> covered_frame(const RecordedPass& pass, uint64_t params_version);

/// Whether the two passes draw the object over exactly the same pixels on the same background,
/// given the same scene parameters (which the caller compares, by params_version): the same
/// target region, clear colour, mesh, draws and model matrix.
bool same_coverage(const RecordedPass& a, const RecordedPass& b);

/// Whether the frame `pass` (of the scene at `params_version`) keeps the colour image as
/// `previous`, the frame submitted just before it into the same target, left it; `previous` is
/// nullopt where that is unknown (a first frame, a failed submission, a clear-only frame).
bool keeps_colour(const Shortcuts& shortcuts, const RecordedPass& pass, uint64_t params_version,
                  const std::optional<CoveredFrame>& previous);

/// Whether a slot whose command buffer holds `recorded` (nullopt: none) submits it again for the
/// frame `pass` instead of recording it anew.
bool resubmits(const Shortcuts& shortcuts, const std::optional<RecordedPass>& recorded,
               const RecordedPass& pass);

}  // namespace engine
