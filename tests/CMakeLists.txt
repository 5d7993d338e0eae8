# GoogleTest suites, run by ctest. GPU tests render on Mesa's lavapipe with validation on.
find_package(GTest REQUIRED)
include(GoogleTest)

# Point the Vulkan loader at lavapipe, so CI (no GPU) and developers' machines test the same driver.
file(GLOB VKSHADE_LVP_ICD_CANDIDATES /usr/share/vulkan/icd.d/lvp_icd*.json)
list(GET VKSHADE_LVP_ICD_CANDIDATES 0 VKSHADE_LVP_ICD)
if(NOT VKSHADE_LVP_ICD)
  message(FATAL_ERROR "lavapipe's ICD file was not found: install mesa-vulkan-drivers")
endif()
set(VKSHADE_GPU_ENV
  "VK_ICD_FILENAMES=${VKSHADE_LVP_ICD}"
  "VK_DRIVER_FILES=${VKSHADE_LVP_ICD}"
  "LP_NUM_THREADS=2")
# gtest_discover_tests (CMake 3.25) flattens PROPERTIES into key-value pairs and drops escaped
# separators, so a list value would set ENVIRONMENT to its first entry and make the rest a bogus
# property. The discovered tests get the one variable that matters, the driver; add_test entries
# (set_tests_properties) take the whole list. LP_NUM_THREADS is lavapipe's default (one thread per
# core) on CI's 2 cores anyway.
set(VKSHADE_GPU_ENV_PROPERTY "VK_ICD_FILENAMES=${VKSHADE_LVP_ICD}")

