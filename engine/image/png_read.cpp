// engine/image/png_read.cpp — PNG decoding: a check of the file's chunks, then stb_image.
//
// stb_image decodes leniently: it ignores CRCs and accepts some truncated files, so a damaged
// image would decode into garbage and be reported as a mismatch. inspect_png walks the chunks
// first and refuses what is not a whole, undamaged PNG, naming the byte where it goes wrong; stb
// then decodes a copy holding only the chunks it needs.
// This file owns a private copy of stb_image (STB_IMAGE_STATIC), so it cannot clash with a test
// binary that includes stb_image's implementation too.
#include "engine/image/png.h"

#include <zlib.h>

#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "engine/image/stb_warnings_off.h"
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#include <stb_image.h>
#include "engine/image/stb_warnings_on.h"

namespace engine {

namespace {

constexpr std::array<uint8_t, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
constexpr bool kCheckCrc = false;  // the fuzz build: let mutated chunks reach stb_image
#else
constexpr bool kCheckCrc = true;
#endif

std::unexpected<Error> bad(const std::string& name, const std::string& why) {
    return fail(Error::Kind::kInvalidInput, name + ": " + why);
}

uint32_t be32(const uint8_t* p) {
    return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

// The chunk type as text, or "0x..." (its bytes in hex) when it is not four ASCII letters.
std::string chunk_type(const uint8_t* p) {
    std::string type(reinterpret_cast<const char*>(p), 4);
    for (const char c : type) {
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'))) {
            char hex[16];
            std::snprintf(hex, sizeof hex, "0x%08x", be32(p));
            return hex;
        }
    }
    return type;
}

// The combinations of colour type and bit depth the PNG specification allows (table 11.1).
bool valid_depth(int color_type, int depth) {
    switch (color_type) {
        case 0:
            return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
        case 3:
            return depth == 1 || depth == 2 || depth == 4 || depth == 8;
        case 2:
        case 4:
        case 6:
            return depth == 8 || depth == 16;
        default:
            return false;
    }
}

Result<PngInfo> parse_ihdr(const uint8_t* data, uint32_t length, const std::string& name) {
    if (length != 13) {
        return bad(
            name, "damaged: the IHDR chunk has " + std::to_string(length) + " bytes instead of 13");
    }
    PngInfo info;
    info.width = be32(data);
    info.height = be32(data + 4);
    info.bit_depth = data[8];
    info.color_type = data[9];
    info.interlaced = data[12] == 1;
    constexpr uint32_t kMaxSide = 0x7fffffffu;  // the specification's limit
    if (info.width == 0 || info.height == 0 || info.width > kMaxSide || info.height > kMaxSide) {
        return bad(name, "damaged: the header gives a size of " + std::to_string(info.width) + "x" +
                             std::to_string(info.height));
    }
    if (!valid_depth(info.color_type, info.bit_depth)) {
        return bad(name, "damaged: colour type " + std::to_string(info.color_type) +
                             " with bit depth " + std::to_string(info.bit_depth) +
                             " is not a PNG format");
    }
    if (data[10] != 0 || data[11] != 0 || data[12] > 1) {
        return bad(name, "damaged: unknown compression, filter or interlace method in the header");
    }
    info.has_transparency = info.color_type == 4 || info.color_type == 6;
    return info;
}

}  // namespace

std::string PngInfo::describe() const {
    const char* kind = "RGBA";
    switch (color_type) {
        case 0:
            kind = "grey";
            break;
        case 2:
            kind = "RGB";
            break;
        case 3:
            kind = "palette";
            break;
        case 4:
            kind = "grey+alpha";
            break;
        default:
            break;
    }
    return std::to_string(bit_depth) + "-bit " + kind + (interlaced ? ", interlaced" : "");
}

namespace {

/// A chunk the decoder needs: its type and where its data lies in the file.
struct ChunkRef {
    std::string type;
    size_t data = 0;
    uint32_t length = 0;
};

/// What the walk over the chunks has seen so far.
struct Walk {
    PngInfo info;
    bool seen_header = false, seen_palette = false;
    uint64_t image_data = 0;       ///< bytes in all IDAT chunks
    std::vector<ChunkRef> needed;  ///< IHDR, PLTE, tRNS and IDAT, in file order
};

// Checks the chunk at `pos` and records it in `walk`; returns whether it was IEND.
Result<bool> take_chunk(std::span<const uint8_t> bytes, size_t pos, const std::string& name,
                        Walk& walk) {
    const size_t left = bytes.size() - pos;
    if (left < 12) {
        return bad(name, "truncated: the file ends at byte " + std::to_string(bytes.size()) +
                             " before its IEND chunk");
    }
    const uint8_t* chunk = bytes.data() + pos;
    const uint32_t length = be32(chunk);
    const std::string type = chunk_type(chunk + 4);
    const std::string where = " at byte " + std::to_string(pos);
    if (type.starts_with("0x")) {  // a PNG chunk type is four ASCII letters
        return bad(name,
                   "damaged: the chunk" + where + " has the type " + type + ", not four letters");
    }
    if (length > 0x7fffffffu || length > left - 12) {
        return bad(name, "truncated: the " + type + " chunk" + where + " needs " +
                             std::to_string(uint64_t{length} + 12) + " bytes, the file has " +
                             std::to_string(left) + " left");
    }
    if (kCheckCrc &&
        static_cast<uint32_t>(crc32(0L, chunk + 4, length + 4)) != be32(chunk + 8 + length)) {
        return bad(name, "damaged: the " + type + " chunk" + where + " fails its CRC check");
    }
    if (!walk.seen_header) {
        if (type != "IHDR") {
            return bad(name, "damaged: the first chunk is " + type + ", not IHDR");
        }
        auto header = parse_ihdr(chunk + 8, length, name);
        if (!header) {
            return std::unexpected(header.error());
        }
        walk.info = *header;
        walk.seen_header = true;
    } else if (type == "IHDR") {
        return bad(name, "damaged: a second IHDR chunk" + where);
    }
    // A critical chunk (upper-case first letter) that a reader does not know must not be skipped.
    const bool known = type == "IHDR" || type == "PLTE" || type == "IDAT" || type == "IEND";
    if (!known && type[0] >= 'A' && type[0] <= 'Z') {
        return bad(name, "uses the critical chunk " + type + where +
                             ", which this PNG reader does not know");
    }
    walk.seen_palette = walk.seen_palette || type == "PLTE";
    walk.info.has_transparency = walk.info.has_transparency || type == "tRNS";
    walk.image_data += type == "IDAT" ? length : 0;
    if (type == "IHDR" || type == "PLTE" || type == "tRNS" || type == "IDAT") {
        walk.needed.push_back({type, pos + 8, length});
    }
    return type == "IEND";
}

Result<Walk> walk_chunks(std::span<const uint8_t> bytes, const std::string& name) {
    if (bytes.empty()) {
        return bad(name, "not a PNG file (the file is empty)");
    }
    if (bytes.size() < kSignature.size() ||
        std::memcmp(bytes.data(), kSignature.data(), kSignature.size()) != 0) {
        return bad(name, "not a PNG file (no PNG signature)");
    }
    Walk walk;
    for (size_t pos = kSignature.size();;) {
        auto end = take_chunk(bytes, pos, name, walk);
        if (!end) {
            return std::unexpected(end.error());
        }
        if (*end) {
            break;
        }
        pos += size_t{be32(bytes.data() + pos)} + 12;
    }
    if (walk.image_data == 0) {
        return bad(name, "damaged: no image data (no IDAT chunk, or only empty ones)");
    }
    if (walk.info.color_type == 3 && !walk.seen_palette) {
        return bad(name, "damaged: a palette image without a PLTE chunk");
    }
    return walk;
}

void append_chunk(std::vector<uint8_t>& out, const char* type, std::span<const uint8_t> data) {
    for (int shift = 24; shift >= 0; shift -= 8) {
        out.push_back(static_cast<uint8_t>(data.size() >> shift));
    }
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    out.insert(out.end(), 4, 0);  // stb_image does not read the CRC; the file's were checked
}

// The PNG stb_image is given: only the chunks it needs, the image data joined into one IDAT.
// stb then never meets what it treats specially (Apple's CgBI chunk) or trips on (an empty IDAT).
std::vector<uint8_t> decoder_stream(std::span<const uint8_t> bytes, const Walk& walk) {
    std::vector<uint8_t> out(kSignature.begin(), kSignature.end());
    std::vector<uint8_t> image_data;
    image_data.reserve(walk.image_data);
    for (const ChunkRef& c : walk.needed) {
        const auto data = bytes.subspan(c.data, c.length);
        if (c.type == "IDAT") {
            image_data.insert(image_data.end(), data.begin(), data.end());
        } else {
            append_chunk(out, c.type.c_str(), data);
        }
    }
    append_chunk(out, "IDAT", image_data);
    append_chunk(out, "IEND", {});
    return out;
}

/// Refuses image data that inflates past `limit` bytes, counting in a 64 KiB buffer; a stream
/// that zlib cannot read is refused too. (A short stream is left to the decoder to report.)
Result<void> check_inflated_size(std::span<const uint8_t> bytes, const Walk& walk, uint64_t limit,
                                 const std::string& name) {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) {
        return fail(Error::Kind::kIo, name + ": zlib could not start");
    }
    std::vector<uint8_t> scratch(64 * 1024);
    uint64_t total = 0;
    int status = Z_OK;
    for (const ChunkRef& c : walk.needed) {
        if (c.type != "IDAT" || status == Z_STREAM_END) {
            continue;
        }
        z.next_in = const_cast<Bytef*>(bytes.data() + c.data);
        z.avail_in = c.length;
        while (z.avail_in > 0 && status == Z_OK) {
            z.next_out = scratch.data();
            z.avail_out = static_cast<uInt>(scratch.size());
            status = inflate(&z, Z_NO_FLUSH);
            total += scratch.size() - z.avail_out;
            if (status == Z_BUF_ERROR && z.avail_out == 0) {
                status = Z_OK;
            }
            if (total > limit) {
                inflateEnd(&z);
                return bad(name, "the image data inflates to more than the " +
                                     std::to_string(limit) + " bytes its header's " +
                                     std::to_string(walk.info.width) + "x" +
                                     std::to_string(walk.info.height) +
                                     " needs (a decompression bomb); refused");
            }
        }
        if (status != Z_OK && status != Z_STREAM_END) {
            const std::string why = z.msg != nullptr ? z.msg : "error " + std::to_string(status);
            inflateEnd(&z);
            return bad(name, "cannot decode the image data (zlib: " + why + ")");
        }
    }
    inflateEnd(&z);
    return {};
}

}  // namespace

