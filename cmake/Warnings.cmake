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
option(VKSHADE_SANITIZE "Build with ASan and UBSan" OFF)
if(VKSHADE_SANITIZE)
  target_compile_options(vkshade_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(vkshade_warnings INTERFACE -fsanitize=address,undefined)
endif()
