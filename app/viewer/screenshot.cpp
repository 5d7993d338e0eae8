// app/viewer/screenshot.cpp — composing the view on the CPU and writing PNG + JSON.
#include "app/viewer/screenshot.h"

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "app/scene_io/scene_json.h"
#include "engine/core/atomic_file.h"
#include "engine/image/image_compare.h"
#include "engine/image/png.h"

namespace viewer {

engine::ImageRgba8 compose_view(const ScreenshotInput& in) {
    const bool srgb = in.params->srgb;
    if (in.view == ViewMode::kDifference && in.b != nullptr) {
        return engine::difference_heat_map(*in.a, *in.b, {}, double(in.diff_scale));
    }
    if (in.view == ViewMode::kSplit && in.b != nullptr) {
        engine::ImageRgba32f joined = *in.a;
        for (uint32_t y = 0; y < joined.height; ++y) {
            for (uint32_t x = 0; x < joined.width; ++x) {
                // composite.frag compares the pixel centre x + 0.5 with the split column.
                if (float(x) + 0.5f >= in.split_x) {
                    joined.at(x, y) = in.b->at(x, y);
                }
            }
        }
        return engine::to_rgba8(joined, srgb);
    }
    return engine::to_rgba8(*in.a, srgb);
}

engine::Result<std::filesystem::path> save_screenshot(const ScreenshotInput& in,
                                                      const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        return engine::fail(engine::Error::Kind::kIo,
                            "cannot create " + dir.string() + ": " + ec.message());
    }
    std::filesystem::path png;
    std::filesystem::path json;
    for (int n = 0; n < 10000; ++n) {
        char stem[32];
        std::snprintf(stem, sizeof(stem), "screenshot_%04d", n);
        png = dir / (std::string(stem) + ".png");
        json = dir / (std::string(stem) + ".json");
        if (!std::filesystem::exists(png) && !std::filesystem::exists(json)) {
            break;
        }
    }
    if (auto written = engine::write_png(png, compose_view(in)); !written) {
        return std::unexpected(written.error());
    }
    nlohmann::json doc = {
        {"image", png.filename().string()},
        {"view", to_string(in.view)},
        {"split_x", in.split_x},
        {"difference_full_scale", in.diff_scale},
        {"scene", app::scene_to_json(*in.params)},
        {"device", {{"name", in.device->name}, {"driver", in.device->driver_name}}},
    };
    const std::string text = doc.dump(2) + "\n";
    if (auto written =
            engine::write_file_atomic(json, std::vector<uint8_t>(text.begin(), text.end()));
        !written) {
        return std::unexpected(written.error());
    }
    return png;
}

}  // namespace viewer
