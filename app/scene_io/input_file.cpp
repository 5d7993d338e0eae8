// app/scene_io/input_file.cpp — type and size checks before reading, then a bounded read.
#include "app/scene_io/input_file.h"

#include <fstream>
#include <system_error>
#include <vector>

namespace app {
namespace {

std::unexpected<engine::Error> invalid(const std::string& message) {
    return engine::fail(engine::Error::Kind::kInvalidInput, message);
}

}  // namespace

engine::Result<std::string> read_input_file(const std::filesystem::path& path, size_t max_bytes,
                                            const std::string& what) {
    namespace fs = std::filesystem;
    const std::string name = path.string();
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
        return invalid(name + ": cannot open the " + what);
    }
    if (!fs::is_regular_file(status) && !fs::is_fifo(status)) {
        return invalid(name + ": not a regular file; cannot read it as the " + what);
    }
    const auto too_large = [&](const std::string& size) {
        return invalid(name + ": the " + what + " is too large (" + size + " bytes; the limit is " +
                       std::to_string(max_bytes) + ")");
    };
    if (fs::is_regular_file(status)) {
        const uintmax_t size = fs::file_size(path, ec);
        if (!ec && size > max_bytes) {
            return too_large(std::to_string(size));
        }
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return invalid(name + ": cannot open the " + what);
    }
    // Read in blocks up to one past the limit: a pipe, or a file that grows, has no size to check.
    std::string text;
    std::vector<char> block(1 << 16);
    while (in && text.size() <= max_bytes) {
        in.read(block.data(), static_cast<std::streamsize>(block.size()));
        text.append(block.data(), static_cast<size_t>(in.gcount()));
    }
    if (in.bad()) {
        return invalid(name + ": cannot read the " + what);
    }
    if (text.size() > max_bytes) {
        return too_large("more than " + std::to_string(max_bytes));
    }
    return text;
}

}  // namespace app
