# libFuzzer harnesses (VKSHADE_FUZZ=ON, clang only; the `fuzz` preset). Each links the app library,
# instrumented through vkshade_warnings (cmake/Warnings.cmake), and needs no Vulkan device: only the
# parsers run. Seed corpora are in corpus/<harness>/; .ci/run runs each harness for a minute.
foreach(harness fuzz_options fuzz_scene_file fuzz_obj_loader fuzz_png)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE vkshade_app vkshade_warnings)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
