// app/capture/shard.cpp — a shard's frames, record name and record object (app/capture/shard.h).
#include "app/capture/shard.h"

#include <charconv>
#include <cstdio>

#include "app/capture/frame_encoder.h"

namespace app {
namespace {

constexpr std::string_view kPrefix = "shard-";
constexpr std::string_view kMiddle = "-of-";
constexpr std::string_view kSuffix = ".json";

std::optional<int> whole_int(std::string_view text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

}  // namespace

Block capture_frames(const Options& options) {
    return options.shard ? shard_block(*options.shard, options.frames) : Block{0, options.frames};
}

std::string shard_record_name(const Shard& shard) {
    const int width = static_cast<int>(std::to_string(shard.count).size());
    char name[64];
    std::snprintf(name, sizeof name, "shard-%0*d-of-%d.json", width, shard.index, shard.count);
    return name;
}

std::optional<Shard> parse_shard_record_name(std::string_view name) {
    if (!name.starts_with(kPrefix) || !name.ends_with(kSuffix)) {
        return std::nullopt;
    }
    const std::string_view core =
        name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
    const size_t middle = core.find(kMiddle);
    if (middle == std::string_view::npos) {
        return std::nullopt;
    }
    const auto index = whole_int(core.substr(0, middle));
    const auto count = whole_int(core.substr(middle + kMiddle.size()));
    if (!index || !count || *count < 1 || *index < 0 || *index >= *count) {
        return std::nullopt;
    }
    return Shard{*index, *count};
}

std::filesystem::path capture_record_path(const Options& options) {
    return options.out_dir /
           (options.shard ? shard_record_name(*options.shard) : std::string("capture.json"));
}

nlohmann::json shard_json(const Shard& shard, int frames) {
    const Block block = shard_block(shard, frames);
    return {{"index", shard.index},
            {"count", shard.count},
            {"first_frame", block.begin},
            {"end_frame", block.end},
            {"frames", frames}};
}

bool capture_owns_file(const Options& options, std::string_view name) {
    if (!options.shard) {
        return true;
    }
    if (name == capture_record_path(options).filename().string()) {
        return true;
    }
    const Block block = capture_frames(options);
    for (int frame = block.begin; frame < block.end; ++frame) {
        if (name == frame_file_name(frame, options.format)) {
            return true;
        }
    }
    return false;
}

}  // namespace app
