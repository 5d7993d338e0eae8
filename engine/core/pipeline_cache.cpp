// engine/core/pipeline_cache.cpp — the cache file's header, validation, and atomic save.
#include "engine/core/pipeline_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "engine/core/atomic_file.h"

namespace engine {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'V', 'K', 'S', 'H', 'P', 'C', 'A', '1'};
// A cache larger than this is not ours: refuse it rather than allocate for it.
constexpr uintmax_t kMaxFileBytes = uintmax_t{256} << 20;

/// The file's own header, before the driver's data. Fixed-size fields, no padding.
struct FileHeader {
    char magic[8];
    uint32_t vendor_id;
    uint32_t device_id;
    uint32_t driver_version;
    uint32_t reserved;
    uint8_t uuid[VK_UUID_SIZE];
    uint64_t data_size;
    uint64_t checksum;  ///< FNV-1a 64 of the data
};
static_assert(sizeof(FileHeader) == 56, "the header layout is part of the file format");

uint64_t fnv1a(const uint8_t* data, size_t size) {
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < size; ++i) {
        h = (h ^ data[i]) * 1099511628211ull;
    }
    return h;
}

std::string hex(const uint8_t* bytes, size_t size) {
    std::string out;
    char two[3];
    for (size_t i = 0; i < size; ++i) {
        std::snprintf(two, sizeof(two), "%02x", bytes[i]);
        out += two;
    }
    return out;
}

/// Why `bytes` cannot seed a cache for this device, or "" when it can.
std::string reject_reason(const std::vector<uint8_t>& bytes, const FileHeader& expected) {
    if (bytes.size() < sizeof(FileHeader)) {
        return "truncated header";
    }
    FileHeader h{};
    std::memcpy(&h, bytes.data(), sizeof(h));
    if (std::memcmp(h.magic, kMagic, sizeof(kMagic)) != 0) {
        return "not a vkshade pipeline cache";
    }
    if (h.vendor_id != expected.vendor_id || h.device_id != expected.device_id ||
        h.driver_version != expected.driver_version ||
        std::memcmp(h.uuid, expected.uuid, VK_UUID_SIZE) != 0) {
        return "written for another device or driver";
    }
    if (h.data_size != bytes.size() - sizeof(FileHeader)) {
        return "size mismatch (truncated or extended)";
    }
    const uint8_t* data = bytes.data() + sizeof(FileHeader);
    if (fnv1a(data, h.data_size) != h.checksum) {
        return "checksum mismatch";
    }
    // The driver's own header (VkPipelineCacheHeaderVersionOne) must agree too.
    VkPipelineCacheHeaderVersionOne vk{};
    if (h.data_size < sizeof(vk)) {
        return "driver header truncated";
    }
    std::memcpy(&vk, data, sizeof(vk));
    if (vk.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE ||
        vk.vendorID != expected.vendor_id || vk.deviceID != expected.device_id ||
        std::memcmp(vk.pipelineCacheUUID, expected.uuid, VK_UUID_SIZE) != 0) {
        return "driver header does not match this device";
    }
    return "";
}

std::optional<std::vector<uint8_t>> read_small_file(const fs::path& path) {
    std::error_code ec;
    const uintmax_t size = fs::file_size(path, ec);
    if (ec || size > kMaxFileBytes) {
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

std::optional<fs::path> PipelineCache::default_folder() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && xdg[0] == '/') {
        return fs::path(xdg) / "vkshade";
    }
    if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0') {
        return fs::path(home) / ".cache" / "vkshade";
    }
    return std::nullopt;
}

