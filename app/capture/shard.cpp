// app/capture/shard.cpp — a shard's frames, record name and record object (app/capture/shard.h).
#include "app/capture/shard.h"

#include "app/capture/frame_encoder.h"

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
