// tests/support/capture_folder.cpp — reading what a capture left behind.
#include "tests/support/capture_folder.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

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

std::string frame_name(int k, long long frames) {
    // Written out here rather than taken from app/capture: the tests check the rule itself.
    const int digits =
        std::max(4, static_cast<int>(std::to_string(std::max(frames - 1, 0LL)).size()));
    char name[48];
    std::snprintf(name, sizeof name, "frame_%0*d.png", digits, k);
    return name;
}

std::vector<nlohmann::json> frame_records(const fs::path& dir) {
    const nlohmann::json doc = read_json(dir / "capture.json");
    std::vector<nlohmann::json> records;
    if (!doc.is_object()) {
        return records;
    }
    if (doc.contains("frames_file") && doc["frames_file"].is_string()) {
        std::ifstream in(dir / doc["frames_file"].get<std::string>());
        std::string line;
        while (std::getline(in, line)) {
            records.push_back(nlohmann::json::parse(line, nullptr, false));
        }
    } else if (doc.contains("frames") && doc["frames"].is_array()) {
        records.assign(doc["frames"].begin(), doc["frames"].end());
    }
    return records;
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

uint64_t expected_recordings(uint64_t frames, uint64_t slots, uint64_t every) {
    std::set<std::pair<uint64_t, bool>> used;  // (slot, timed)
    uint64_t slot0_timed_uses = 0;
    for (uint64_t k = 0; k < frames; ++k) {
        const bool timed = k < every || k % every == 0;
        used.emplace(k % slots, timed);
        if (k % slots == 0 && timed) {
            ++slot0_timed_uses;
        }
    }
    return used.size() + (slot0_timed_uses > 1 ? 1 : 0);
}

}  // namespace vkshade_test
