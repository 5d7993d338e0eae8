// app/viewer/screenshot.cpp — writing the PNG and the JSON beside it.
#include "app/viewer/screenshot.h"

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "app/scene_io/scene_json.h"
#include "engine/core/atomic_file.h"
#include "engine/image/png.h"

namespace viewer {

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
    if (auto written = engine::write_png(png, *in.image); !written) {
        return std::unexpected(written.error());
    }
    nlohmann::json doc = {
        {"image", png.filename().string()},
        {"view", engine::view::to_string(in.view.mode)},
        {"split", in.view.split},
        {"split_x", in.view.split * float(in.image->width)},
        {"difference_full_scale", in.view.diff_scale},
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
