// app/bench/bench.cpp — `vkshade bench`: the frame-time grid, the floor, the fit and the other
// targets.
//
// Bad flags are refused before anything is created or written (exit 2, one line naming the flag).
// In-process measurements are in app/bench/bench_measure.*, captures as child processes (what a
// user's process pays: wall time, peak RSS, page faults) in app/bench/bench_process.*, the table
// and Markdown in app/bench/bench_table.*; this file decides what to measure (full or --quick),
// runs it and writes the JSON.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/bench/bench_measure.h"
#include "app/bench/bench_table.h"
#include "app/cli/commands.h"
#include "app/common/command.h"
#include "engine/core/atomic_file.h"
#include "engine/core/context.h"
#include "engine/core/pipeline_cache.h"
#include "engine/scene/mesh.h"

namespace app {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
    fs::path out = "bench.json";
    std::optional<fs::path> markdown;
    bool quick = false;
    bool validation = false;
    bool help = false;
};

constexpr const char* kUsage =
    "usage: vkshade bench [--out FILE.json] [--markdown FILE.md] [--quick] [--validation]\n"
    "  --out FILE.json     where the results go (default bench.json)\n"
    "  --markdown FILE.md  also write the table as Markdown (for the README)\n"
    "  --quick             a small subset (2 sizes, 2 meshes, few frames) for tests\n"
    "  --validation        enable the Vulkan validation layer; any message fails the bench\n";

/// Whether `path` can be written as the bench writes it (a temporary file beside it, renamed),
/// tried for real: access(2) says yes to root for /proc, where nothing can be created.
engine::Result<void> check_output_file(const std::string& flag, const fs::path& path) {
    std::error_code ec;
    const auto refuse = [&](const std::string& why) {
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            flag + " " + path.string() + ": " + why);
    };
    if (path.filename().empty() || fs::is_directory(path, ec)) {
        return refuse("must name a file, not a folder");
    }
    const fs::path probe =
        path.string() + ".vkshade-probe-" + std::to_string(static_cast<long>(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
        return refuse(std::string("cannot be written (") + std::strerror(errno) + ")");
    }
    ::close(fd);
    fs::remove(probe, ec);
    return {};
}

engine::Result<BenchOptions> parse_bench_options(int argc, const char* const* argv) {
    BenchOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        auto value = [&]() -> engine::Result<fs::path> {
            if (i + 1 >= argc || std::string_view(argv[i + 1]).starts_with("--")) {
                return engine::fail(engine::Error::Kind::kInvalidInput,
                                    std::string(arg) + ": needs a file name");
            }
            return fs::path(argv[++i]);
        };
        if (arg == "--quick") {
            o.quick = true;
        } else if (arg == "--validation") {
            o.validation = true;
        } else if (arg == "--help" || arg == "-h") {
            o.help = true;
        } else if (arg == "--out" || arg == "--markdown") {
            auto path = value();
            if (!path) {
                return std::unexpected(path.error());
            }
            if (auto ok = check_output_file(std::string(arg), *path); !ok) {
                return std::unexpected(ok.error());
            }
            (arg == "--out" ? o.out : o.markdown.emplace()) = *path;
        } else {
            return engine::fail(
                engine::Error::Kind::kInvalidInput,
                std::string(arg) + ": unknown bench flag (see vkshade bench --help)");
        }
    }
    return o;
}

/// What one bench run measures.
struct Plan {
    std::vector<Resolution> sizes;
    std::vector<std::pair<std::string, int>> meshes;  ///< label, triangles (0: the cube)
    int warmup = 3;
    int measured = 10;  ///< frames per round
    int rounds = 3;     ///< the round with the lowest median is reported
    Resolution terms_size;
    std::pair<std::string, int> terms_mesh;
    // Captures as child processes (app/bench/bench_process.h).
    CaptureCase memory{.width = 800, .height = 600, .frames = 10000, .short_frames = 600};
    CaptureCase overlap{.width = 800, .height = 600, .frames = 120, .repeats = 3};
    CaptureCase tunables{.width = 800, .height = 600, .frames = 120, .repeats = 3};
    CaptureCase render_only{
        .width = 800, .height = 600, .frames = 600, .short_frames = 60, .repeats = 3};
    int startup_repeats = 3;
};

