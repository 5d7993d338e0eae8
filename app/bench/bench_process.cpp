// app/bench/bench_process.cpp — captures as child processes: overlap, glibc tunables, peak RSS,
// the render-only frame and start-up (app/bench/bench_process.h).
#include "app/bench/bench_process.h"

#include <algorithm>
#include <fstream>

#include "app/bench/bench_measure.h"
#include "app/capture/capture.h"
#include "app/common/child_process.h"
#include "app/common/stats.h"

namespace app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTunables =
    "GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=67108864";

double mib(long kib) {
    return double(kib) / 1024.0;
}

std::string size_text(uint32_t width, uint32_t height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

/// The children share a pipeline and shader cache of their own (warmed by the first run), so
/// the bench neither reads nor changes the user's.
std::vector<std::string> bench_env(const fs::path& scratch, std::vector<std::string> extra = {}) {
    extra.push_back("XDG_CACHE_HOME=" + (scratch / "cache").string());
    return extra;
}

engine::Result<double> capture_wall_s(const ProcessRun& run) {
    if (!run.capture.is_object() || !run.capture["summary"].contains("wall_s")) {
        return engine::fail(engine::Error::Kind::kIo, "a bench capture wrote no capture.json");
    }
    return run.capture["summary"]["wall_s"].get<double>();
}

}  // namespace

double OverlapResult::ratio() const {
    const double slower = std::max(render_only_s, encode_only_s);
    return slower > 0.0 ? capture_s / slower : 0.0;
}

std::vector<std::string> capture_args(int frames, const std::string& size, ImageFormat format,
                                      const fs::path& out) {
    const char* name = format == ImageFormat::kPng   ? "png"
                       : format == ImageFormat::kPpm ? "ppm"
                                                     : "none";
    return {
        "--frames",  std::to_string(frames), "--size", size, "--format", name, "--quiet", "--out",
        out.string()};
}

engine::Result<ProcessRun> run_child_capture(const std::vector<std::string>& args,
                                             const std::vector<std::string>& env,
                                             const fs::path& out) {
    std::error_code ec;
    fs::remove_all(out, ec);  // every run starts from an empty folder, as a new capture does
    SpawnRequest request;
    request.binary = fs::read_symlink("/proc/self/exe", ec);
    request.args = args;
    request.env = child_environment({}, env);
    auto child = ChildProcess::spawn(request);
    if (!child) {
        return std::unexpected(child.error());
    }
    const ChildExit exit = child->wait();
    if (exit.code != 0) {
        return engine::fail(engine::Error::Kind::kIo, "a bench run of " + request.binary.string() +
                                                          " exited with " +
                                                          std::to_string(exit.code));
    }
    ProcessRun run;
    run.wall_s = exit.wall_s;
    run.peak_rss_mib = mib(exit.usage.ru_maxrss);
    run.minor_faults = double(exit.usage.ru_minflt);
    run.cpu_s = double(exit.usage.ru_utime.tv_sec + exit.usage.ru_stime.tv_sec) +
                double(exit.usage.ru_utime.tv_usec + exit.usage.ru_stime.tv_usec) * 1e-6;
    std::ifstream in(out / "capture.json");
    run.capture = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    return run;
}

engine::Result<OverlapResult> measure_overlap(const engine::ImageRgba8& frame, ImageFormat format,
                                              const CaptureCase& run, const fs::path& scratch) {
    OverlapResult o{run, format, capture_encoder_threads()};
    const int frames = run.frames;
    const std::string size = size_text(run.width, run.height);
    const auto env = bench_env(scratch);
    std::vector<double> render, encode, capture, process;
    for (int i = 0; i <= run.repeats; ++i) {  // run 0 warms the caches and is not counted
        auto c = run_child_capture(capture_args(frames, size, format, scratch / "capture"), env,
                                   scratch / "capture");
        auto r = run_child_capture(capture_args(frames, size, ImageFormat::kNone, scratch / "none"),
                                   env, scratch / "none");
        auto e = encode_only_s(frame, format, frames, scratch / "encode");
        if (!c || !r || !e) {
            return std::unexpected(!c ? c.error() : !r ? r.error() : e.error());
        }
        auto cs = capture_wall_s(*c);
        auto rs = capture_wall_s(*r);
        if (!cs || !rs) {
            return std::unexpected(!cs ? cs.error() : rs.error());
        }
        if (i > 0) {
            capture.push_back(*cs);
            process.push_back(c->wall_s);
            render.push_back(*rs);
            encode.push_back(*e);
        }
    }
    o.render_only_s = median(render);
    o.encode_only_s = median(encode);
    o.capture_s = median(capture);
    o.process_s = median(process);
    return o;
}

