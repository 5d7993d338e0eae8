# libFuzzer harnesses (VKSHADE_FUZZ=ON, clang only; the `fuzz` preset). The libraries are
# instrumented through vkshade_warnings (cmake/Warnings.cmake); no harness needs a Vulkan device: only the
# parsers run. Seed corpora are in corpus/<harness>/; .ci/run runs each harness for a minute.
# Each harness links only the library of the parser it runs, so the fuzz build compiles that
# and what it needs, not the whole application.
set(fuzz_options_library vkshade_cli)
set(fuzz_scene_file_library vkshade_scene_io)
set(fuzz_obj_loader_library vkshade_scene_io)
set(fuzz_png_library vkshade_image)
foreach(harness fuzz_options fuzz_scene_file fuzz_obj_loader fuzz_png)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE ${${harness}_library} vkshade_warnings)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
