// tests/gpu/test_pipeline_cache.cpp — the on-disk pipeline cache: round trip, and bad files
// ignored.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "engine/core/pipeline_cache.h"
#include "engine/rendering/offscreen.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;
using engine::PipelineCache;

fs::path fresh_folder(const std::string& name) {
    const fs::path dir = test_dir("pipeline_cache") / name;
    fs::remove_all(dir);
    return dir;
}

std::vector<char> read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const fs::path& path, const std::vector<char>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Opens a cache in `dir`, builds the default scene's pipeline through it, saves it.
PipelineCache::Load build_and_save(const fs::path& dir) {
    auto cache = PipelineCache::open(GpuTest::context(), dir);
    EXPECT_TRUE(cache.has_value());
    auto r = engine::OffscreenRenderer::create(GpuTest::context(), engine::ColorFormat::kRgba8Unorm,
                                               32, 24, 1, {}, cache->get());
    EXPECT_TRUE(r.has_value());
    engine::SceneParams params;
    params.width = 32;
    params.height = 24;
    EXPECT_TRUE(r->render_rgba8(params).has_value());
    EXPECT_TRUE(cache->save().has_value());
    return cache->load();
}

class PipelineCacheFile : public GpuTest {};

TEST_F(PipelineCacheFile, ASavedCacheIsLoadedByTheNextRun) {
    const fs::path dir = fresh_folder("round_trip");
    EXPECT_EQ(build_and_save(dir), PipelineCache::Load::kNone);
    auto second = PipelineCache::open(context(), dir);
    ASSERT_TRUE(second.has_value());
    EXPECT_EQ(second->load(), PipelineCache::Load::kLoaded) << second->load_message();
    EXPECT_TRUE(fs::exists(second->path()));
    EXPECT_NE(second->path().filename().string().find("pipelines-"), std::string::npos);
    for (const auto& e : fs::directory_iterator(dir)) {
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "no temporary left";
    }
}

struct Damage {
    const char* name;
    void (*apply)(std::vector<char>&);
    const char* reason;
};

class DamagedCacheFile : public GpuTest, public ::testing::WithParamInterface<Damage> {};

TEST_P(DamagedCacheFile, IsIgnoredAndTheRunStillRenders) {
    const fs::path dir = fresh_folder(GetParam().name);
    build_and_save(dir);
    auto probe = PipelineCache::open(context(), dir);
    ASSERT_TRUE(probe.has_value());
    std::vector<char> bytes = read_bytes(probe->path());
    ASSERT_GT(bytes.size(), 56u);
    GetParam().apply(bytes);
    write_bytes(probe->path(), bytes);

    auto cache = PipelineCache::open(context(), dir);
    ASSERT_TRUE(cache.has_value());
    EXPECT_EQ(cache->load(), PipelineCache::Load::kIgnored);
    EXPECT_NE(cache->load_message().find(GetParam().reason), std::string::npos)
        << cache->load_message();
    // The damaged file is never given to the driver, and the next save replaces it.
    EXPECT_EQ(build_and_save(dir), PipelineCache::Load::kIgnored);
    auto repaired = PipelineCache::open(context(), dir);
    EXPECT_EQ(repaired->load(), PipelineCache::Load::kLoaded) << repaired->load_message();
}

INSTANTIATE_TEST_SUITE_P(
    Files, DamagedCacheFile,
    ::testing::Values(
        Damage{"Truncated", [](std::vector<char>& b) { b.resize(20); }, "truncated"},
        Damage{"ForeignMagic", [](std::vector<char>& b) { b[0] = 'X'; }, "not a vkshade"},
        Damage{"OtherDevice", [](std::vector<char>& b) { b[24] = char(b[24] ^ 0x5a); },
               "another device"},
        Damage{"FlippedDataByte", [](std::vector<char>& b) { b.back() = char(b.back() ^ 1); },
               "checksum"},
        Damage{"Extended", [](std::vector<char>& b) { b.push_back('!'); }, "size mismatch"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST_F(PipelineCacheFile, NoFolderMeansAnInMemoryCacheThatSavesNothing) {
    auto cache = PipelineCache::open(context(), std::nullopt);
    ASSERT_TRUE(cache.has_value());
    EXPECT_NE(cache->get(), VK_NULL_HANDLE);
    EXPECT_TRUE(cache->path().empty());
    EXPECT_TRUE(cache->save().has_value());
}

TEST(PipelineCacheFolder, FollowsXdgCacheHomeThenHome) {
    const char* old_xdg = std::getenv("XDG_CACHE_HOME");
    const std::string saved = old_xdg != nullptr ? old_xdg : "";
    const char* old_home = std::getenv("HOME");
    const std::string saved_home = old_home != nullptr ? old_home : "";
    setenv("XDG_CACHE_HOME", "/tmp/xdg-test", 1);
    EXPECT_EQ(PipelineCache::default_folder(), fs::path("/tmp/xdg-test/vkshade"));
    setenv("XDG_CACHE_HOME", "relative/ignored", 1);  // the XDG spec ignores relative paths
    setenv("HOME", "/tmp/home-test", 1);
    EXPECT_EQ(PipelineCache::default_folder(), fs::path("/tmp/home-test/.cache/vkshade"));
    if (old_xdg != nullptr) {
        setenv("XDG_CACHE_HOME", saved.c_str(), 1);
    } else {
        unsetenv("XDG_CACHE_HOME");
    }
    setenv("HOME", saved_home.c_str(), 1);
}

}  // namespace
}  // namespace vkshade_test
