// app/cli/shard_option.cpp — `--shard I/N` and its `auto` values from Slurm, Kubernetes and GNU
// parallel (app/cli/shard_option.h).
#include "app/cli/shard_option.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>

#include "app/common/text.h"

namespace app {
namespace {

using engine::Result;

constexpr long long kIntMax = std::numeric_limits<int>::max();

/// An index read from the environment, and the words that say where it came from.
struct EnvIndex {
    int index = 0;
    std::string source;  ///< "SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN", for messages
    bool slurm = false;
};

/// The integer in variable `name`, in [min, max]; nullopt when it is not set.
Result<std::optional<long long>> env_integer(const EnvLookup& env, const char* name, long long min,
                                             const std::string& prefix) {
    const char* value = env(name);
    if (value == nullptr || *value == '\0') {  // NAME= in a shell means "not set"
        return std::optional<long long>{};
    }
    auto parsed = parse_integer(name, value, min, kIntMax);
    if (!parsed) {
        return engine::invalid_input(prefix + parsed.error().message);
    }
    return std::optional<long long>{*parsed};
}

/// I from a Slurm job array: (SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP.
Result<EnvIndex> slurm_index(const EnvLookup& env, long long id, const std::string& prefix) {
    auto min = env_integer(env, "SLURM_ARRAY_TASK_MIN", 0, prefix);
    if (!min) {
        return std::unexpected(min.error());
    }
    if (!*min) {
        return engine::invalid_input(prefix +
                                     "SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_MIN is not");
    }
    auto step = env_integer(env, "SLURM_ARRAY_TASK_STEP", 1, prefix);
    if (!step) {
        return std::unexpected(step.error());
    }
    const long long offset = id - **min;
    const long long stride = step->value_or(1);
    if (offset < 0) {
        return engine::invalid_input(prefix + "SLURM_ARRAY_TASK_ID " + std::to_string(id) +
                                     " is below SLURM_ARRAY_TASK_MIN " + std::to_string(**min));
    }
    if (offset % stride != 0) {
        return engine::invalid_input(
            prefix + "SLURM_ARRAY_TASK_ID " + std::to_string(id) +
            " is not SLURM_ARRAY_TASK_MIN plus a multiple of SLURM_ARRAY_TASK_STEP " +
            std::to_string(stride));
    }
    return EnvIndex{static_cast<int>(offset / stride), "SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN",
                    true};
}

/// I from the innermost scheduler whose variable is set: GNU parallel (run inside a Slurm task or
/// a pod, its PARALLEL_SEQ is this process's own), then Kubernetes, then Slurm.
Result<EnvIndex> index_from_env(const EnvLookup& env, const std::string& prefix) {
    auto seq = env_integer(env, "PARALLEL_SEQ", 1, prefix);
    if (!seq) {
        return std::unexpected(seq.error());
    }
    if (*seq) {
        return EnvIndex{static_cast<int>(**seq - 1), "PARALLEL_SEQ - 1", false};
    }
    auto k8s = env_integer(env, "JOB_COMPLETION_INDEX", 0, prefix);
    if (!k8s) {
        return std::unexpected(k8s.error());
    }
    if (*k8s) {
        return EnvIndex{static_cast<int>(**k8s), "JOB_COMPLETION_INDEX", false};
    }
    auto slurm = env_integer(env, "SLURM_ARRAY_TASK_ID", 0, prefix);
    if (!slurm) {
        return std::unexpected(slurm.error());
    }
    if (*slurm) {
        return slurm_index(env, **slurm, prefix);
    }
    return engine::invalid_input(
        prefix +
        "I is auto but none of PARALLEL_SEQ (GNU parallel), JOB_COMPLETION_INDEX "
        "(Kubernetes) or SLURM_ARRAY_TASK_ID (Slurm) is set");
}

Result<int> count_from_env(const EnvLookup& env, const std::string& prefix) {
    auto count = env_integer(env, "SLURM_ARRAY_TASK_COUNT", 1, prefix);
    if (!count) {
        return std::unexpected(count.error());
    }
    if (!*count) {
        return engine::invalid_input(
            prefix +
            "N is auto but SLURM_ARRAY_TASK_COUNT is not set (N may be auto only in a "
            "Slurm job array)");
    }
    return static_cast<int>(**count);
}

bool is_auto(std::string_view text) {
    return lower(text) == "auto";
}

std::optional<int> whole_int(std::string_view text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

}  // namespace

Block shard_block(const Shard& shard, int total) {
    const auto at = [&](int i) {
        return static_cast<int>(int64_t{i} * int64_t{total} / int64_t{shard.count});
    };
    return {at(shard.index), at(shard.index + 1)};
}

EnvLookup process_environment() {
    return [](const char* name) -> const char* { return std::getenv(name); };
}

std::string shard_file_name(std::string_view prefix, const Shard& shard) {
    const int width = static_cast<int>(std::to_string(shard.count).size());
    char name[48];
    std::snprintf(name, sizeof name, "%0*d-of-%d.json", width, shard.index, shard.count);
    return std::string(prefix) + name;
}

std::optional<Shard> parse_shard_file_name(std::string_view prefix, std::string_view name) {
    constexpr std::string_view kMiddle = "-of-";
    constexpr std::string_view kSuffix = ".json";
    if (!name.starts_with(prefix) || !name.ends_with(kSuffix) ||
        name.size() < prefix.size() + kSuffix.size()) {
        return std::nullopt;
    }
    const std::string_view core =
        name.substr(prefix.size(), name.size() - prefix.size() - kSuffix.size());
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

std::string to_string(const Shard& shard) {
    return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

Result<Shard> parse_shard(const std::string& flag, std::string_view text, const EnvLookup& env) {
    const std::string prefix = flag + " " + std::string(text) + ": ";
    const auto parts = split(text, '/');
    if (parts.size() != 2) {
        return engine::invalid_input(flag + ": expected I/N (e.g. 0/4 or auto/auto), got '" +
                                     std::string(text) + "'");
    }
    Shard shard;
    if (is_auto(parts[1])) {
        auto count = count_from_env(env, prefix);
        if (!count) {
            return std::unexpected(count.error());
        }
        shard.count = *count;
    } else {
        auto count = parse_integer(flag + " N", parts[1], 1, kIntMax);
        if (!count) {
            return std::unexpected(count.error());
        }
        shard.count = static_cast<int>(*count);
    }
    if (!is_auto(parts[0])) {
        auto index = parse_integer(flag + " I", parts[0], 0, kIntMax);
        if (!index) {
            return std::unexpected(index.error());
        }
        if (*index >= shard.count) {
            return engine::invalid_input(prefix + "I must be below N (shards count from 0)");
        }
        shard.index = static_cast<int>(*index);
        return shard;
    }
    auto from_env = index_from_env(env, prefix);
    if (!from_env) {
        return std::unexpected(from_env.error());
    }
    // N from the Slurm array but I from a scheduler inside it would number another split.
    if (!from_env->slurm && is_auto(parts[1])) {
        return engine::invalid_input(prefix + "I comes from " + from_env->source +
                                     ", inside the Slurm array N would come from: give N");
    }
    // A Slurm array of another size than N would render some blocks twice or never.
    if (from_env->slurm && !is_auto(parts[1])) {
        auto slurm_count = env_integer(env, "SLURM_ARRAY_TASK_COUNT", 1, prefix);
        if (!slurm_count) {
            return std::unexpected(slurm_count.error());
        }
        if (*slurm_count && **slurm_count != shard.count) {
            return engine::invalid_input(prefix + "SLURM_ARRAY_TASK_COUNT is " +
                                         std::to_string(**slurm_count) +
                                         ", not N = " + std::to_string(shard.count));
        }
    }
    if (from_env->index >= shard.count) {
        return engine::invalid_input(prefix + from_env->source + " = " +
                                     std::to_string(from_env->index) +
                                     " is not below N = " + std::to_string(shard.count));
    }
    shard.index = from_env->index;
    return shard;
}

Result<void> check_shard_fits(const Shard& shard, int total, const std::string& what) {
    if (shard.count > total) {
        return engine::invalid_input("--shard " + to_string(shard) + ": " +
                                     std::to_string(shard.count) + " shards of " + what +
                                     " would leave some with nothing to do; use at most " +
                                     std::to_string(total) + " shards");
    }
    return {};
}

}  // namespace app
