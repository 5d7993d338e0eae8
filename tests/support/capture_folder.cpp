// tests/support/capture_folder.cpp — reading what a capture left behind.
#include "tests/support/capture_folder.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace vkshade_test {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

nlohmann::json read_json(const fs::path& path) {
    return nlohmann::json::parse(read_file(path), nullptr, false);
}

std::string frame_name(int k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", k);
    return name;
}

bool is_complete_png(const fs::path& path) {
    const std::string bytes = read_file(path);
    return bytes.size() > 20 && bytes.compare(1, 3, "PNG") == 0 &&
           bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
}

std::vector<std::string> leftover_temporaries(const fs::path& dir) {
    std::vector<std::string> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.path().filename().string().find(".tmp-") != std::string::npos) {
            found.push_back(e.path().filename().string());
        }
    }
    return found;
}

}  // namespace vkshade_test
