// app/compare/compare_check.cpp — loading the image to check, and the verdict.
#include "app/compare/compare_check.h"

#include <cstdio>

#include "app/scene_io/input_file.h"

namespace app {
namespace {

// stb_image takes the file's length as an int.
constexpr size_t kMaxFileBytes = 0x7fffffff;

}  // namespace

engine::Result<Candidate> read_candidate(const std::filesystem::path& path) {
    auto text = read_input_file(path, kMaxFileBytes, "image");
    if (!text) {
        return std::unexpected(text.error());
    }
    Candidate c{path, std::vector<uint8_t>(text->begin(), text->end()), {}};
    auto info = engine::inspect_png(c.bytes, path.string());
    if (!info) {
        return std::unexpected(info.error());
    }
    c.info = *info;
    return c;
}

engine::Result<engine::ImageRgba8> decode_candidate(const Candidate& candidate) {
    auto png = engine::decode_png(candidate.bytes, candidate.path.string());
    if (!png) {
        return std::unexpected(png.error());
    }
    if (png->transparent_x >= 0) {
        char alpha[32];
        std::snprintf(alpha, sizeof alpha, "%.4g", png->transparent_alpha);
        return engine::fail(engine::Error::Kind::kInvalidInput,
                            candidate.path.string() + ": not opaque: pixel (" +
                                std::to_string(png->transparent_x) + ", " +
                                std::to_string(png->transparent_y) + ") has alpha " + alpha +
                                "; compare checks opaque renderings (save it without alpha)");
    }
    return std::move(png->image);
}

Verdict judge(const engine::ImageRgba8& candidate, const engine::ImageRgba8& expected,
              const std::vector<uint8_t>& mask, const Thresholds& thresholds) {
    Verdict v;
    v.same_size = candidate.width == expected.width && candidate.height == expected.height;
    if (!v.same_size) {
        return v;
    }
    v.stats = engine::compare_images(engine::to_levels(candidate), engine::to_levels(expected),
                                     mask, thresholds.tolerance);
    const uint64_t all = v.stats.compared + v.stats.masked;
    v.masked_fraction = all > 0 ? static_cast<double>(v.stats.masked) / double(all) : 0.0;
    if (v.stats.compared > 0) {
        v.within_percent = 100.0 * static_cast<double>(v.stats.compared - v.stats.over_tolerance) /
                           static_cast<double>(v.stats.compared);
    }
    v.mean_ok = v.stats.compared > 0 && v.stats.mean_abs <= thresholds.max_mean;
    v.within_ok = v.stats.compared > 0 && v.within_percent >= thresholds.min_within;
    v.max_ok = v.stats.max_abs <= thresholds.max_abs;
    return v;
}

}  // namespace app
