// tests/gpu/test_capture_validation.cpp — a whole headless capture (the binary's code path:
// app::run_capture with its frame slots, re-submitted command buffers, read-backs and encoder
// threads) runs on the validating context without a message. In the gpu_tests_sync_validation
// run the same capture is checked for hazards between commands too; the canary in
// tests/gpu/test_validation_canaries.cpp proves that run has synchronization validation on.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "app/capture/capture.h"
#include "app/cli/options.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_dir.h"

namespace vkshade_test {
namespace {

namespace fs = std::filesystem;

class CaptureValidation : public GpuTest {
  protected:
    void capture(const std::vector<const char*>& args) {
        const fs::path out = fresh_dir("out");
        std::vector<const char*> argv{"vkshade"};
        argv.insert(argv.end(), args.begin(), args.end());
        argv.insert(argv.end(), {"--quiet", "--out", out.c_str()});
        auto options = app::parse_options(static_cast<int>(argv.size()), argv.data());
        ASSERT_TRUE(options.has_value()) << options.error().message;
        // The capture's pipeline cache goes to $XDG_CACHE_HOME: the test's folder, not the user's.
        const fs::path cache = test_dir() / "cache";
        const char* before = std::getenv("XDG_CACHE_HOME");
        const std::string saved = before != nullptr ? before : "";
        ::setenv("XDG_CACHE_HOME", cache.c_str(), 1);
        std::ostringstream log;
        auto done = app::run_capture(*options, context(), log);
        before != nullptr ? ::setenv("XDG_CACHE_HOME", saved.c_str(), 1)
                          : ::unsetenv("XDG_CACHE_HOME");
        ASSERT_TRUE(done.has_value()) << done.error().message;
        EXPECT_TRUE(fs::exists(out / "capture.json"));
        EXPECT_NE(log.str().find("vkshade: "), std::string::npos) << log.str();
    }
};

TEST_F(CaptureValidation, AMovingLightCaptureWithTheLampInViewIsClean) {
    // Frames re-submit their recorded command buffers while the uniforms move the light.
    capture({"--frames", "6", "--size", "96x72", "--move-light", "--light-pos", "0.5,0.5,1"});
}

TEST_F(CaptureValidation, AGouraudSphereCaptureInSrgbIsClean) {
    capture({"--frames", "3", "--size", "64x48", "--shading", "gouraud", "--mesh", "sphere",
             "--srgb", "--format", "ppm"});
}

}  // namespace
}  // namespace vkshade_test
