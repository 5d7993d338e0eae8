// tests/support/png_writer.cpp — a minimal PNG encoder over zlib (filter type 0 on every row).
#include "tests/support/png_writer.h"

#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>

namespace vkshade_test {

void put_be32(std::vector<uint8_t>& out, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) {
        out.push_back(static_cast<uint8_t>(v >> shift));
    }
}

void put_png_chunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
    put_be32(out, static_cast<uint32_t>(data.size()));
    const size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put_be32(out, static_cast<uint32_t>(
                      crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start))));
}

namespace {

int channels(int color_type) {
    switch (color_type) {
        case 0:
            return 1;
        case 2:
            return 3;
        case 3:
            return 1;
        case 4:
            return 2;
        default:
            return 4;
    }
}

}  // namespace

RawPng raw_png(uint32_t width, uint32_t height, int bit_depth, int color_type,
               std::vector<uint8_t> samples, std::vector<uint8_t> palette) {
    RawPng png;
    png.width = width;
    png.height = height;
    png.bit_depth = bit_depth;
    png.color_type = color_type;
    png.samples = std::move(samples);
    png.palette = std::move(palette);
    return png;
}

std::vector<uint8_t> encode_raw_png(const RawPng& png) {
    const size_t row = (size_t{png.width} * static_cast<size_t>(channels(png.color_type)) *
                            static_cast<size_t>(png.bit_depth) +
                        7) /
                       8;
    if (png.samples.size() != row * png.height) {
        throw std::runtime_error("encode_raw_png: samples do not fill the image");
    }
    std::vector<uint8_t> filtered;
    for (uint32_t y = 0; y < png.height; ++y) {
        filtered.push_back(0);  // filter type None
        filtered.insert(filtered.end(), png.samples.begin() + static_cast<long>(y * row),
                        png.samples.begin() + static_cast<long>((y + 1) * row));
    }
    uLongf packed_size = compressBound(static_cast<uLong>(filtered.size()));
    std::vector<uint8_t> packed(packed_size);
    if (compress2(packed.data(), &packed_size, filtered.data(), static_cast<uLong>(filtered.size()),
                  6) != Z_OK) {
        throw std::runtime_error("encode_raw_png: zlib failed");
    }
    packed.resize(packed_size);

    std::vector<uint8_t> out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<uint8_t> ihdr;
    put_be32(ihdr, png.width);
    put_be32(ihdr, png.height);
    ihdr.insert(ihdr.end(), {static_cast<uint8_t>(png.bit_depth),
                             static_cast<uint8_t>(png.color_type), 0, 0, 0});
    put_png_chunk(out, "IHDR", ihdr);
    if (!png.palette.empty()) {
        put_png_chunk(out, "PLTE", png.palette);
    }
    if (!png.trns.empty()) {
        put_png_chunk(out, "tRNS", png.trns);
    }
    for (const auto& [type, data] : png.extra_chunks) {
        put_png_chunk(out, type.c_str(), data);
    }
    for (size_t i = 0; i < png.empty_idats; ++i) {
        put_png_chunk(out, "IDAT", {});
    }
    const size_t pieces = std::max<size_t>(png.idat_pieces, 1);
    const size_t piece = (packed.size() + pieces - 1) / pieces;
    for (size_t start = 0; png.idat_pieces > 0 && start < packed.size(); start += piece) {
        const size_t end = std::min(packed.size(), start + piece);
        put_png_chunk(
            out, "IDAT",
            {packed.begin() + static_cast<long>(start), packed.begin() + static_cast<long>(end)});
    }
    put_png_chunk(out, "IEND", {});
    return out;
}

RawPng png_16bit(const engine::ImageRgba8& image, bool with_alpha) {
    RawPng png = raw_png(image.width, image.height, 16, with_alpha ? 6 : 2, {});
    for (size_t i = 0; i < image.bytes.size(); ++i) {
        if (i % 4 == 3 && !with_alpha) {
            continue;
        }
        const uint32_t v = uint32_t{image.bytes[i]} * 257u;
        png.samples.push_back(static_cast<uint8_t>(v >> 8));
        png.samples.push_back(static_cast<uint8_t>(v & 0xff));
    }
    return png;
}

RawPng png_grey(const engine::ImageRgba8& image, bool with_alpha) {
    RawPng png = raw_png(image.width, image.height, 8, with_alpha ? 4 : 0, {});
    for (size_t i = 0; i < image.bytes.size(); i += 4) {
        png.samples.push_back(image.bytes[i]);
        if (with_alpha) {
            png.samples.push_back(image.bytes[i + 3]);
        }
    }
    return png;
}

RawPng png_palette(const engine::ImageRgba8& image) {
    RawPng png = raw_png(image.width, image.height, 8, 3, {});
    std::map<uint32_t, uint8_t> index;
    for (size_t i = 0; i < image.bytes.size(); i += 4) {
        const uint32_t rgb = (uint32_t{image.bytes[i]} << 16) |
                             (uint32_t{image.bytes[i + 1]} << 8) | image.bytes[i + 2];
        auto [it, added] = index.try_emplace(rgb, static_cast<uint8_t>(index.size()));
        if (added) {
            if (index.size() > 256) {
                return {};
            }
            png.palette.insert(png.palette.end(),
                               {image.bytes[i], image.bytes[i + 1], image.bytes[i + 2]});
        }
        png.samples.push_back(it->second);
    }
    return png;
}

RawPng png_rgba(const engine::ImageRgba8& image) {
    return raw_png(image.width, image.height, 8, 6, image.bytes);
}

void write_bytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) {
        throw std::runtime_error("cannot write " + path.string());
    }
}

std::vector<uint8_t> read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace vkshade_test
