// tests/fuzz/fuzz_scene_file.cpp — libFuzzer harness for scene JSON (app::parse_scene_json).
//
// Any text must give SceneParams that pass engine::validate, or a one-line error naming the file:
// no crash, no sanitizer report, no exception escaping (nlohmann throws on more than parse
// errors), no hang.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "app/scene_io/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto scene = app::parse_scene_json(text, "fuzz.json", "/nonexistent-fuzz-folder");
    if (scene && !engine::validate(*scene)) {
        __builtin_trap();  // a scene that was accepted must be valid
    }
    if (!scene && (scene.error().message.find('\n') != std::string::npos ||
                   !scene.error().message.starts_with("fuzz.json"))) {
        std::fprintf(stderr, "bad error message: [%s]\n", scene.error().message.c_str());
        __builtin_trap();  // errors are one line and name the file
    }
    return 0;
}
