// app/compare/compare_check.cpp — loading the image to check, and the verdict.
#include "app/compare/compare_check.h"

#include <cstdio>
#include <span>

#include "app/scene_io/input_file.h"

namespace app {
namespace {

std::span<const uint8_t> as_bytes(const std::string& text) {
    return {reinterpret_cast<const uint8_t*>(text.data()), text.size()};
}

std::string millions(uint64_t pixels) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", static_cast<double>(pixels) / 1e6);
    return text;
}

/// The budget the header decides: the pixels, and the file's size against what they can need.
engine::Result<void> check_budget(const Candidate& c) {
    const std::string name = c.path.string();
    const std::string size = std::to_string(c.info.width) + "x" + std::to_string(c.info.height);
    const uint64_t pixels = uint64_t{c.info.width} * c.info.height;
    if (pixels > kMaxComparePixels) {
        return engine::invalid_input(name + ": " + size + " is " + millions(pixels) +
                                     " million pixels; compare takes at most " +
                                     millions(kMaxComparePixels) +
                                     " million (4096x4096), what it can decode, render and "
                                     "compare in about 1.1 GB");
    }
    const uint64_t raw = engine::png_raw_bytes(c.info);
    const uint64_t most = raw + raw / 8 + (uint64_t{16} << 20);
    if (c.bytes.size() > most) {
        return engine::invalid_input(name + ": the file has " + std::to_string(c.bytes.size()) +
                                     " bytes, more than a " + size + " " + c.info.describe() +
                                     " PNG can need (" + std::to_string(most) + "); refused");
    }
    return {};
}

}  // namespace

engine::Result<Candidate> read_candidate(const std::filesystem::path& path) {
    auto text = read_input_file(path, kMaxCompareFileBytes, "image");
    if (!text) {
        return std::unexpected(text.error());
    }
    Candidate c{path, std::move(*text), {}};
    auto info = engine::inspect_png(as_bytes(c.bytes), path.string());
    if (!info) {
        return std::unexpected(info.error());
    }
    c.info = *info;
    if (auto within = check_budget(c); !within) {
        return std::unexpected(within.error());
    }
    return c;
}

engine::Result<engine::ImageRgba8> decode_candidate(const Candidate& candidate) {
    auto png = engine::decode_png(as_bytes(candidate.bytes), candidate.path.string());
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
