// app/capture/capture_record.cpp — capture.json and the --verbose account (capture_record.h).
#include "app/capture/capture_record.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "app/capture/capture.h"
#include "app/capture/frame_name.h"
#include "app/capture/run_host.h"
#include "app/capture/shard.h"
#include "app/common/json_text.h"
#include "app/common/stop_signal.h"
#include "app/scene_io/scene_json.h"
#include "engine/core/atomic_file.h"
#include "engine/scene/mesh_parts.h"

namespace app {

namespace fs = std::filesystem;

namespace {

/// A float as the double its shortest text reads as (0.1f is recorded as 0.1).
double shortest(float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
    double out = 0.0;
    std::from_chars(text, end, out);
    return out;
}

nlohmann::json device_json(const engine::DeviceInfo& d) {
    return {{"name", d.name},
            {"type", engine::to_string(d.type)},
            {"driver", d.driver_name},
            {"driver_info", d.driver_info},
            {"api_version", engine::version_string(d.api_version)},
            {"driver_version", d.driver_version}};
}

const char* format_name(ImageFormat format) {
    return format == ImageFormat::kNone ? "none" : format_extension(format);
}

/// This process's peak resident memory (VmHWM) in MiB, 0 where /proc is unavailable. Read here,
/// not from a parent's wait4: Linux counts the pre-exec image of a forked child in its ru_maxrss,
/// so a large parent (the bench) would see its own size.
double peak_rss_mib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.starts_with("VmHWM:")) {
            return std::stod(line.substr(6)) / 1024.0;  // the kernel reports kB
        }
    }
    return 0.0;
}

/// Writes `doc` to `path` through a temporary and a rename, with `log`'s per-frame records as its
/// "frames" array when `log` is given: they stream from the log into the file, one a line, so a
/// 10,000-frame capture's last act does not build them as a DOM (and raise its peak memory).
engine::Result<void> write_with_frames(const fs::path& path, const nlohmann::json& doc,
                                       const FrameLog* log) {
    std::string text = json_text(doc, 2);
    if (log != nullptr) {
        text.resize(text.size() - 2);  // "\n}": the frames array goes before the brace
    }
    // O_NOFOLLOW: a link planted under the temporary's name is not written through.
    const std::string temp = path.string() + ".tmp-" + std::to_string(::getpid());
    const int fd =
        ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
    std::FILE* file = fd < 0 ? nullptr : ::fdopen(fd, "wb");
    if (file == nullptr) {
        const int why = errno;
        if (fd >= 0) {
            ::close(fd);
        }
        return engine::fail(engine::Error::Kind::kIo, path.string() + ": " + std::strerror(why));
    }
    errno = 0;
    bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
    if (log != nullptr) {
        ok = ok && std::fputs(",\n  \"frames\": [", file) >= 0 && log->write_frames_json(file) &&
             std::fputs("]\n}", file) >= 0;
    }
    // fsync before the rename: a crash must leave the old record or the new one, never an empty
    // file under the record's name.
    ok = ok && std::fputs("\n", file) >= 0 && std::fflush(file) == 0 && ::fsync(fd) == 0;
    const int error_number = errno != 0 ? errno : EIO;
    ok = (std::fclose(file) == 0) && ok;  // fclose reports delayed write errors (a full disk)
    if (!ok || std::rename(temp.c_str(), path.c_str()) != 0) {
        const int why = ok ? errno : error_number;
        std::remove(temp.c_str());
        return engine::fail(engine::Error::Kind::kIo, path.string() + ": " + std::strerror(why));
    }
    return engine::sync_folder(path.parent_path().empty() ? fs::path(".") : path.parent_path());
}

