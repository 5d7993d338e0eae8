// tests/robustness/test_robustness.cpp — hostile input: truncated, binary, enormous and deeply
// nested files, and the Vulkan errors' messages. Each refusal is one line naming the input; the CLI
// cases also check the exit code (2) and that nothing was written. The fuzzers' findings
// (tests/fuzz/) are pinned here as regression tests, one per finding, named after what went wrong.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "app/cli/options.h"
#include "app/scene_io/obj_loader.h"
#include "app/scene_io/scene_file.h"
#include "engine/core/error.h"
#include "tests/support/child_process.h"
#include "tests/support/test_dir.h"

namespace {

namespace fs = std::filesystem;

engine::MeshParams obj_params() {
    engine::MeshParams p;
    p.kind = engine::MeshKind::kObj;
    p.obj_path = "m.obj";
    return p;
}

/// The error of parsing `text` as an OBJ, or "" if it was accepted.
std::string obj_error(const std::string& text) {
    const auto mesh = app::parse_obj_mesh(text, "m.obj", obj_params());
    return mesh ? "" : mesh.error().message;
}

std::string scene_error(const std::string& text) {
    const auto scene = app::parse_scene_json(text, "s.json", "/nonexistent");
    return scene ? "" : scene.error().message;
}

void expect_one_line_naming(const std::string& message, const std::string& name) {
    EXPECT_TRUE(message.starts_with(name)) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

using vkshade_test::fresh_dir;
using vkshade_test::test_dir;

TEST(HostileObj, ATruncatedFileIsRefusedNamingTheLine) {
    const std::string message = obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1 1");
    expect_one_line_naming(message, "m.obj:5:");
    EXPECT_NE(message.find("3 finite coordinates"), std::string::npos) << message;
}

TEST(HostileObj, BinaryBytesAreRefused) {
    std::string bytes = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    bytes += std::string("v \0\xff\x01 2 3\n", 11);
    expect_one_line_naming(obj_error(bytes), "m.obj:5:");
    expect_one_line_naming(obj_error(std::string("\x7f"
                                                 "ELF\x02\x01\x01\0\0\0",
                                                 10)),
                           "m.obj");
}

TEST(HostileObj, IndicesOutOfRangeAreRefused) {
    expect_one_line_naming(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "m.obj:4:");
    expect_one_line_naming(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"), "m.obj:4:");
    expect_one_line_naming(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n"),
                           "m.obj:4:");
}

TEST(HostileObj, NanAndInfiniteCoordinatesAreRefused) {
    for (const char* bad : {"nan", "inf", "-inf", "1e39", "0x1p200"}) {
        const std::string text = std::string("v 0 0 ") + bad + "\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
        expect_one_line_naming(obj_error(text), "m.obj:1:");
    }
}

// Ear clipping an n-gon costs O(n^2) in tinyobjloader: a single hostile face line must not keep
// the process busy for minutes. Measured: found by reasoning about the fuzzer's slow inputs.
TEST(HostileObj, AFaceWithTooManyCornersIsRefusedBeforeTriangulating) {
    std::string text;
    const int corners = 100000;
    for (int i = 0; i < corners; ++i) {
        text += "v " + std::to_string(i % 7) + " " + std::to_string(i % 5) + " 0\n";
    }
    text += "f";
    for (int i = 1; i <= corners; ++i) {
        text += " " + std::to_string(i);
    }
    const auto start = std::chrono::steady_clock::now();
    const std::string message = obj_error(text + "\n");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    expect_one_line_naming(message, "m.obj:100001:");
    EXPECT_NE(message.find("corners"), std::string::npos) << message;
    EXPECT_LT(seconds, 30.0) << "refusing must not cost the triangulation it avoids";
}

TEST(HostileObj, AnEnormousFileIsRefusedBeforeItIsRead) {
    // A sparse file: its size is 3 GiB, its blocks on disk none, so the test costs nothing.
    const fs::path path = test_dir() / "huge.obj";
    std::ofstream(path).put('v');
    fs::resize_file(path, 3ull << 30);
    engine::MeshParams params = obj_params();
    params.obj_path = path.string();
    const auto start = std::chrono::steady_clock::now();
    const auto mesh = app::load_obj_mesh(params);
    ASSERT_FALSE(mesh.has_value());
    expect_one_line_naming(mesh.error().message, path.string());
    EXPECT_NE(mesh.error().message.find("too large"), std::string::npos) << mesh.error().message;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(HostileObj, ADeviceFileIsRefusedInsteadOfReadForever) {
    engine::MeshParams params = obj_params();
    params.obj_path = "/dev/zero";
    const auto mesh = app::load_obj_mesh(params);
    ASSERT_FALSE(mesh.has_value());
    expect_one_line_naming(mesh.error().message, "/dev/zero");
}

// Fuzzer finding 1 (fuzz_obj_loader, seconds in): an "l" statement with a bad index reaches
// tinyobjloader, whose message ended in a newline, so the error was not one line.
TEST(FuzzFinding, TinyObjLoaderErrorsBecomeOneLine) {
    const std::string message = obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nl side\nf 1 2 3\n");
    expect_one_line_naming(message, "m.obj: ");
    EXPECT_NE(message.find("line 4"), std::string::npos) << message;
}

// Fuzzer finding 2 (fuzz_options, seconds in): "--tut\nval" came back quoted verbatim in
// "unknown option '--tut\nval'", a two-line error.
TEST(FuzzFinding, ControlCharactersInArgumentsAreEscapedInErrors) {
    const std::vector<const char*> args = {"vkshade", "--tut\nva\x98l"};
    const auto options = app::parse_options(2, args.data());
    ASSERT_FALSE(options.has_value());
    // The stray byte 0x98 (not UTF-8) is escaped too (issue 26): raw, a terminal may act on it.
    EXPECT_EQ(options.error().message, "unknown option '--tut\\x0ava\\x98l' (see --help)");
}

// Fuzzer finding 3 (fuzz_obj_loader in the clean-clone CI run, 60 s): tinyobjloader also ends a
// line at a lone "\r", the checks only at "\n", so a face hidden after "\r" in a comment was not
// checked and its index read past the vertex array (ASan: heap-buffer-overflow).
TEST(FuzzFinding, AFaceAfterALoneCarriageReturnIsCheckedLikeAnyLine) {
    const std::string message = obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\n#\rf 1 2 5\n");
    expect_one_line_naming(message, "m.obj:5: ");
    EXPECT_NE(message.find("out of range"), std::string::npos) << message;
    // "\r\n" stays one line break: the line numbers of a Windows file are the editor's.
    expect_one_line_naming(obj_error("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 4\r\n"), "m.obj:4: ");
    EXPECT_EQ(obj_error("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r"), "");
}

// Fuzzer finding 4 (fuzz_scene_file in the clean-clone CI run, 60 s, after the code changed and so
// did the coverage the seeded run follows): a key written with a JSON escape, "sc\nee:ding", came
// back raw in "unknown key 'sc<newline>ee:ding'", a two-line error. (String values were already
// safe: they are shown as JSON, escapes and all.)
TEST(FuzzFinding, AnEscapedNewlineInAJsonKeyOrValueStaysInsideTheErrorLine) {
    const std::string key = scene_error("{\"sc\\nee:ding\":\"gouraud\"}");
    expect_one_line_naming(key, "s.json: ");
    EXPECT_NE(key.find("unknown key 'sc\\x0aee:ding'"), std::string::npos) << key;
    const std::string value = scene_error("{\"shading\":\"gou\\rraud\"}");
    expect_one_line_naming(value, "s.json: ");
    EXPECT_NE(value.find("got string \"gou\\rraud\""), std::string::npos) << value;
}

TEST(HostileJson, DeepNestingIsRefusedWithoutExhaustingTheStack) {
    // 100000 levels would overflow the stack of any recursive walk (dump, destruction, lookup).
    // Kept (light.color) or streamed past unstored (a capture.json's "frames"): refused alike.
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    for (const std::string& text :
         {"{\"light\": {\"color\": " + deep + "}}", "{\"frames\": " + deep + "}"}) {
        const std::string message = scene_error(text);
        expect_one_line_naming(message, "s.json");
        EXPECT_NE(message.find("nested deeper than 32 levels"), std::string::npos) << message;
    }
    const std::string top = scene_error(deep);
    EXPECT_NE(top.find("the top level is an array, not an object"), std::string::npos) << top;
}

TEST(HostileJson, ABinaryFileIsRefusedAsNotJson) {
    const std::string message = scene_error(std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
    expect_one_line_naming(message, "s.json: not valid JSON");
}

TEST(HostileJson, BytesAfterANulAreRefusedLikeBytesAfterASpace) {
    // nlohmann's lexer ends its input at a NUL: unchecked, "{...}\0junk" would read as "{...}".
    using namespace std::string_literals;
    EXPECT_NE(scene_error("{\"width\": 64} junk"), "") << "the reference: after a space";
    const std::string after = scene_error("{\"width\": 64}\0junk"s);
    expect_one_line_naming(after, "s.json: not valid JSON: a NUL byte at line 1, column 14");
    const std::string inside = scene_error("{\n  \"description\": \"a\0b\"\n}"s);
    expect_one_line_naming(inside, "s.json: not valid JSON: a NUL byte at line 2, column 20");
    EXPECT_NE(scene_error("{\"width\": 64}\0"s), "") << "a NUL at the very end too";
}

TEST(HostileJson, HugeNumbersAndLongStringsAreRefusedWithAShortMessage) {
    const std::string message = scene_error("{\"fps\": 1e999}");
    expect_one_line_naming(message, "s.json");
    const std::string long_key = "{\"" + std::string(1 << 20, 'k') + "\": 1}";
    const std::string key_message = scene_error(long_key);
    expect_one_line_naming(key_message, "s.json: unknown key");
    EXPECT_LT(key_message.size(), 300u) << "the message shows a prefix of the key, not 1 MiB";
}

TEST(HostileJson, AnEnormousSceneFileIsRefusedBeforeItIsRead) {
    const fs::path path = test_dir() / "huge.json";
    std::ofstream(path).put('{');
    fs::resize_file(path, 3ull << 30);
    const auto scene = app::read_scene_file(path);
    ASSERT_FALSE(scene.has_value());
    expect_one_line_naming(scene.error().message, path.string());
    EXPECT_NE(scene.error().message.find("too large"), std::string::npos) << scene.error().message;
}

TEST(HostileJson, ADeviceFileIsRefusedInsteadOfReadForever) {
    const auto scene = app::read_scene_file("/dev/zero");
    ASSERT_FALSE(scene.has_value());
    expect_one_line_naming(scene.error().message, "/dev/zero");
}

TEST(HostileCli, TessellationAndSizeBeyondTheLimitsAreRefusedNamingTheFlag) {
    for (const std::vector<const char*>& args :
         {std::vector<const char*>{"vkshade", "--mesh", "sphere", "--sphere-rings", "100000000"},
          std::vector<const char*>{"vkshade", "--size", "100000x100000"},
          std::vector<const char*>{"vkshade", "--frames", "99999999999"}}) {
        const auto options = app::parse_options(static_cast<int>(args.size()), args.data());
        ASSERT_FALSE(options.has_value()) << args[1];
        EXPECT_TRUE(options.error().message.starts_with(args[args.size() - 2]))
            << options.error().message;
    }
}

TEST(VulkanErrors, DeviceLostAndOutOfMemoryNameTheOperation) {
    for (const VkResult result :
         {VK_ERROR_DEVICE_LOST, VK_ERROR_OUT_OF_DEVICE_MEMORY, VK_ERROR_OUT_OF_HOST_MEMORY}) {
        const engine::Error error = engine::vk_fail("vkQueueSubmit", result).error();
        EXPECT_EQ(error.kind, engine::Error::Kind::kVulkan);
        EXPECT_EQ(error.vk_result, result);
        EXPECT_NE(error.message.find("vkQueueSubmit"), std::string::npos) << error.message;
        EXPECT_NE(error.message.find(engine::vk_result_name(result)), std::string::npos)
            << error.message;
    }
}

// The binary as a user runs it: a hostile OBJ is exit code 2, one line, and no output folder.
TEST(HostileCli, ACaptureOfAHostileObjWritesNothingAndExits2) {
    const fs::path dir = test_dir();
    std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n";
    const auto run = vkshade_test::run_child(
        VKSHADE_BINARY,
        {"--frames", "1", "--mesh", (dir / "bad.obj").string(), "--out", fresh_dir("out").string()},
        dir / "log");
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "one line: " << run.err;
    EXPECT_NE(run.err.find("bad.obj:3:"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
