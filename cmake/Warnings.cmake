# Warnings for vkshade's own targets (not for third-party headers, which are SYSTEM includes).
add_library(vkshade_warnings INTERFACE)
target_compile_options(vkshade_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
if(VKSHADE_WERROR)
  target_compile_options(vkshade_warnings INTERFACE -Werror)
endif()

# Sanitizer build (the `asan` preset): AddressSanitizer + UndefinedBehaviorSanitizer.
# -fno-sanitize-recover makes every UBSan report abort the process, so a test that hits undefined
# behaviour fails instead of printing a line nobody reads. _GLIBCXX_ASSERTIONS bounds-checks
# operator[] on std containers, which ASan cannot see inside a vector's capacity.
option(VKSHADE_SANITIZE "Build with ASan and UBSan" OFF)
if(VKSHADE_SANITIZE)
  target_compile_options(vkshade_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_definitions(vkshade_warnings INTERFACE _GLIBCXX_ASSERTIONS)
  target_link_options(vkshade_warnings INTERFACE -fsanitize=address,undefined)
  # No FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION here: the sanitizer build runs the same suite as
  # the default one, and the PNG chunk checks it would switch off are under test there.
endif()

# Fuzz build (the `fuzz` preset, clang only): coverage instrumentation for libFuzzer plus ASan and
# UBSan on everything vkshade builds; the harnesses in tests/fuzz link -fsanitize=fuzzer.
option(VKSHADE_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang only)" OFF)
if(VKSHADE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VKSHADE_FUZZ needs clang (libFuzzer): configure with --preset fuzz")
  endif()
  target_compile_options(vkshade_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(vkshade_warnings INTERFACE -fsanitize=address,undefined)
  # The conventional switch for checks a fuzzer cannot get past (engine/image/png_read.cpp skips
  # the chunk CRCs, so mutated PNGs reach the decoder).
  target_compile_definitions(vkshade_warnings INTERFACE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()