Plan make_plan(bool quick) {
    Plan p;
    if (quick) {
        p.sizes = {{160, 120}, {320, 240}};
        p.meshes = {{"cube", 0}, {"sphere 1k", 1000}};
        p.warmup = 1;
        p.measured = 4;
        p.rounds = 1;
        p.terms_size = {320, 240};
        p.terms_mesh = {"sphere 1k", 1000};
        p.memory = {.width = 64, .height = 48, .frames = 200, .short_frames = 20};
        p.overlap = {.width = 160, .height = 120, .frames = 8, .repeats = 1};
        p.tunables = {.width = 160, .height = 120, .frames = 8, .repeats = 1};
        p.render_only = {
            .width = 160, .height = 120, .frames = 40, .short_frames = 10, .repeats = 1};
        p.startup_repeats = 1;
        return p;
    }
    p.sizes = {{640, 480}, {800, 600}, {1280, 720}, {1920, 1080}, {3840, 2160}};
    p.meshes = {{"cube", 0},
                {"sphere 1k", 1000},
                {"sphere 16k", 16000},
                {"sphere 260k", 260000},
                {"sphere 1M", 1000000}};
    p.terms_size = {1920, 1080};
    p.terms_mesh = {"sphere 16k", 16000};
    return p;
}

/// Meshes by name, generated once and shared by every renderer through the mesh loader.
class MeshBank {
  public:
    engine::MeshParams params(const std::pair<std::string, int>& mesh) {
        engine::MeshParams p;
        if (mesh.second == 0) {
            return p;  // the default cube
        }
        p.kind = engine::MeshKind::kObj;  // served by loader(), not read from disk
        p.obj_path = "bench:" + mesh.first;
        specs_->emplace(p.obj_path, sphere_of(mesh.second));
        return p;
    }
    engine::MeshLoader loader() const {
        return [specs = specs_,
                meshes = meshes_](const engine::MeshParams& p) -> engine::Result<engine::Mesh> {
            auto cached = meshes->find(p.obj_path);
            if (cached == meshes->end()) {
                auto mesh = engine::make_mesh(specs->at(p.obj_path));
                if (!mesh) {
                    return mesh;
                }
                cached = meshes->emplace(p.obj_path, std::move(*mesh)).first;
            }
            return cached->second;
        };
    }

  private:
    std::shared_ptr<std::map<std::string, engine::MeshParams>> specs_ =
        std::make_shared<std::map<std::string, engine::MeshParams>>();
    std::shared_ptr<std::map<std::string, engine::Mesh>> meshes_ =
        std::make_shared<std::map<std::string, engine::Mesh>>();
};

/// The default scene at `size`.
engine::SceneParams default_scene_at(const Resolution& size) {
    engine::SceneParams scene;
    scene.width = size.width;
    scene.height = size.height;
    return scene;
}

/// A renderer that renders only, as `--format none` does: no read-back copy in the frame time.
engine::Result<engine::OffscreenRenderer> render_only_renderer(const engine::Context& context,
                                                               const Resolution& size,
                                                               MeshBank& bank,
                                                               VkPipelineCache cache) {
    auto renderer = engine::OffscreenRenderer::create(context, engine::ColorFormat::kRgba8Unorm,
                                                      size.width, size.height, 2, bank.loader(),
                                                      cache, engine::ReadBack::kNone);
    if (renderer) {
        renderer->set_shortcuts(engine::Shortcuts::all());  // as the capture renders
    }
    return renderer;
}

engine::Result<void> run_grid(const engine::Context& context, const Plan& plan,
                              VkPipelineCache cache, BenchResults& results) {
    MeshBank bank;
    for (const Resolution& size : plan.sizes) {
        auto renderer = render_only_renderer(context, size, bank, cache);
        if (!renderer) {
            return std::unexpected(renderer.error());
        }
        engine::SceneParams scene = default_scene_at(size);
        auto floor = time_frames(*renderer, scene, engine::FrameContent::kClearOnly, plan.warmup,
                                 plan.measured, plan.rounds);
        if (!floor) {
            return std::unexpected(floor.error());
        }
        results.floors.push_back({size, *floor});
        for (const auto& mesh : plan.meshes) {
            scene.mesh = bank.params(mesh);
            for (engine::Shading shading : {engine::Shading::kPhong, engine::Shading::kGouraud}) {
                scene.shading = shading;
                auto stats = time_frames(*renderer, scene, engine::FrameContent::kScene,
                                         plan.warmup, plan.measured, plan.rounds);
                if (!stats) {
                    return std::unexpected(stats.error());
                }
                results.grid.push_back({shading, size, mesh.first,
                                        renderer->scene().triangle_count(), *stats,
                                        floor->frame_median});
            }
            if (::isatty(STDERR_FILENO) != 0) {
                std::fprintf(stderr, "\rvkshade bench: %ux%u %-12s", size.width, size.height,
                             mesh.first.c_str());
            }
        }
    }
    if (::isatty(STDERR_FILENO) != 0) {
        std::fputc('\n', stderr);
    }
    return {};
}