/// What every capture.json starts with: the scene, the device, how frames are named and where
/// their records are.
nlohmann::json document(const Options& options, const engine::Context& context,
                        const nlohmann::json& inputs, int name_digits, bool streaming) {
    nlohmann::json doc = {{"vkshade_version", "0.1.0"},
                          {"scene", scene_to_json(options.scene)},
                          {"inputs", inputs},
                          {"view", view_json(options.view)},
                          {"device", device_json(context.device_info())},
                          {"frame_name_digits", name_digits}};
    doc["run"] = run_json();  // host, scheduler ids, start time, usable CPUs
    if (!options.video.empty()) {
        doc["video"] = options.video.string();  // UTF-8: the flag refuses any other path
    }
    if (streaming) {
        doc["frames_file"] = capture_stream_path(options).filename().string();
    }
    return doc;
}

/// capture.json's account of how far the capture got: frames [0, end) are done (a shard's
/// record: its block's frames up to `end`).
void mark_progress(nlohmann::json& doc, const Options& options, int first, int end,
                   const engine::Error* failure) {
    const Block block = capture_frames(options);  // [0, frames), or a --shard's frames
    doc["partial"] = end < block.end;
    doc["frames_completed"] = end;
    doc["frames_requested"] = options.frames;
    if (first > block.begin) {
        doc["resumed_from"] = first;
    }
    if (options.shard) {
        doc["shard"] = shard_json(*options.shard, options.frames);
    }
    if (const int signal_number = stop_signal(); signal_number != 0 && end < block.end) {
        doc["stopped_by"] = stop_signal_name(signal_number);
    }
    if (failure != nullptr) {
        doc["stopped_by"] = failure->message;
    }
}

}  // namespace

nlohmann::json view_json(const engine::view::ViewSettings& view) {
    return {{"mode", engine::view::to_string(view.mode)},
            {"split", shortest(view.split)},
            {"difference_full_scale", shortest(view.diff_scale)}};
}

nlohmann::json engine_json(const engine::OffscreenRenderer& renderer,
                           const engine::PipelineCache& cache) {
    nlohmann::json created = nlohmann::json::array();
    for (const engine::PipelineKey& key : renderer.scene().pipelines().created()) {
        created.push_back(engine::describe(key));
    }
    if (renderer.scene().overlays().pipelines_created() > 0) {
        created.push_back(
            "overlay[line list]");  // the wireframe's and the normals' (docs/overlays.md)
    }
    nlohmann::json used = nlohmann::json::array();
    for (const engine::PipelineKey& key : renderer.scene().variants_used()) {
        used.push_back(engine::describe(key));
    }
    const engine::RenderCounters& c = renderer.scene().counters();
    return {{"pipelines_created", created},
            {"variants_used", used},
            {"frames_submitted", renderer.counters().frames_submitted},
            {"command_buffers_recorded", renderer.counters().command_buffers_recorded},
            {"object_draws_recorded", c.object_draws},
            {"lamp_draws_recorded", c.lamp_draws},
            {"overlay_draws_recorded", c.overlay_draws},
            {"uniform_updates", c.uniform_updates},
            {"mesh_uploads", c.mesh_uploads},
            {"triangles", renderer.scene().triangle_count()},
            {"frames_in_flight", renderer.frames_in_flight()},
            {"pipeline_cache", cache.load_message()}};
}

nlohmann::json obj_normals_json(const ObjNormalsUsed& used) {
    ObjNormalsUsed words = used;
    words.corners_with_normals = 0;  // the coverage has its own fields
    return {{"used", describe(words)},
            {"corners", used.corners},
            {"corners_with_file_normals", used.corners_with_normals}};
}

nlohmann::json obj_materials_json(const ObjMaterialsUsed& used, const engine::SceneParams& scene) {
    nlohmann::json parts = nlohmann::json::array();
    for (const engine::DrawnPart& part : engine::drawn_parts(scene, used.parts, used.triangles)) {
        const glm::dvec3& c = part.surface.color;
        parts.push_back({{"name", part.name},
                         {"triangles", part.triangle_count},
                         {"color", {c.r, c.g, c.b}},
                         {"specular", part.surface.material.specular},
                         {"shininess", part.surface.material.shininess}});
    }
    return {{"materials", engine::to_string(scene.mtl.mode)},
            {"libraries", used.libraries},
            {"warnings", used.warnings},
            {"texture_statements", used.texture_statements},
            {"parts", std::move(parts)}};
}

