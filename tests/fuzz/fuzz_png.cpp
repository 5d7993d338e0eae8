// tests/fuzz/fuzz_png.cpp — libFuzzer harness for PNG decoding (engine::decode_png), the reader of
// `vkshade compare`'s untrusted image.
//
// Any bytes must decode to an image of the header's size with 4 bytes per pixel, or give a one-line
// error naming the file: no crash, no sanitizer report, no hang. As compare does, images over 4096
// a side (compare: the device's limit) are not decoded, so one input cannot allocate gigabytes.
// The fuzz build skips the chunk CRCs (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION), so mutations
// reach stb_image. Seeds (corpus/png/): 8x6 images of every colour type and bit depth with random
// pixels, a palette with tRNS and an Adam7-interlaced image, written with Python's zlib.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include "engine/image/png.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::span<const uint8_t> bytes(data, size);
    const auto bad_message = [](const std::string& message) {
        return message.find('\n') != std::string::npos || !message.starts_with("fuzz.png: ");
    };
    const auto info = engine::inspect_png(bytes, "fuzz.png");
    if (!info) {
        if (bad_message(info.error().message)) {
            std::fprintf(stderr, "bad error message: [%s]\n", info.error().message.c_str());
            __builtin_trap();
        }
        return 0;
    }
    if (info->width > 4096 || info->height > 4096) {
        return 0;
    }
    const auto png = engine::decode_png(bytes, "fuzz.png");
    if (!png) {
        if (bad_message(png.error().message)) {
            std::fprintf(stderr, "bad error message: [%s]\n", png.error().message.c_str());
            __builtin_trap();
        }
        return 0;
    }
    if (png->image.width != info->width || png->image.height != info->height ||
        png->image.bytes.size() != size_t{info->width} * info->height * 4) {
        __builtin_trap();  // a decoded image has the header's size
    }
    return 0;
}
