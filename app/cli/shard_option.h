// app/cli/shard_option.h — `--shard I/N`: which of N contiguous blocks of work this process does,
// with `auto` read from the scheduler that started it.
//
// vkshade is a task for existing schedulers, not a scheduler (README "Scale-out"): a Slurm job
// array, a Kubernetes Indexed Job or GNU parallel starts N copies of one command line, and each
// copy learns its index from its environment. Block I of `total` items is
// [floor(I*total/N), floor((I+1)*total/N)): the blocks are contiguous, in order, cover every item
// once, and differ in size by at most one.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/error.h"

namespace app {

/// Shard `index` of `count` (0 <= index < count).
struct Shard {
    int index = 0;
    int count = 1;
    bool operator==(const Shard&) const = default;
};

/// A half-open range of item numbers [begin, end).
struct Block {
    int begin = 0;
    int end = 0;
    int size() const { return end - begin; }
    bool operator==(const Block&) const = default;
};

/// Block `shard.index` of `total` items (frames, sweep cases) split into `shard.count` blocks.
Block shard_block(const Shard& shard, int total);

/// Reads an environment variable: the value, or nullptr when it is not set.
using EnvLookup = std::function<const char*(const char*)>;

/// The process environment (std::getenv).
EnvLookup process_environment();

/// Parses `I/N` (`flag` names the flag in errors); an explicit I/N never reads the environment.
/// I is an integer >= 0 or `auto`, from the innermost scheduler: PARALLEL_SEQ - 1 (GNU parallel,
/// also when it runs inside a Slurm task or a pod), else JOB_COMPLETION_INDEX (Kubernetes Indexed
/// Jobs), else SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN (divided by SLURM_ARRAY_TASK_STEP when
/// that is above 1). N is an integer >= 1 or `auto`: SLURM_ARRAY_TASK_COUNT, only when I is
/// Slurm's too. A missing, malformed or inconsistent value is kInvalidInput, one line naming the
/// variable.
engine::Result<Shard> parse_shard(const std::string& flag, std::string_view text,
                                  const EnvLookup& env);

/// "<prefix>02-of-16.json" (prefix "shard-"): the file a shard writes its record to, I padded to
/// the digits of N so that the names sort in shard order.
std::string shard_file_name(std::string_view prefix, const Shard& shard);

/// The shard whose record `name` is, if it is "<prefix>I-of-N.json" with 0 <= I < N.
std::optional<Shard> parse_shard_file_name(std::string_view prefix, std::string_view name);

/// "2/4": how the shard is written in messages.
std::string to_string(const Shard& shard);

/// Refuses a shard that leaves blocks empty: more shards than `total` items. `what` names the
/// items ("--frames 3"), for the message.
engine::Result<void> check_shard_fits(const Shard& shard, int total, const std::string& what);

}  // namespace app
