// engine/core/pipeline_cache.h — a VkPipelineCache kept on disk between runs.
//
// The file lives in the user's cache folder ($XDG_CACHE_HOME/vkshade, else ~/.cache/vkshade), one
// file per device and driver: its name carries the vendor, device and pipeline-cache UUID, and its
// header repeats them with the driver version, the data size and a checksum. A missing, truncated,
// corrupt or foreign file is ignored (the run starts with an empty cache and says why); it is
// never handed to the driver. The file is replaced atomically, so a crash cannot leave half a
// cache behind.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

namespace engine {

class PipelineCache {
  public:
    /// How open() found the file.
    enum class Load {
        kNone,     ///< no folder given, or no file yet: an empty cache
        kLoaded,   ///< the file's data seeded the cache
        kIgnored,  ///< the file was corrupt or for another device/driver: an empty cache
    };

    /// $XDG_CACHE_HOME/vkshade when XDG_CACHE_HOME is an absolute path, else $HOME/.cache/vkshade;
    /// nullopt when neither is set.
    static std::optional<std::filesystem::path> default_folder();

    /// Creates the cache for `context`'s device, seeded from its file in `folder` when that file
    /// is valid. `folder` nullopt: an in-memory cache that save() does not write. A cache is only
    /// a speed-up: when the driver cannot create one (even unseeded), get() is VK_NULL_HANDLE and
    /// warning() says why. Never fails today; Result keeps the door open.
    static Result<PipelineCache> open(const Context& context,
                                      std::optional<std::filesystem::path> folder);
    PipelineCache() = default;

    VkPipelineCache get() const { return cache_.get(); }
    Load load() const { return load_; }
    /// One line for --verbose: "loaded 20480 bytes from ...", "ignored ...: checksum mismatch".
    const std::string& load_message() const { return message_; }
    /// Non-empty when the cache could not be created: one line for the user, the run goes on.
    const std::string& warning() const { return warning_; }
    /// The file this cache reads and writes; empty without a folder.
    const std::filesystem::path& path() const { return path_; }

    /// Writes the cache's data to path() through a temporary file and a rename, unless it is what
    /// was loaded. The error names the file; callers may treat it as a warning.
    Result<void> save() const;

  private:
    VkDevice device_ = VK_NULL_HANDLE;
    PipelineCacheHandle cache_;
    std::filesystem::path path_;
    std::string warning_;
    Load load_ = Load::kNone;
    std::string message_;
    size_t loaded_bytes_ = 0;
    uint64_t loaded_checksum_ = 0;
    // Identity of the device and driver, written into the file header.
    uint32_t vendor_id_ = 0;
    uint32_t device_id_ = 0;
    uint32_t driver_version_ = 0;
    uint8_t uuid_[VK_UUID_SIZE] = {};
};

}  // namespace engine
