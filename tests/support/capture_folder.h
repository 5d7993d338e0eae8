// tests/support/capture_folder.h — what a capture leaves in its --out folder, as the robustness
// tests check it: whole PNG files, no temporaries, capture.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vkshade_test {

/// The file's bytes; "" when it cannot be read.
std::string read_file(const std::filesystem::path& path);

/// The file parsed as JSON; a discarded value (is_discarded()) when missing or not JSON.
nlohmann::json read_json(const std::filesystem::path& path);

/// "frame_0007.png": the name vkshade gives frame k of a PNG capture of `frames` frames (README
/// "What a capture writes": k padded to the digits of the last frame number, at least 4).
std::string frame_name(int k, long long frames = 1);

/// The per-frame records of the capture in `dir`: capture.json's "frames", or, for a capture that
/// streamed them, the lines of the file its "frames_file" names. Empty when there are none.
std::vector<nlohmann::json> frame_records(const std::filesystem::path& dir);

/// Whether `path` is a whole PNG: signature first, IEND chunk last.
bool is_complete_png(const std::filesystem::path& path);

/// The names of the temporary files ("*.tmp-PID") left in `dir`.
std::vector<std::string> leftover_temporaries(const std::filesystem::path& dir);

/// The command buffers a capture of `frames` frames records with `slots` frames in flight and
/// --gpu-time-every `every` (frames [0, every) and multiples of `every` timed): each slot records
/// once for the frames it times and once for those it does not (engine/rendering/offscreen.h,
/// GpuTime), each recording only on its first use, except that frame 0 clears where the later
/// frames keep the colour, so slot 0's timed recording is made again when a later frame uses it.
uint64_t expected_recordings(uint64_t frames, uint64_t slots, uint64_t every);

}  // namespace vkshade_test