engine::Result<TunablesResult> measure_tunables(const CaptureCase& run, const fs::path& scratch) {
    TunablesResult t{run};
    const int frames = run.frames;
    const auto args = capture_args(frames, size_text(run.width, run.height), ImageFormat::kPng,
                                   scratch / "tunables");
    std::vector<double> plain, tuned, plain_faults, tuned_faults;
    for (int i = 0; i <= run.repeats; ++i) {  // alternating; run 0 warms the caches
        auto p = run_child_capture(args, bench_env(scratch), scratch / "tunables");
        auto q = run_child_capture(args, bench_env(scratch, {kTunables}), scratch / "tunables");
        if (!p || !q) {
            return std::unexpected(!p ? p.error() : q.error());
        }
        if (i > 0) {
            plain.push_back(p->wall_s);
            tuned.push_back(q->wall_s);
            plain_faults.push_back(p->minor_faults / frames);
            tuned_faults.push_back(q->minor_faults / frames);
        }
    }
    t.plain_s = median(plain);
    t.tuned_s = median(tuned);
    t.plain_faults_per_frame = median(plain_faults);
    t.tuned_faults_per_frame = median(tuned_faults);
    return t;
}

engine::Result<CaptureMemoryResult> measure_capture_memory(const CaptureCase& run,
                                                           const fs::path& scratch) {
    CaptureMemoryResult m{run};
    const int short_run = run.short_frames;
    const int long_run = run.frames;
    const std::string size = size_text(run.width, run.height);
    const fs::path out = scratch / "memory";
    // Warmed twice: Mesa writes its shader cache from a thread of its own, so only the run after
    // the first is sure to find it. A cold cache compiles the pipeline with LLVM, which raises the
    // peak by ~4 MiB (94.0 against 89.9 MiB at 800x600; the OpenGL peer: 97.2 against 90.3).
    auto warm =
        run_child_capture(capture_args(2, size, ImageFormat::kPng, out), bench_env(scratch), out);
    warm = warm ? run_child_capture(capture_args(2, size, ImageFormat::kPng, out),
                                    bench_env(scratch), out)
                : warm;
    auto s = warm ? run_child_capture(capture_args(short_run, size, ImageFormat::kPng, out),
                                      bench_env(scratch), out)
                  : warm;
    if (!s) {
        return std::unexpected(s.error());
    }
    auto l = run_child_capture(capture_args(long_run, size, ImageFormat::kPng, out),
                               bench_env(scratch), out);
    if (!l) {
        return std::unexpected(l.error());
    }
    // The children's own VmHWM (capture.json): their ru_maxrss would include the bench's size.
    m.rss_short_mib = s->capture["summary"].value("peak_rss_mib", 0.0);
    m.rss_long_mib = l->capture["summary"].value("peak_rss_mib", 0.0);
    m.faults_per_frame_long = (l->minor_faults - s->minor_faults) / double(long_run - short_run);
    const nlohmann::json& engine = l->capture["engine"];
    m.command_buffers_recorded = engine.value("command_buffers_recorded", uint64_t{0});
    m.frames_in_flight = engine.value("frames_in_flight", uint64_t{0});
    m.pipelines = engine.value("pipelines_created", nlohmann::json::array()).size();
    std::error_code ec;
    fs::remove_all(out, ec);
    return m;
}

engine::Result<RenderOnlyResult> measure_render_only(const CaptureCase& run,
                                                     const fs::path& scratch) {
    RenderOnlyResult r{run};
    const int long_run = run.frames;
    const int short_run = run.short_frames;
    const std::string size = size_text(run.width, run.height);
    const fs::path out = scratch / "render_only";
    std::vector<double> per_frame;
    for (int i = 0; i <= run.repeats; ++i) {  // run 0 warms the caches
        auto l = run_child_capture(capture_args(long_run, size, ImageFormat::kNone, out),
                                   bench_env(scratch), out);
        auto s = l ? run_child_capture(capture_args(short_run, size, ImageFormat::kNone, out),
                                       bench_env(scratch), out)
                   : l;
        if (!s) {
            return std::unexpected(s.error());
        }
        if (i > 0) {
            per_frame.push_back((l->wall_s - s->wall_s) / double(long_run - short_run) * 1000.0);
        }
    }
    r.ms_per_frame = median(per_frame);
    return r;
}

engine::Result<StartupResult> measure_startup(const fs::path& scratch, int repeats) {
    const fs::path out = scratch / "startup";
    const auto args = capture_args(1, "800x600", ImageFormat::kPng, out);
    std::vector<double> cold, warm;
    for (int i = 0; i < repeats; ++i) {
        std::error_code ec;
        fs::remove_all(scratch / "cache", ec);
        auto c = run_child_capture(args, bench_env(scratch), out);
        auto w = c ? run_child_capture(args, bench_env(scratch), out) : c;
        if (!w) {
            return std::unexpected(w.error());
        }
        if (!fs::exists(out / "frame_0000.png")) {
            return engine::fail(engine::Error::Kind::kIo, "the start-up run wrote no image");
        }
        cold.push_back(c->wall_s);
        warm.push_back(w->wall_s);
    }
    return StartupResult{median(cold), median(warm), repeats};
}

}  // namespace app
