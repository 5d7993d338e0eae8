// tests/support/capture_folder.h — what a capture leaves in its --out folder, as the robustness
// tests check it: whole PNG files, no temporaries, capture.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vkshade_test {

/// The file's bytes; "" when it cannot be read.
std::string read_file(const std::filesystem::path& path);

/// The file parsed as JSON; a discarded value (is_discarded()) when missing or not JSON.
nlohmann::json read_json(const std::filesystem::path& path);

/// "frame_0007.png": the name vkshade gives frame k of a PNG capture.
std::string frame_name(int k);

/// Whether `path` is a whole PNG: signature first, IEND chunk last.
bool is_complete_png(const std::filesystem::path& path);

/// The names of the temporary files ("*.tmp-PID") left in `dir`.
std::vector<std::string> leftover_temporaries(const std::filesystem::path& dir);

}  // namespace vkshade_test