/// The same frame with terms left out: the specialization-constant variants' saving.
engine::Result<void> run_terms(const engine::Context& context, const Plan& plan,
                               VkPipelineCache cache, BenchResults& results) {
    MeshBank bank;
    const Resolution size = plan.terms_size;
    auto renderer = render_only_renderer(context, size, bank, cache);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    engine::SceneParams scene = default_scene_at(size);
    scene.mesh = bank.params(plan.terms_mesh);
    const std::vector<std::tuple<std::string, double, double>> variants{
        {"all terms", 1.0, 0.5}, {"no specular", 1.0, 0.0}, {"ambient only", 0.0, 0.0}};
    for (engine::Shading shading : {engine::Shading::kPhong, engine::Shading::kGouraud}) {
        for (const auto& [label, diffuse, specular] : variants) {
            scene.shading = shading;
            scene.material.diffuse = diffuse;
            scene.material.specular = specular;
            auto stats = time_frames(*renderer, scene, engine::FrameContent::kScene, plan.warmup,
                                     plan.measured, plan.rounds);
            if (!stats) {
                return std::unexpected(stats.error());
            }
            results.terms.push_back(
                {shading, label, engine::describe(renderer->scene().object_key()), *stats});
        }
    }
    results.terms_size = size;
    results.terms_mesh = plan.terms_mesh.first;
    return {};
}

/// The default scene at `size`, once, for the encode-only figure.
engine::Result<engine::ImageRgba8> default_frame(const engine::Context& context, Resolution size) {
    auto renderer = engine::OffscreenRenderer::create(context, engine::ColorFormat::kRgba8Unorm,
                                                      size.width, size.height, 1);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    engine::SceneParams scene = default_scene_at(size);
    return renderer->render_rgba8(scene);
}

/// What a user's process pays: captures as child processes, in `scratch`.
engine::Result<void> run_processes(const engine::ImageRgba8& frame, const Plan& p,
                                   const fs::path& scratch, BenchResults& results) {
    // First, so the long capture's page cache and the machine are as fresh as they get.
    auto memory = measure_capture_memory(p.memory, scratch);
    if (!memory) {
        return std::unexpected(memory.error());
    }
    results.memory = *memory;
    for (ImageFormat format : {ImageFormat::kPng, ImageFormat::kPpm}) {
        auto o = measure_overlap(frame, format, p.overlap, scratch);
        if (!o) {
            return std::unexpected(o.error());
        }
        results.overlap.push_back(*o);
    }
    auto tunables = measure_tunables(p.tunables, scratch);
    if (!tunables) {
        return std::unexpected(tunables.error());
    }
    results.tunables = *tunables;
    auto render = measure_render_only(p.render_only, scratch);
    if (!render) {
        return std::unexpected(render.error());
    }
    results.render_only = *render;
    auto startup = measure_startup(scratch, p.startup_repeats);
    if (!startup) {
        return std::unexpected(startup.error());
    }
    results.startup = *startup;
    return {};
}

engine::Result<void> run_all(const engine::Context& context, const Plan& plan,
                             BenchResults& results) {
    auto cache = engine::PipelineCache::open(context, engine::PipelineCache::default_folder());
    if (!cache) {
        return std::unexpected(cache.error());
    }
    if (auto g = run_grid(context, plan, cache->get(), results); !g) {
        return g;
    }
    if (auto t = run_terms(context, plan, cache->get(), results); !t) {
        return t;
    }
    (void)cache->save();  // a cache that cannot be written only costs the next run time
    results.fits = fit_costs(results.grid);
    auto frame = default_frame(context, {plan.overlap.width, plan.overlap.height});
    if (!frame) {
        return std::unexpected(frame.error());
    }
    const fs::path scratch =
        fs::temp_directory_path() / ("vkshade-bench-" + std::to_string(::getpid()));
    auto done = run_processes(*frame, plan, scratch, results);
    std::error_code ec;
    fs::remove_all(scratch, ec);
    return done;
}

engine::Result<void> write_text(const fs::path& path, const std::string& text) {
    return engine::write_file_atomic(path, std::vector<uint8_t>(text.begin(), text.end()));
}

}  // namespace

int run_bench_command(int argc, const char* const* argv) {
    const auto options = parse_bench_options(argc, argv);
    if (const auto done = exit_before_running(
            options, [](const BenchOptions& o) { return o.help ? kUsage : nullptr; })) {
        return *done;
    }
    engine::ContextOptions context_options;
    context_options.validation = options->validation;
    auto context = engine::Context::create(context_options);
    if (!context) {
        return report_error(context.error());
    }
    BenchResults results;
    results.quick = options->quick;
    results.machine = describe_machine(*context);
    if (auto run = run_all(*context, make_plan(options->quick), results); !run) {
        return report_error(run.error());
    }
    std::cout << format_table(results);
    if (auto w = write_text(options->out, to_json(results).dump(2) + "\n"); !w) {
        return report_error(w.error());
    }
    if (options->markdown) {
        if (auto w = write_text(*options->markdown, to_markdown(results)); !w) {
            return report_error(w.error());
        }
    }
    return validation_exit_code(options->validation, context->validation_counts());
}

}  // namespace app