Result<PngInfo> inspect_png(std::span<const uint8_t> bytes, const std::string& name) {
    auto walk = walk_chunks(bytes, name);
    if (!walk) {
        return std::unexpected(walk.error());
    }
    return walk->info;
}

namespace {

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

// stb_image expands everything to RGBA at 8 or 16 bits; T is stbi_uc or stbi_us.
template <typename T>
void take_pixels(const T* rgba, DecodedPng& out) {
    constexpr double kMax = sizeof(T) == 1 ? 255.0 : 65535.0;
    const size_t n = size_t{out.info.width} * out.info.height;
    out.image.bytes.resize(n * 4);
    for (size_t i = 0; i < n * 4; ++i) {
        // 8 bits: as stored; 16 bits: to the nearest 8-bit level (integer arithmetic, exact).
        out.image.bytes[i] =
            sizeof(T) == 1 ? static_cast<uint8_t>(rgba[i])
                           : static_cast<uint8_t>((uint32_t{rgba[i]} * 255u + 32767u) / 65535u);
        if (i % 4 == 3 && out.transparent_x < 0 && rgba[i] != static_cast<T>(kMax)) {
            out.transparent_x = static_cast<int>((i / 4) % out.info.width);
            out.transparent_y = static_cast<int>((i / 4) / out.info.width);
            out.transparent_alpha = static_cast<double>(rgba[i]) / kMax;
        }
    }
}

}  // namespace

