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

}  // namespace app