void print_verbose(const nlohmann::json& created, unsigned threads, ImageFormat format) {
    std::fprintf(stderr, "vkshade: %s\n", created["pipeline_cache"].get<std::string>().c_str());
    for (const auto& key : created["pipelines_created"]) {
        std::fprintf(stderr, "vkshade: created pipeline %s\n", key.get<std::string>().c_str());
    }
    for (const auto& key : created["variants_used"]) {
        std::fprintf(stderr, "vkshade: used variant %s\n", key.get<std::string>().c_str());
    }
    std::fprintf(stderr,
                 "vkshade: created %u frame slots (command buffers, fence, timestamps%s) and %u "
                 "%s encoder threads\n",
                 created["frames_in_flight"].get<unsigned>(),
                 format == ImageFormat::kNone ? "" : ", read-back", threads, format_name(format));
    std::fprintf(stderr,
                 "vkshade: uploaded %llu mesh(es) (%zu triangles); recorded %llu command buffers "
                 "for %llu frames (%llu object draws, %llu lamp draws)\n",
                 created["mesh_uploads"].get<unsigned long long>(),
                 created["triangles"].get<size_t>(),
                 created["command_buffers_recorded"].get<unsigned long long>(),
                 created["frames_submitted"].get<unsigned long long>(),
                 created["object_draws_recorded"].get<unsigned long long>(),
                 created["lamp_draws_recorded"].get<unsigned long long>());
    std::string libs;
    for (const std::string& lib : mapped_window_system_libraries()) {
        libs += (libs.empty() ? "" : ", ") + lib;
    }
    std::fprintf(stderr, "vkshade: window-system libraries mapped: %s\n",
                 libs.empty() ? "none" : libs.c_str());
}

engine::Result<void> write_partial_capture_json(const Options& options,
                                                const engine::Context& context,
                                                const nlohmann::json& inputs,
                                                const ResumePoint& resume, bool streaming) {
    nlohmann::json doc = document(options, context, inputs, resume.name_digits, streaming);
    doc["summary"] = {{"format", format_name(options.format)}};
    if (!streaming) {
        doc["frames"] = resume.earlier_frames;
    }
    mark_progress(doc, options, resume.first_frame, resume.first_frame, nullptr);
    doc["partial"] = true;
    return write_with_frames(capture_record_path(options), doc, nullptr);
}

engine::Result<void> write_capture_json(const Options& options, const engine::Context& context,
                                        const nlohmann::json& inputs, const nlohmann::json& engine,
                                        const FrameLog& log, const ResumePoint& resume,
                                        const EncodeFigures& encode,
                                        const CaptureOutcome& outcome) {
    const int frames = outcome.end - outcome.first;
    nlohmann::json summary = log.summary_json();
    summary.update({{"frames", frames},
                    {"wall_s", outcome.wall_s},
                    {"frames_per_s", outcome.wall_s > 0.0 ? frames / outcome.wall_s : 0.0},
                    {"format", format_name(options.format)},
                    {"gpu_time_every", options.gpu_time_every},
                    {"shortcuts", options.shortcuts},
                    {"encoder_threads", encode.threads},
                    {"encode_busy_s", encode.busy_s},
                    {"peak_rss_mib", peak_rss_mib()}});
    nlohmann::json doc = document(options, context, inputs, resume.name_digits, log.streaming());
    doc["pipelines"] = engine["pipelines_created"];
    doc["engine"] = engine;
    doc["summary"] = summary;
    mark_progress(doc, options, outcome.first, outcome.end, outcome.failure);
    // The frames' renames are made durable before the record that lists them.
    if (options.format != ImageFormat::kNone) {
        if (auto synced = engine::sync_folder(options.out_dir); !synced) {
            return synced;
        }
    }
    return write_with_frames(capture_record_path(options), doc, log.streaming() ? nullptr : &log);
}

}  // namespace app
