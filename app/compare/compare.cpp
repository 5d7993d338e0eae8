// app/compare/compare.cpp — `vkshade compare IMAGE.png [scene flags]`: is IMAGE vkshade's rendering
// of the scene?
//
// Renders the scene on the GPU into the output format a capture writes (8-bit UNORM, or sRGB with
// --srgb) at IMAGE's size, and the CPU reference of the same scene for its patch ids: the 1-pixel
// band where they change (silhouettes, the cube's edges, the lamp's outline) is left out, where a
// correct rasteriser may cover a pixel that another does not. Every input is checked before the
// device is asked for anything, and nothing is written unless every input was good.
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>
#include <optional>

#include "app/cli/commands.h"
#include "app/common/command.h"
#include "app/compare/compare_check.h"
#include "app/compare/compare_diagnose.h"
#include "app/compare/compare_options.h"
#include "app/compare/compare_output.h"
#include "app/compare/compare_rule.h"
#include "app/scene_io/obj_loader.h"
#include "engine/core/context.h"
#include "engine/reference/reference_renderer.h"
#include "engine/rendering/offscreen.h"

namespace app {
namespace {

using engine::Error;
using engine::Result;

Result<engine::Mesh> scene_mesh(const engine::MeshParams& params) {
    return params.kind == engine::MeshKind::kObj ? load_obj_mesh(params)
                                                 : engine::make_mesh(params);
}

/// The scene as compare renders it: at the image's size unless --size was given.
Result<engine::SceneParams> scene_for(const CompareOptions& o, const engine::PngInfo& image) {
    engine::SceneParams scene = o.base.scene;
    if (!o.base.size_given) {
        if (image.width > engine::kMaxImageSide || image.height > engine::kMaxImageSide) {
            return engine::fail(Error::Kind::kInvalidInput,
                                o.image.string() + ": " + std::to_string(image.width) + "x" +
                                    std::to_string(image.height) +
                                    " is larger than the largest image vkshade renders, " +
                                    std::to_string(engine::kMaxImageSide) + " a side");
        }
        scene.width = image.width;
        scene.height = image.height;
    } else if (uint64_t{scene.width} * scene.height > kMaxComparePixels) {
        return engine::fail(Error::Kind::kInvalidInput,
                            "--size " + std::to_string(scene.width) + "x" +
                                std::to_string(scene.height) +
                                ": compare renders at most 4096x4096 pixels (16.8 million)");
    }
    if (auto valid = engine::validate(scene); !valid) {
        return std::unexpected(valid.error());
    }
    return scene;
}

Result<void> check_device_size(const engine::SceneParams& scene, const CompareOptions& o,
                               const engine::Context& context) {
    const uint32_t limit = context.device_info().max_image_dimension_2d;
    if (scene.width <= limit && scene.height <= limit) {
        return {};
    }
    const std::string size = std::to_string(scene.width) + "x" + std::to_string(scene.height);
    const std::string what = o.base.size_given ? "--size " + size : o.image.string() + ": " + size;
    return engine::fail(Error::Kind::kInvalidInput,
                        what + " is larger than the device's maximum image size " +
                            std::to_string(limit) + " (compare renders the scene at this size)");
}

/// The renderer of what `vkshade --frames` writes for the scene: the GPU image in its output
/// format, at the scene's size. `mesh` must outlive it.
Result<engine::OffscreenRenderer> make_renderer(const engine::Context& context,
                                                const engine::SceneParams& scene,
                                                const engine::Mesh& mesh) {
    const auto format = engine::srgb_output(scene) ? engine::ColorFormat::kRgba8Srgb
                                                   : engine::ColorFormat::kRgba8Unorm;
    // The mesh was loaded (and an OBJ checked) before; the renderer gets a copy of it.
    engine::MeshLoader loader = [&mesh](const engine::MeshParams&) -> Result<engine::Mesh> {
        return mesh;
    };
    return engine::OffscreenRenderer::create(context, format, scene.width, scene.height, 1, loader);
}

Result<engine::Context> make_context(const CompareOptions& o) {
    engine::ContextOptions options;
    options.validation = o.base.validation;
    options.gpu_index = o.base.gpu_index;
    return engine::Context::create(options);
}

/// The command's end: the files of --out, the validation layer's verdict, then the line.
Result<void> report(const CompareOptions& o, const CompareRecord& record,
                    const engine::Context& context, const engine::ImageRgba8& image,
                    const engine::ImageRgba8& expected, const std::vector<uint8_t>& mask) {
    if (!o.out_dir.empty()) {
        if (auto written = write_compare_files(o.out_dir, record, context.device_info(), image,
                                               expected, mask);
            !written) {
            return written;
        }
    }
    if (o.base.validation && context.validation_counts().total() > 0) {
        return engine::fail(Error::Kind::kVulkan,
                            "the validation layer reported " +
                                std::to_string(context.validation_counts().total()) + " messages");
    }
    std::cout << summary_line(record) << "\n";
    return {};
}

/// Runs the comparison; returns whether the image matches.
Result<bool> compare(const CompareOptions& o, const std::string& command) {
    auto candidate = read_candidate(o.image);
    if (!candidate) {
        return std::unexpected(candidate.error());
    }
    auto scene = scene_for(o, candidate->info);
    if (!scene) {
        return std::unexpected(scene.error());
    }
    auto mesh = scene_mesh(scene->mesh);
    if (!mesh) {
        return std::unexpected(mesh.error());
    }
    auto context = make_context(o);
    if (!context) {
        return std::unexpected(context.error());
    }
    if (auto fits = check_device_size(*scene, o, *context); !fits) {
        return std::unexpected(fits.error());
    }
    // Decoded only now: the header's size has been checked against the device.
    auto image = decode_candidate(*candidate);
    if (!image) {
        return std::unexpected(image.error());
    }
    const double t = double(o.frame) / scene->fps;
    auto renderer = make_renderer(*context, *scene, *mesh);
    if (!renderer) {
        return std::unexpected(renderer.error());
    }
    auto expected = renderer->render_rgba8(*scene, t);
    if (!expected) {
        return std::unexpected(expected.error());
    }
    const engine::ReferenceImage reference = engine::render_reference(*scene, *mesh, t);
    CompareRecord record{&o,
                         &*scene,
                         t,
                         &candidate->info,
                         judge(*image, *expected, reference.mask, o.thresholds),
                         command,
                         nullptr};
    if (record.verdict.same_size && record.verdict.diff.compared == 0) {
        return engine::fail(Error::Kind::kInvalidInput,
                            o.image.string() +
                                ": every pixel lies in the band left out at silhouettes and "
                                "edges; nothing to compare (use a larger image)");
    }
    std::optional<Diagnosis> diagnosis;
    if (o.diagnose && record.verdict.same_size && !record.verdict.match()) {
        // gamma-twice writes sRGB although the scene may not: it gets a renderer of its own.
        std::optional<engine::OffscreenRenderer> other_encoding;
        const auto render = [&](const engine::SceneParams& s) -> Result<engine::ImageRgba8> {
            if (engine::srgb_output(s) == engine::srgb_output(*scene)) {
                return renderer->render_rgba8(s, t);
            }
            if (!other_encoding) {
                auto made = make_renderer(*context, s, *mesh);
                if (!made) {
                    return std::unexpected(made.error());
                }
                other_encoding = std::move(*made);
            }
            return other_encoding->render_rgba8(s, t);
        };
        auto found = diagnose(*scene, *image, reference.mask, o.thresholds,
                              record.verdict.diff.mean_abs, render);
        if (!found) {
            return std::unexpected(found.error());
        }
        diagnosis = std::move(*found);
        record.diagnosis = &*diagnosis;
    }
    if (auto done = report(o, record, *context, *image, *expected, reference.mask); !done) {
        return std::unexpected(done.error());
    }
    return record.verdict.match();
}

}  // namespace

int run_compare_command(int argc, const char* const* argv) {
    const auto options = parse_compare_options(argc, argv);
    if (const auto done = exit_before_running(options, [](const CompareOptions& o) {
            return o.base.mode == Mode::kHelp ? o.base.help_text.c_str() : nullptr;
        })) {
        return *done;
    }
    return run_at_edge("compare", options->image.string(), [&]() -> engine::Result<int> {
        auto matched = compare(*options, command_line(argc, argv));
        if (!matched) {
            return std::unexpected(matched.error());
        }
        return *matched ? 0 : 3;
    });
}

}  // namespace app