Result<PipelineCache> PipelineCache::open(const Context& context, std::optional<fs::path> folder) {
    PipelineCache c;
    c.device_ = context.device();
    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(context.physical_device(), &props);
    c.vendor_id_ = props.vendorID;
    c.device_id_ = props.deviceID;
    c.driver_version_ = props.driverVersion;
    std::memcpy(c.uuid_, props.pipelineCacheUUID, VK_UUID_SIZE);

    std::vector<uint8_t> seed;
    c.message_ = "pipeline cache: in memory only";
    if (folder) {
        char ids[32];
        std::snprintf(ids, sizeof(ids), "%04x-%04x-", c.vendor_id_, c.device_id_);
        c.path_ = *folder / ("pipelines-" + std::string(ids) + hex(c.uuid_, VK_UUID_SIZE) + ".bin");
        c.message_ = "pipeline cache: none yet at " + c.path_.string();
        if (auto bytes = read_small_file(c.path_)) {
            FileHeader expected{};
            expected.vendor_id = c.vendor_id_;
            expected.device_id = c.device_id_;
            expected.driver_version = c.driver_version_;
            std::memcpy(expected.uuid, c.uuid_, VK_UUID_SIZE);
            if (const std::string why = reject_reason(*bytes, expected); why.empty()) {
                seed.assign(bytes->begin() + sizeof(FileHeader), bytes->end());
                c.load_ = Load::kLoaded;
                c.loaded_bytes_ = seed.size();
                c.loaded_checksum_ = fnv1a(seed.data(), seed.size());
                c.message_ = "pipeline cache: loaded " + std::to_string(seed.size()) +
                             " bytes from " + c.path_.string();
            } else {
                c.load_ = Load::kIgnored;
                c.message_ = "pipeline cache: ignored " + c.path_.string() + ": " + why;
            }
        }
    }

    VkPipelineCacheCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO;
    info.initialDataSize = seed.size();
    info.pInitialData = seed.empty() ? nullptr : seed.data();
    VkPipelineCache cache = VK_NULL_HANDLE;
    VkResult r = vkCreatePipelineCache(c.device_, &info, nullptr, &cache);
    if (r != VK_SUCCESS && !seed.empty()) {
        info.initialDataSize = 0;  // the driver may refuse the file's data: try an empty cache
        info.pInitialData = nullptr;
        c.load_ = Load::kIgnored;
        r = vkCreatePipelineCache(c.device_, &info, nullptr, &cache);
    }
    if (r != VK_SUCCESS) {
        c.path_.clear();  // nothing to save
        c.message_ = std::string("pipeline cache: not used (vkCreatePipelineCache failed: ") +
                     vk_result_name(r) + ")";
        c.warning_ = "vkCreatePipelineCache failed: " + std::string(vk_result_name(r)) +
                     "; pipelines are built without a cache";
        return c;
    }
    c.cache_ = PipelineCacheHandle(c.device_, cache);
    return c;
}

Result<void> PipelineCache::save() const {
    if (path_.empty() || !cache_) {
        return {};
    }
    size_t size = 0;
    if (VkResult r = vkGetPipelineCacheData(device_, cache_.get(), &size, nullptr);
        r != VK_SUCCESS) {
        return vk_fail("vkGetPipelineCacheData", r);
    }
    std::vector<uint8_t> bytes(sizeof(FileHeader) + size);
    if (VkResult r =
            vkGetPipelineCacheData(device_, cache_.get(), &size, bytes.data() + sizeof(FileHeader));
        r != VK_SUCCESS) {
        return vk_fail("vkGetPipelineCacheData", r);
    }
    bytes.resize(sizeof(FileHeader) + size);
    const uint64_t checksum = fnv1a(bytes.data() + sizeof(FileHeader), size);
    if (load_ == Load::kLoaded && size == loaded_bytes_ && checksum == loaded_checksum_) {
        return {};  // nothing new: leave the file alone
    }
    FileHeader h{};
    std::memcpy(h.magic, kMagic, sizeof(kMagic));
    h.vendor_id = vendor_id_;
    h.device_id = device_id_;
    h.driver_version = driver_version_;
    std::memcpy(h.uuid, uuid_, VK_UUID_SIZE);
    h.data_size = size;
    h.checksum = checksum;
    std::memcpy(bytes.data(), &h, sizeof(h));

    std::error_code ec;
    fs::create_directories(path_.parent_path(), ec);
    if (ec) {
        return fail(Error::Kind::kIo, path_.parent_path().string() + ": " + ec.message());
    }
    return write_file_atomic(path_, bytes);
}

}  // namespace engine
