// app/capture/shard.cpp — a shard's frames, record name and record object (app/capture/shard.h).
#include "app/capture/shard.h"

#include <charconv>

#include "app/capture/frame_name.h"

namespace app {
namespace {

constexpr std::string_view kPrefix = "shard-";

}  // namespace

Block capture_frames(const Options& options) {
    return options.shard ? shard_block(*options.shard, options.frames) : Block{0, options.frames};
}

std::string shard_record_name(const Shard& shard) {
    return shard_file_name(kPrefix, shard);
}

std::optional<Shard> parse_shard_record_name(std::string_view name) {
    return parse_shard_file_name(kPrefix, name);
}

std::filesystem::path capture_record_path(const Options& options) {
    return options.out_dir /
           (options.shard ? shard_record_name(*options.shard) : std::string("capture.json"));
}

std::string shard_stream_name(const Shard& shard) {
    std::string name = shard_record_name(shard);  // "shard-2-of-4.json"
    name.replace(name.size() - 5, 5, ".frames.jsonl");
    return name;
}

std::filesystem::path capture_stream_path(const Options& options) {
    return options.out_dir /
           (options.shard ? shard_stream_name(*options.shard) : std::string("frames.jsonl"));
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
    if (name == capture_record_path(options).filename().string() ||
        name == capture_stream_path(options).filename().string()) {
        return true;
    }
    // "frame_<k>.<ext>" with k in the block, however many digits the names are padded to.
    const std::string suffix = std::string(".") + format_extension(options.format);
    if (!name.starts_with("frame_") || !name.ends_with(suffix)) {
        return false;
    }
    const std::string_view digits = name.substr(6, name.size() - 6 - suffix.size());
    int frame = -1;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), frame);
    const Block block = capture_frames(options);
    return ec == std::errc{} && end == digits.data() + digits.size() && frame >= block.begin &&
           frame < block.end;
}

}  // namespace app
