// app/capture/capture_record.h — capture.json: the partial record written before the first frame,
// the final one, and the --verbose account of what the engine created.
//
// capture.json holds every scene parameter, the device and driver, what the engine created, the
// summary (frame interval, GPU time and submit-to-fence latency, each under its own name) and the
// per-frame records (or, for long captures, the name of the frames.jsonl they stream to). How far
// a capture got is in "partial", "frames_completed" and, when something stopped it early,
// "stopped_by" (a signal's name or the error's message).
#pragma once

#include <nlohmann/json.hpp>

#include "app/capture/capture_resume.h"
#include "app/capture/frame_log.h"
#include "app/cli/options.h"
#include "app/scene_io/obj_loader.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/pipeline_cache.h"
#include "engine/rendering/offscreen.h"
#include "engine/view/view_settings.h"

namespace app {

/// How a capture ended: frames [first, end) of this run are done (on disk, for an image format);
/// `failure` is what stopped it early, if something did (a lost device, a full disk).
struct CaptureOutcome {
    int first = 0;
    int end = 0;
    double wall_s = 0.0;
    const engine::Error* failure = nullptr;
};

/// capture.json's "view": mode (single, split, difference), split and difference_full_scale,
/// named as in the viewer's screenshot JSON. A capture.json without one was a single view.
nlohmann::json view_json(const engine::view::ViewSettings& view);

/// What the engine created and did, for capture.json's "engine" and --verbose.
nlohmann::json engine_json(const engine::OffscreenRenderer& renderer,
                           const engine::PipelineCache& cache);

/// An OBJ model's normals as capture.json records them under "engine.obj_normals": "used"
/// (describe's words without the coverage), "corners" and "corners_with_file_normals".
nlohmann::json obj_normals_json(const ObjNormalsUsed& used);

/// An OBJ model's materials as capture.json records them under "engine.obj_materials":
/// "materials" (file or none), the "libraries" read, their "warnings", the "texture_statements"
/// passed over, and the "parts" drawn: each with its "name" ("" for the scene's own), "triangles"
/// and the "color", "specular" and "shininess" it was drawn with (after --object-color & co.).
nlohmann::json obj_materials_json(const ObjMaterialsUsed& used, const engine::SceneParams& scene);

/// --verbose: pipelines, variants, frame slots, encoder threads, uploads, draws and the
/// window-system libraries mapped, on stderr.
void print_verbose(const nlohmann::json& engine, unsigned encoder_threads, ImageFormat format);

/// Written before the first frame, so a capture killed outright still leaves its scene beside its
/// frames, marked partial, for --resume.
/// `inputs` is the record's "inputs" (app/capture/input_identity.h).
engine::Result<void> write_partial_capture_json(const Options& options,
                                                const engine::Context& context,
                                                const nlohmann::json& inputs,
                                                const ResumePoint& resume, bool streaming);

/// The final capture.json. `encoder_threads` and `encode_busy_s` are 0 for --format none.
struct EncodeFigures {
    unsigned threads = 0;
    double busy_s = 0.0;
};
engine::Result<void> write_capture_json(const Options& options, const engine::Context& context,
                                        const nlohmann::json& inputs, const nlohmann::json& engine,
                                        const FrameLog& log, const ResumePoint& resume,
                                        const EncodeFigures& encode, const CaptureOutcome& outcome);

}  // namespace app
