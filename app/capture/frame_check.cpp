// app/capture/frame_check.cpp — checking frame files (app/capture/frame_check.h).
#include "app/capture/frame_check.h"

#include <zlib.h>

#include <cstdio>
#include <cstring>

#include "app/common/untrusted_file.h"

namespace app {
namespace {

uint32_t get_u32(std::string_view bytes, size_t at) {
    const auto b = [&](size_t i) { return static_cast<uint32_t>(static_cast<uint8_t>(bytes[i])); };
    return b(at) << 24 | b(at + 1) << 16 | b(at + 2) << 8 | b(at + 3);
}

std::string png_problem(std::string_view bytes, uint32_t width, uint32_t height) {
    constexpr std::string_view kSignature{"\x89PNG\r\n\x1a\n", 8};
    if (bytes.empty()) {
        return "empty (0 bytes)";
    }
    if (!bytes.starts_with(kSignature)) {
        return "not a PNG (no PNG signature)";
    }
    size_t at = kSignature.size();
    bool first = true;
    while (at + 12 <= bytes.size()) {
        const uint32_t length = get_u32(bytes, at);
        const std::string_view type = bytes.substr(at + 4, 4);
        if (length > bytes.size() - at - 12) {
            return "truncated in chunk " + std::string(type);
        }
        const auto* typed = reinterpret_cast<const Bytef*>(bytes.data() + at + 4);
        const auto crc = static_cast<uint32_t>(crc32(0L, typed, length + 4));
        if (crc != get_u32(bytes, at + 8 + length)) {
            return "bad CRC in chunk " + std::string(type);
        }
        if (first && (type != "IHDR" || length != 13)) {
            return "its first chunk is not an IHDR";
        }
        if (first && (get_u32(bytes, at + 8) != width || get_u32(bytes, at + 12) != height)) {
            return "it is " + std::to_string(get_u32(bytes, at + 8)) + "x" +
                   std::to_string(get_u32(bytes, at + 12)) + ", the capture " +
                   std::to_string(width) + "x" + std::to_string(height);
        }
        first = false;
        at += 12 + length;
        if (type == "IEND") {
            return at == bytes.size() ? "" : "bytes after its IEND chunk";
        }
    }
    return "truncated (no IEND chunk)";
}

std::string ppm_problem(std::string_view bytes, uint32_t width, uint32_t height) {
    char header[48];
    const int n = std::snprintf(header, sizeof(header), "P6\n%u %u\n255\n", width, height);
    const std::string_view expected(header, static_cast<size_t>(n));
    if (bytes.empty()) {
        return "empty (0 bytes)";
    }
    if (!bytes.starts_with(expected)) {
        return "not a " + std::to_string(width) + "x" + std::to_string(height) + " PPM (header)";
    }
    const size_t size = expected.size() + size_t{width} * height * 3;
    if (bytes.size() != size) {
        return (bytes.size() < size ? "truncated (" : "too long (") + std::to_string(bytes.size()) +
               " bytes, not " + std::to_string(size) + ")";
    }
    return "";
}

}  // namespace

std::string frame_bytes_problem(std::string_view bytes, ImageFormat format, uint32_t width,
                                uint32_t height) {
    return format == ImageFormat::kPpm ? ppm_problem(bytes, width, height)
                                       : png_problem(bytes, width, height);
}

engine::Result<FrameCheck> check_frame_file(const std::filesystem::path& path, ImageFormat format,
                                            uint32_t width, uint32_t height,
                                            const std::string& prefix) {
    // No frame of ours is larger than its raw pixels plus deflate's worst case and the chunks.
    const size_t raw = size_t{width} * height * 3 + height;
    auto read = read_untrusted_file(path, raw + raw / 100 + (1u << 16), prefix);
    if (!read) {
        return std::unexpected(read.error());
    }
    FrameCheck check;
    if (!*read) {
        return check;  // kMissing
    }
    check.why = frame_bytes_problem(**read, format, width, height);
    check.state = check.why.empty() ? FrameCheck::State::kWhole : FrameCheck::State::kDamaged;
    if (check.why.empty()) {
        check.bytes = std::move(**read);
    }
    return check;
}

}  // namespace app
