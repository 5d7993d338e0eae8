// engine/png.cpp — PNG encoding through stb_image_write, and atomic file writes.
//
// This file owns stb_image_write's implementation. Its compression level is a global of the
// library: encode_png sets it before every call, so the last caller's level is the one used.
#include "engine/png.h"

#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

// stb is C-style code: keep its warnings out of the build, which treats ours as errors.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#pragma GCC diagnostic ignored "-Wcast-qual"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace engine {

namespace {

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const auto* begin = static_cast<const uint8_t*>(data);
    out->insert(out->end(), begin, begin + size);
}

// errno of the call that just failed; EIO where the C library left it unset (ISO C lets fwrite
// and fflush fail without setting it).
int last_error() {
    return errno != 0 ? errno : EIO;
}

std::unexpected<Error> io_fail(const std::filesystem::path& path, int error_number) {
    return fail(Error::Kind::kIo, path.string() + ": " + std::strerror(error_number));
}

}  // namespace

std::vector<uint8_t> encode_png(const ImageRgba8& image, int compression) {
    assert(image.bytes.size() == size_t{image.width} * image.height * 4 &&
           "encode_png: the image must hold 4 bytes per pixel");
    std::vector<uint8_t> out;
    stbi_write_png_compression_level = std::clamp(compression, 0, 9);
    const int width = static_cast<int>(image.width);
    const int height = static_cast<int>(image.height);
    const int ok =
        stbi_write_png_to_func(append_bytes, &out, width, height, 4, image.bytes.data(), width * 4);
    if (ok == 0) {
        out.clear();
    }
    return out;
}

Result<void> write_file_atomic(const std::filesystem::path& path,
                               const std::vector<uint8_t>& bytes) {
    // Same folder as the target, so the rename never crosses a file system and stays atomic; the
    // pid keeps two processes writing the same file from sharing a temporary.
    std::filesystem::path temp = path;
    temp += ".tmp-" + std::to_string(getpid());

    errno = 0;
    std::FILE* file = std::fopen(temp.c_str(), "wb");
    if (file == nullptr) {
        return io_fail(path, last_error());
    }
    int error_number = 0;
    if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) {
        error_number = last_error();
    }
    if (std::fflush(file) != 0 && error_number == 0) {
        error_number = last_error();
    }
    // fclose reports write errors that buffering delayed (a full disk), so it is checked too.
    if (std::fclose(file) != 0 && error_number == 0) {
        error_number = last_error();
    }
    if (error_number == 0 && std::rename(temp.c_str(), path.c_str()) != 0) {
        error_number = last_error();
    }
    if (error_number != 0) {
        std::remove(temp.c_str());
        return io_fail(path, error_number);
    }
    return {};
}

Result<void> write_png(const std::filesystem::path& path, const ImageRgba8& image,
                       int compression) {
    const std::vector<uint8_t> bytes = encode_png(image, compression);
    if (bytes.empty()) {
        return fail(Error::Kind::kIo, path.string() + ": PNG encoding failed");
    }
    return write_file_atomic(path, bytes);
}

}  // namespace engine