# VK_LAYER_VKSHADE_fault (tests/fault_layer/): a Vulkan layer that makes a chosen call fail, so the
# robustness tests meet VK_ERROR_DEVICE_LOST and out-of-memory in a real run. It is an implicit
# layer: a test sets XDG_DATA_HOME to VKSHADE_FAULT_LAYER_HOME (where its manifest is) and
# VKSHADE_FAULT_LAYER=1. (Enabled through VK_INSTANCE_LAYERS instead, the loader reports a warning
# to the debug messenger, which the validation counter would count.)
add_library(VkLayer_vkshade_fault MODULE fault_layer/fault_layer.cpp)
target_link_libraries(VkLayer_vkshade_fault PRIVATE Vulkan::Headers vkshade_warnings)
set(VKSHADE_FAULT_LAYER_HOME "${CMAKE_CURRENT_BINARY_DIR}/fault_layer")
set_target_properties(VkLayer_vkshade_fault PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${VKSHADE_FAULT_LAYER_HOME}")
set(VKSHADE_FAULT_LAYER_LIBRARY "${VKSHADE_FAULT_LAYER_HOME}/libVkLayer_vkshade_fault.so")
configure_file(fault_layer/VkLayer_vkshade_fault.json.in
  "${VKSHADE_FAULT_LAYER_HOME}/vulkan/implicit_layer.d/VkLayer_vkshade_fault.json" @ONLY)

# What the tests that run the binary share: starting it as a user's shell does
# (tests/support/child_process.*, over app/common/child_process.*) and reading what it left in
# --out (tests/support/capture_folder.*).
add_library(vkshade_test_support STATIC support/child_process.cpp support/capture_folder.cpp)
target_include_directories(vkshade_test_support PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vkshade_test_support PUBLIC nlohmann_json::nlohmann_json vkshade_common
                                            PRIVATE vkshade_warnings)

add_executable(vkshade_unit_tests
  unit/test_mesh_normals.cpp
  unit/test_mesh_order.cpp
  unit/test_normal_matrix.cpp
  unit/test_reference_renderer.cpp
  unit/test_params.cpp
  unit/test_options.cpp
  unit/test_scene_file.cpp
  unit/test_shard.cpp
  unit/test_stats.cpp
  unit/test_json_text.cpp
  unit/test_lighting_numbers.cpp)
target_link_libraries(vkshade_unit_tests PRIVATE vkshade_app stb_headers GTest::gtest_main
                                                 vkshade_warnings)
gtest_discover_tests(vkshade_unit_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)

add_executable(vkshade_gpu_tests
  support/gpu_fixture.cpp
  gpu/test_render_default.cpp
  gpu/test_reference_match.cpp
  gpu/test_seed_observations.cpp
  gpu/test_leave_out.cpp
  gpu/test_pipeline_cache.cpp
  gpu/test_float_extremes.cpp
  gpu/test_validation_canaries.cpp
  gpu/test_capture_validation.cpp
  gpu/test_transformed_reference.cpp
  gpu/test_lighting_numbers.cpp)
target_link_libraries(vkshade_gpu_tests PRIVATE vkshade_app stb_headers GTest::gtest_main
                                                vkshade_warnings)
target_compile_definitions(vkshade_gpu_tests PRIVATE
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/gpu_test_output")
gtest_discover_tests(vkshade_gpu_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# The executable as a user runs it: exit codes, files written, reproducibility.
add_executable(vkshade_cli_tests cli/test_cli.cpp cli/test_headless_libraries.cpp)
target_link_libraries(vkshade_cli_tests PRIVATE vkshade_test_support vkshade_app stb_headers GTest::gtest_main
                                                vkshade_warnings)
target_compile_definitions(vkshade_cli_tests PRIVATE
  VKSHADE_BINARY="$<TARGET_FILE:vkshade>"
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/cli_test_output")
add_dependencies(vkshade_cli_tests vkshade)
gtest_discover_tests(vkshade_cli_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# Performance features as a user runs them: vkshade bench, --format, --verbose (tests/cli/test_bench.cpp).
add_executable(vkshade_bench_tests cli/test_bench.cpp)
target_link_libraries(vkshade_bench_tests PRIVATE vkshade_test_support vkshade_app stb_headers GTest::gtest_main
                                                  vkshade_warnings)
target_compile_definitions(vkshade_bench_tests PRIVATE
  VKSHADE_BINARY="$<TARGET_FILE:vkshade>"
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/bench_test_output")
add_dependencies(vkshade_bench_tests vkshade)
gtest_discover_tests(vkshade_bench_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# The headless capture's resources and files: no allocation or page faults per frame, flat memory
# over long captures, streamed records, frame names, --format none, exit codes (tests/capture/).
# allocation_counter.cpp replaces operator new/delete for this executable only.
add_executable(vkshade_capture_tests
  capture/allocation_counter.cpp
  capture/test_capture_resources.cpp
  capture/test_capture_files.cpp
  capture/test_capture_video.cpp
  capture/test_frame_encoder.cpp)
target_link_libraries(vkshade_capture_tests PRIVATE vkshade_test_support vkshade_app
                                                    GTest::gtest_main vkshade_warnings)
target_compile_definitions(vkshade_capture_tests PRIVATE
  VKSHADE_BINARY="$<TARGET_FILE:vkshade>"
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/capture_test_output")
add_dependencies(vkshade_capture_tests vkshade)
gtest_discover_tests(vkshade_capture_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# Accuracy: the report's sweep against theory, its files, and the stiff/extreme-case suite.
add_executable(vkshade_accuracy_tests
  support/gpu_fixture.cpp
  accuracy/test_report.cpp
  accuracy/test_extreme_cases.cpp)
target_link_libraries(vkshade_accuracy_tests PRIVATE vkshade_app stb_headers GTest::gtest_main
                                                     nlohmann_json::nlohmann_json vkshade_warnings)
target_compile_definitions(vkshade_accuracy_tests PRIVATE
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/accuracy_test_output")
gtest_discover_tests(vkshade_accuracy_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# Scenes and meshes: OBJ loading, the sample scenes in scenes/ (rendered and replayed through the
# binary), the teapot.
add_executable(vkshade_scene_tests
  support/gpu_fixture.cpp
  scenes/test_obj_loader.cpp
  scenes/test_obj_intent.cpp
  scenes/test_obj_materials.cpp
  scenes/test_sample_scenes.cpp)
target_link_libraries(vkshade_scene_tests PRIVATE vkshade_test_support vkshade_app stb_headers GTest::gtest_main
                                                  nlohmann_json::nlohmann_json vkshade_warnings)
target_compile_definitions(vkshade_scene_tests PRIVATE
  VKSHADE_BINARY="$<TARGET_FILE:vkshade>"
  VKSHADE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/scene_test_output")
add_dependencies(vkshade_scene_tests vkshade)
gtest_discover_tests(vkshade_scene_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# The compare views the viewer shows (split, difference, sRGB), rendered headless (engine/view/).
add_executable(vkshade_view_tests support/gpu_fixture.cpp viewer/test_compare_view.cpp
                                  viewer/test_capture_views.cpp)
target_link_libraries(vkshade_view_tests PRIVATE vkshade_app vkshade_view stb_headers GTest::gtest_main
                                                 vkshade_warnings)
target_compile_definitions(vkshade_view_tests PRIVATE
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/view_test_output")
gtest_discover_tests(vkshade_view_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# `vkshade compare` (tests/compare/): PNG decoding of every format, the shared metric and its pass
# rule, the heat map's legend, and the command against CPU-reference renderings.
find_package(ZLIB REQUIRED)
add_executable(vkshade_compare_tests
  support/png_writer.cpp
  compare/test_png_read.cpp
  compare/test_compare_metric.cpp
  compare/test_compare_options.cpp
  compare/test_compare_cli.cpp
  compare/test_compare_input.cpp)
target_link_libraries(vkshade_compare_tests PRIVATE vkshade_test_support vkshade_app ZLIB::ZLIB
                                                    GTest::gtest_main vkshade_warnings)
target_compile_definitions(vkshade_compare_tests PRIVATE
  VKSHADE_BINARY="$<TARGET_FILE:vkshade>"
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/compare_test_output"
  VKSHADE_FAULT_LAYER_HOME="${VKSHADE_FAULT_LAYER_HOME}")
add_dependencies(vkshade_compare_tests vkshade VkLayer_vkshade_fault)
gtest_discover_tests(vkshade_compare_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# The desktop viewer in a real window under Xvfb, driven with xdotool (tests/viewer/test_viewer.cpp).
add_executable(vkshade_viewer_tests viewer/test_viewer.cpp viewer/test_viewer_controls.cpp
                                    viewer/test_viewer_faults.cpp)
target_include_directories(vkshade_viewer_tests PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(vkshade_viewer_tests PRIVATE nlohmann_json::nlohmann_json stb_headers
                                                   GTest::gtest_main vkshade_warnings)
target_compile_definitions(vkshade_viewer_tests PRIVATE
  VKSHADE_BINARY="$<TARGET_FILE:vkshade>"
  VKSHADE_JWMRC="${CMAKE_CURRENT_SOURCE_DIR}/viewer/jwmrc"
  VKSHADE_FAULT_LAYER_HOME="${VKSHADE_FAULT_LAYER_HOME}"
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/viewer_test_output")
add_dependencies(vkshade_viewer_tests vkshade vkshade_viewer VkLayer_vkshade_fault)
gtest_discover_tests(vkshade_viewer_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 120)

# Robustness (issue 7): hostile input, Ctrl-C / SIGTERM, --resume and a full disk, through the
# library and the binary (tests/robustness/test_robustness.cpp, tests/robustness/test_signals.cpp).
add_executable(vkshade_robustness_tests
  robustness/test_robustness.cpp
  robustness/test_signals.cpp
  robustness/test_stop_phases.cpp
  robustness/test_vulkan_faults.cpp)
target_link_libraries(vkshade_robustness_tests PRIVATE vkshade_test_support vkshade_app GTest::gtest_main
                                                       nlohmann_json::nlohmann_json vkshade_warnings)
target_compile_definitions(vkshade_robustness_tests PRIVATE
  VKSHADE_BINARY="$<TARGET_FILE:vkshade>"
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/robustness_test_output"
  VKSHADE_FAULT_LAYER_HOME="${VKSHADE_FAULT_LAYER_HOME}")
add_dependencies(vkshade_robustness_tests vkshade VkLayer_vkshade_fault)
gtest_discover_tests(vkshade_robustness_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# Scale-out (issue 15, tests/scale_out/): --shard and vkshade merge through the binary: shards equal
# a single run byte for byte, a failed shard is rerun with --resume, and every kind of bad input to
# merge is one line, exit 2, nothing written; `vkshade report --shard/--merge` equals one report.
# (The real schedulers are the "scheduler" tests below.)
add_executable(vkshade_scale_out_tests
  scale_out/test_shards.cpp
  scale_out/test_merge_input.cpp
  scale_out/test_report_shards.cpp)
target_link_libraries(vkshade_scale_out_tests PRIVATE vkshade_test_support GTest::gtest_main
                                                      nlohmann_json::nlohmann_json vkshade_warnings)
target_compile_definitions(vkshade_scale_out_tests PRIVATE
  VKSHADE_BINARY="$<TARGET_FILE:vkshade>"
  VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/scale_out_test_output"
  VKSHADE_FAULT_LAYER_HOME="${VKSHADE_FAULT_LAYER_HOME}")
add_dependencies(vkshade_scale_out_tests vkshade VkLayer_vkshade_fault)
gtest_discover_tests(vkshade_scale_out_tests DISCOVERY_MODE PRE_TEST
  PROPERTIES ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}" TIMEOUT 300)

# The real schedulers (issue 15), label "scheduler" (ctest -L scheduler): GNU parallel runs 4 shards
# into one shared folder (tests/scale_out/gnu_parallel_test.sh); a real single-node Slurm, whose
# munged, slurmctld and slurmd tests/scale_out/slurm_test.sh starts with a throw-away slurm.conf
# and stops after, runs `sbatch --wait --array=0-3` of the README's sbatch script. Each merged
# capture must equal a single run byte for byte. About 1 s and 12 s on the 2-core machine. The
# Slurm test needs root (CI runs as root) and fails, never skips, when a daemon does not come up.
set(VKSHADE_SCHEDULER_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/scheduler_test_output")
add_test(NAME scheduler_gnu_parallel
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scale_out/gnu_parallel_test.sh"
          "$<TARGET_FILE:vkshade>" "${VKSHADE_SCHEDULER_OUTPUT}/gnu_parallel")
add_test(NAME scheduler_slurm
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scale_out/slurm_test.sh"
          "$<TARGET_FILE:vkshade>" "${VKSHADE_SCHEDULER_OUTPUT}/slurm")
set_tests_properties(scheduler_gnu_parallel scheduler_slurm PROPERTIES
  LABELS scheduler ENVIRONMENT "${VKSHADE_GPU_ENV}" TIMEOUT 180)

# The GPU tests once more with the validation layer's synchronization validation on: a hazard
# between commands (a missing barrier) is a message, and any message fails the test. They include
# whole headless captures (gpu/test_capture_validation.cpp) and a canary with a deliberate hazard
# that must be reported in this run (gpu/test_validation_canaries.cpp). Under the asan
# preset this entry does not check leaks: with synchronization validation the layer (which the
# loader dlcloses, so LeakSanitizer cannot name it) keeps ~750 KB at exit; the same tests' leak
# check is the plain entries'.
add_test(NAME gpu_tests_sync_validation COMMAND vkshade_gpu_tests)
set_tests_properties(gpu_tests_sync_validation PROPERTIES
  ENVIRONMENT "${VKSHADE_GPU_ENV};VKSHADE_SYNC_VALIDATION=1;ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0"
  TIMEOUT 600)

# The viewer and its compare views once more with synchronization validation: single view, split,
# difference, resizes and the panel's cache (VKSHADE_SYNC_VALIDATION=1 reaches the viewer's
# context through app/viewer/viewer_main.cpp under --validation, and the view tests' through the
# GPU fixture). Any message fails the test, as in the plain entries.
add_test(NAME viewer_tests_sync_validation COMMAND vkshade_viewer_tests
  "--gtest_filter=ViewerSession.KeysSwitch*:ViewerSession.CompareViews*:ViewerSession.SliderLightResize*:ViewerSession.ThePanelResizes*:ViewerSession.TheMeshList*:ViewerSession.ValidationIsOn*")
set_tests_properties(viewer_tests_sync_validation PROPERTIES
  ENVIRONMENT "${VKSHADE_GPU_ENV};VKSHADE_SYNC_VALIDATION=1;ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0"
  TIMEOUT 600)
add_test(NAME view_tests_sync_validation COMMAND vkshade_view_tests)
set_tests_properties(view_tests_sync_validation PROPERTIES
  ENVIRONMENT "${VKSHADE_GPU_ENV};VKSHADE_SYNC_VALIDATION=1;ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0"
  TIMEOUT 600)

# Compile-time promises (issue 13.7): a VkResult returned through a function pointer cannot be
# dropped (engine::VkFunction), and no Vulkan function pointer in engine/ or app/ bypasses it.
get_target_property(VKSHADE_VULKAN_INCLUDES Vulkan::Headers INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME compile_check_vk_function_result_is_nodiscard
  COMMAND ${CMAKE_COMMAND} "-DCXX=${CMAKE_CXX_COMPILER}"
          "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/dropped_vk_function_result.cpp"
          "-DINCLUDES=${PROJECT_SOURCE_DIR};${VKSHADE_VULKAN_INCLUDES}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/nodiscard_check.cmake")
add_test(NAME compile_check_no_raw_vulkan_function_pointers
  COMMAND ${CMAKE_COMMAND} "-DROOT=${PROJECT_SOURCE_DIR}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/no_raw_function_pointers.cmake")