Result<DecodedPng> decode_png(std::span<const uint8_t> bytes, const std::string& name) {
    auto walk = walk_chunks(bytes, name);
    if (!walk) {
        return std::unexpected(walk.error());
    }
    if (auto size = check_inflated_size(bytes, *walk, png_raw_bytes(walk->info), name); !size) {
        return std::unexpected(size.error());
    }
    const std::vector<uint8_t> stream = decoder_stream(bytes, *walk);
    if (stream.size() > size_t{0x7fffffff}) {
        return bad(name, "too large to decode (over 2 GiB of image data)");
    }
    DecodedPng out;
    out.info = walk->info;
    out.image.width = out.info.width;
    out.image.height = out.info.height;
    int w = 0, h = 0, channels = 0;
    const auto length = static_cast<int>(stream.size());
    std::unique_ptr<void, StbFree> pixels;
    if (out.info.bit_depth == 16) {
        pixels.reset(stbi_load_16_from_memory(stream.data(), length, &w, &h, &channels, 4));
    } else {
        pixels.reset(stbi_load_from_memory(stream.data(), length, &w, &h, &channels, 4));
    }
    if (!pixels) {
        // stb's reason can quote a chunk's bytes: keep it printable, so the error stays one line.
        const char* failure = stbi_failure_reason();
        // stb gives "outofmem", or no reason at all where its inflate buffer's malloc fails: the
        // machine's failure (exit code 1), not the file's.
        if (failure == nullptr || std::strcmp(failure, "outofmem") == 0) {
            return fail(Error::Kind::kIo, name + ": out of memory while decoding the image");
        }
        std::string reason = failure;
        for (char& c : reason) {
            c = c >= 32 && c < 127 ? c : '?';
        }
        return bad(name, "cannot decode the image data (" + reason + ")");
    }
    if (static_cast<uint32_t>(w) != out.info.width || static_cast<uint32_t>(h) != out.info.height) {
        return bad(name, "cannot decode: the decoder read a different size than the header's");
    }
    if (out.info.bit_depth == 16) {
        take_pixels(static_cast<const stbi_us*>(pixels.get()), out);
    } else {
        take_pixels(static_cast<const stbi_uc*>(pixels.get()), out);
    }
    return out;
}

}  // namespace engine
