// tests/fuzz/fuzz_options.cpp — libFuzzer harness for the command line (app::parse_options).
//
// The input is split at NUL bytes into arguments after "vkshade", so the fuzzer explores flag
// names, values and their order. parse_options must return Options or a one-line error for any
// argv: no crash, no sanitizer report, no exception escaping, no hang.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/cli/options.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // More arguments than this only repeat what shorter inputs reach, more slowly.
    constexpr size_t kMaxArgs = 64;
    std::vector<std::string> args{"vkshade"};
    std::string current;
    for (size_t i = 0; i < size && args.size() < kMaxArgs; ++i) {
        if (data[i] == 0) {
            args.push_back(current);
            current.clear();
        } else {
            current.push_back(static_cast<char>(data[i]));
        }
    }
    if (!current.empty() && args.size() < kMaxArgs) {
        args.push_back(current);
    }
    std::vector<const char*> argv;
    for (const std::string& a : args) {
        argv.push_back(a.c_str());
    }
    argv.push_back(nullptr);
    const auto options = app::parse_options(static_cast<int>(args.size()), argv.data());
    if (!options && options.error().message.find('\n') != std::string::npos) {
        __builtin_trap();  // every error is one line (app/cli/options.h)
    }
    return 0;
}
