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

# The tests' own code builds with VKSHADE_TEST_CODE_FLAGS (the presets: -O1 -g1, under the
# sanitizers -O0 -g1): it is more than half of the build's compile time, most of it gtest's
# assertion macros, which gain nothing from -O2 or full debug info; -g1 keeps the file and line of
# each frame in a failure's or a sanitizer's stack trace. The code under test keeps the build
# type's flags. docs/bench.md "Build time" has the numbers.
separate_arguments(VKSHADE_TEST_CODE_OPTIONS UNIX_COMMAND "${VKSHADE_TEST_CODE_FLAGS}")

# What the tests that run the binary share: starting it as a user's shell does
# (tests/support/child_process.*, over app/common/child_process.*) and reading what it left in
# --out (tests/support/capture_folder.*).
add_library(vkshade_test_support STATIC support/child_process.cpp support/capture_folder.cpp)
target_include_directories(vkshade_test_support PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vkshade_test_support PUBLIC nlohmann_json::nlohmann_json vkshade_common
                                            PRIVATE vkshade_warnings)
target_compile_options(vkshade_test_support PRIVATE ${VKSHADE_TEST_CODE_OPTIONS})

# One test executable: its SOURCES, the LIBS it links besides GoogleTest's main, its ctest
# TIMEOUT, and its compile definitions: with BINARY the vkshade executable's path (VKSHADE_BINARY;
# built first), the DEFINES given, with OUTPUT its folder in the build tree
# (VKSHADE_TEST_OUTPUT_DIR), with FAULT_LAYER the fault layer's home (VKSHADE_FAULT_LAYER_HOME;
# built first). Its tests run on lavapipe (VKSHADE_GPU_ENV_PROPERTY) unless NO_GPU. They get the
# ctest LABEL given (unit, gpu, cli or viewer; `ctest -L gpu`), except the tests named in SLOW,
# which get the label "slow" instead: the `fast` test preset leaves out viewer, scheduler and slow.
# libvkshade_full_disk.so (tests/full_disk/): an LD_PRELOAD library that makes one folder a full
# disk (ENOSPC after a given number of bytes), for the full-disk tests; it needs no root or mount.
add_library(vkshade_full_disk MODULE full_disk/full_disk.cpp)
target_link_libraries(vkshade_full_disk PRIVATE vkshade_warnings)
set(VKSHADE_FULL_DISK_LIBRARY "$<TARGET_FILE:vkshade_full_disk>")

function(vkshade_test_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 T "BINARY;FAULT_LAYER;NO_GPU" "OUTPUT;TIMEOUT;LABEL"
                        "SOURCES;LIBS;DEFINES;SLOW")
  if(NOT T_LABEL)
    message(FATAL_ERROR "vkshade_test_executable(${name}): LABEL is required")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main vkshade_warnings)
  target_compile_options(${name} PRIVATE ${VKSHADE_TEST_CODE_OPTIONS})
  set(defines)
  if(T_BINARY)
    list(APPEND defines VKSHADE_BINARY="$<TARGET_FILE:vkshade>")
    add_dependencies(${name} vkshade)
  endif()
  list(APPEND defines ${T_DEFINES})
  if(T_OUTPUT)
    list(APPEND defines VKSHADE_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/${T_OUTPUT}")
  endif()
  if(T_FAULT_LAYER)
    list(APPEND defines VKSHADE_FAULT_LAYER_HOME="${VKSHADE_FAULT_LAYER_HOME}")
    add_dependencies(${name} VkLayer_vkshade_fault)
  endif()
  if(defines)
    target_compile_definitions(${name} PRIVATE ${defines})
  endif()
  set(properties TIMEOUT ${T_TIMEOUT})
  if(NOT T_NO_GPU)
    list(APPEND properties ENVIRONMENT "${VKSHADE_GPU_ENV_PROPERTY}")
  endif()
  # Discovered in two calls, so that each test gets one label: gtest's filter picks the slow ones.
  list(JOIN T_SLOW ":" slow_filter)
  if(slow_filter)
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_FILTER "${slow_filter}"
      PROPERTIES LABELS slow ${properties})
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST TEST_FILTER "-${slow_filter}"
      PROPERTIES LABELS ${T_LABEL} ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ${T_LABEL} ${properties})
  endif()
endfunction()

vkshade_test_executable(vkshade_unit_tests NO_GPU TIMEOUT 120
  LABEL unit
  SOURCES
    unit/test_mesh_generators.cpp
    unit/test_mesh_normals.cpp
    unit/test_mesh_order.cpp
    unit/test_normal_matrix.cpp
    unit/test_reference_renderer.cpp
    unit/test_params.cpp
    unit/test_param_table.cpp
    unit/test_options.cpp
    unit/test_scene_file.cpp
    unit/test_shard.cpp
    unit/test_stats.cpp
    unit/test_json_text.cpp
    unit/test_lighting_numbers.cpp
    unit/test_terms.cpp
    unit/test_flag_docs.cpp
    unit/test_input_refusals.cpp
    unit/test_sha256.cpp
    unit/test_view_framing.cpp
    unit/test_overlay_lines.cpp
    unit/test_reflection_models.cpp
    unit/test_frame_key.cpp
    unit/test_command_edge.cpp
    unit/test_panel_changes.cpp
    ${PROJECT_SOURCE_DIR}/app/viewer/view_framing.cpp
    ${PROJECT_SOURCE_DIR}/app/viewer/term_formulas.cpp
    ${PROJECT_SOURCE_DIR}/app/viewer/panel_changes.cpp
  LIBS vkshade_app stb_headers imgui_lib)

vkshade_test_executable(vkshade_gpu_tests OUTPUT gpu_test_output TIMEOUT 300
  LABEL gpu
  SLOW FloatExtremes.EveryParameterAtItsLargestAndSmallestAcceptedValueRendersFinite
  SOURCES
    support/gpu_fixture.cpp
    gpu/test_render_default.cpp
    gpu/test_reference_match.cpp
    gpu/test_seed_observations.cpp
    gpu/test_leave_out.cpp
    gpu/test_shortcuts.cpp
    gpu/test_pipeline_cache.cpp
    gpu/test_float_extremes.cpp
    gpu/test_validation_canaries.cpp
    gpu/test_capture_validation.cpp
    gpu/test_transformed_reference.cpp
    gpu/test_two_sided_reference.cpp
    gpu/test_lighting_numbers.cpp
    gpu/test_mistakes.cpp
    gpu/test_overlays.cpp
    gpu/test_shading_axes.cpp
    gpu/test_terms_reference.cpp
    gpu/test_frame_slot.cpp
  LIBS vkshade_app stb_headers
  DEFINES VKSHADE_BEFORE_MISTAKES="${CMAKE_CURRENT_SOURCE_DIR}/gpu/before_mistakes")

# Whether --version has a git revision to show (a checkout) or not (a release tarball).
if(EXISTS "${PROJECT_SOURCE_DIR}/.git")
  set(VKSHADE_SOURCE_IS_CHECKOUT 1)
else()
  set(VKSHADE_SOURCE_IS_CHECKOUT 0)
endif()
# The executable as a user runs it: exit codes, files written, reproducibility.
vkshade_test_executable(vkshade_cli_tests BINARY OUTPUT cli_test_output TIMEOUT 300
  LABEL cli
  SOURCES cli/test_cli.cpp cli/test_headless_libraries.cpp cli/test_unix_conventions.cpp
          cli/test_overlays_cli.cpp cli/test_shortcuts_cli.cpp
  LIBS vkshade_test_support vkshade_app stb_headers
  DEFINES VKSHADE_PROJECT_VERSION="${PROJECT_VERSION}" VKSHADE_SOURCE_IS_CHECKOUT=${VKSHADE_SOURCE_IS_CHECKOUT})

# Performance features as a user runs them: vkshade bench, --format, --verbose (tests/cli/test_bench.cpp).
vkshade_test_executable(vkshade_bench_tests BINARY OUTPUT bench_test_output TIMEOUT 300
  LABEL cli
  SLOW Bench.QuickRunWritesEveryModeSizeMeshFloorAndFit
  SOURCES cli/test_bench.cpp
  LIBS vkshade_test_support vkshade_app stb_headers)

# The headless capture's resources and files: no allocation or page faults per frame, flat memory
# over long captures, streamed records, frame names, --format none, exit codes (tests/capture/).
# allocation_counter.cpp replaces operator new/delete for this executable only.
vkshade_test_executable(vkshade_capture_tests BINARY OUTPUT capture_test_output TIMEOUT 300
  LABEL cli
  SLOW FrameNames.PastFrame9999KeepSortingInFrameOrder
       CaptureVideo.AFfmpegThatNeverReadsEndsTheCaptureWithinItsBound
       LongCapture.StreamsItsRecordsAndKeepsMemoryFlat
       SteadyCapture.AllocatesNothingAndFaultsFewPagesPerFrameOver200Frames
  SOURCES
    capture/allocation_counter.cpp
    capture/test_capture_resources.cpp
    capture/test_capture_files.cpp
    capture/test_capture_video.cpp
    capture/test_frame_encoder.cpp
  LIBS vkshade_test_support vkshade_app)

# Accuracy: the report's sweep against theory, its files, and the stiff/extreme-case suite.
vkshade_test_executable(vkshade_accuracy_tests OUTPUT accuracy_test_output TIMEOUT 300
  LABEL gpu
  SOURCES support/gpu_fixture.cpp accuracy/test_report.cpp accuracy/test_extreme_cases.cpp
  LIBS vkshade_app stb_headers nlohmann_json::nlohmann_json)

# Scenes and meshes: OBJ loading, the sample scenes in scenes/ (rendered and replayed through the
# binary), the teapot.
vkshade_test_executable(vkshade_scene_tests BINARY OUTPUT scene_test_output TIMEOUT 300
  LABEL cli
  SLOW GpuTest.AMillionTriangleObjLoadsAndRenders
       BigMeshes.AGeneratedMeshOfMillionsOfTrianglesIsAnnouncedInOneLine
  SOURCES
    support/gpu_fixture.cpp
    scenes/test_obj_loader.cpp
    scenes/test_obj_intent.cpp
    scenes/test_obj_materials.cpp
    scenes/test_sample_scenes.cpp
  LIBS vkshade_test_support vkshade_app stb_headers nlohmann_json::nlohmann_json
  DEFINES VKSHADE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

# The compare views the viewer shows (split, difference, pair, sRGB), rendered headless
# (engine/view/).
vkshade_test_executable(vkshade_view_tests OUTPUT view_test_output TIMEOUT 300
  LABEL gpu
  SOURCES support/gpu_fixture.cpp viewer/test_compare_view.cpp viewer/test_capture_views.cpp
          viewer/test_pair_view.cpp viewer/test_mistake_view.cpp
          viewer/test_terms_view.cpp
  LIBS vkshade_app vkshade_view stb_headers)

# `vkshade probe X,Y` (tests/probe/): the lighting model explained at a point and the reference
# at one pixel (unit), the GPU's fragment inputs read back against the reference (gpu), and the
# command against a capture's pixels (cli).
vkshade_test_executable(vkshade_probe_unit_tests NO_GPU TIMEOUT 120
  LABEL unit
  SOURCES probe/test_probe_reference.cpp
  LIBS vkshade_app)
vkshade_test_executable(vkshade_probe_gpu_tests OUTPUT probe_test_output TIMEOUT 300
  LABEL gpu
  SOURCES support/gpu_fixture.cpp probe/test_probe_gpu.cpp
  LIBS vkshade_app stb_headers)
vkshade_test_executable(vkshade_probe_cli_tests BINARY OUTPUT probe_test_output TIMEOUT 300
  LABEL cli
  SOURCES probe/test_probe_cli.cpp
  LIBS vkshade_test_support vkshade_app)

# `vkshade compare` (tests/compare/): PNG decoding of every format, the shared metric and its pass
# rule, the heat map's legend, and the command against CPU-reference renderings.
find_package(ZLIB REQUIRED)
vkshade_test_executable(vkshade_compare_tests BINARY FAULT_LAYER OUTPUT compare_test_output
                        TIMEOUT 300
  LABEL cli
  SLOW CompareDiagnose.EachSlipIsNamedForTheImageItMakes
       CompareRuleWrong.ParameterSlipsAreMismatches
       CompareRuleCorrect.TheCpuReferenceOfManyScenesAndSizesMatches
  SOURCES
    support/png_writer.cpp
    compare/test_png_read.cpp
    compare/test_compare_metric.cpp
    compare/test_compare_options.cpp
    compare/test_compare_cli.cpp
    compare/test_compare_input.cpp
    compare/test_compare_rule.cpp
    compare/test_compare_diagnose.cpp
    compare/test_compare_axes.cpp
  LIBS vkshade_test_support vkshade_app ZLIB::ZLIB
  DEFINES VKSHADE_PEER_IMAGES="${CMAKE_CURRENT_SOURCE_DIR}/compare/peer")

# The desktop viewer in a real window under Xvfb, driven with xdotool (tests/viewer/test_viewer.cpp).
vkshade_test_executable(vkshade_viewer_tests BINARY FAULT_LAYER OUTPUT viewer_test_output
                        TIMEOUT 120
  LABEL viewer
  SOURCES viewer/test_viewer.cpp viewer/test_viewer_controls.cpp viewer/test_viewer_faults.cpp
          viewer/test_viewer_present.cpp viewer/test_viewer_edges.cpp viewer/test_viewer_help.cpp
          viewer/test_viewer_probe.cpp
          viewer/test_viewer_overlays.cpp
          viewer/test_viewer_terms.cpp
          ${PROJECT_SOURCE_DIR}/app/viewer/key_table.cpp
  LIBS nlohmann_json::nlohmann_json stb_headers
  DEFINES VKSHADE_JWMRC="${CMAKE_CURRENT_SOURCE_DIR}/viewer/jwmrc"
          VKSHADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(vkshade_viewer_tests PRIVATE "${PROJECT_SOURCE_DIR}")
add_dependencies(vkshade_viewer_tests vkshade_viewer)

# Robustness (issue 7): hostile input, Ctrl-C / SIGTERM, --resume and a full disk, through the
# library and the binary (tests/robustness/test_robustness.cpp, tests/robustness/test_signals.cpp).
vkshade_test_executable(vkshade_robustness_tests BINARY FAULT_LAYER OUTPUT robustness_test_output
                        TIMEOUT 300
  LABEL cli
  SLOW StopPhases.SigintWhileParsingAModelStopsWithinASecond
  DEFINES VKSHADE_FULL_DISK_LIBRARY="${VKSHADE_FULL_DISK_LIBRARY}"
  SOURCES
    robustness/test_full_disk.cpp
    robustness/test_memory_limits.cpp
    robustness/test_robustness.cpp
    robustness/test_signals.cpp
    robustness/test_stop_phases.cpp
    robustness/test_vulkan_faults.cpp
  LIBS vkshade_test_support vkshade_app nlohmann_json::nlohmann_json)
add_dependencies(vkshade_robustness_tests vkshade_full_disk)

# Scale-out (issue 15, tests/scale_out/): --shard and vkshade merge through the binary: shards equal
# a single run byte for byte, a failed shard is rerun with --resume, and every kind of bad input to
# merge is one line, exit 2, nothing written; `vkshade report --shard/--merge` equals one report.
# (The real schedulers are the "scheduler" tests below.)
vkshade_test_executable(vkshade_scale_out_tests BINARY FAULT_LAYER OUTPUT scale_out_test_output
                        TIMEOUT 300
  LABEL cli
  SLOW ReportShards.MergeToTheSingleRunsReportAndRefuseBadShards
       CrashResume.*
  SOURCES
    scale_out/test_shards.cpp
    scale_out/test_merge_input.cpp
    scale_out/test_hostile_folders.cpp
    scale_out/test_crash_resume.cpp
    scale_out/test_one_capture.cpp
    scale_out/test_run_record.cpp
    scale_out/test_report_shards.cpp
    scale_out/test_content_identity.cpp
    scale_out/test_merge_move.cpp
  LIBS vkshade_test_support nlohmann_json::nlohmann_json)

# The real schedulers (issue 15), label "scheduler" (ctest -L scheduler): GNU parallel runs 4 shards
# into one shared folder (tests/scale_out/gnu_parallel_test.sh); a real single-node Slurm, whose
# munged, slurmctld and slurmd tests/scale_out/slurm_test.sh starts with a throw-away slurm.conf
# and stops after, runs `sbatch --wait --array=0-3` of the README's sbatch script. Each merged
# capture must equal a single run byte for byte; in each, one task (shard 1) is SIGKILLed mid-way
# (tests/scale_out/killed_task.sh: the fault layer slows that task's device) and rerun the documented
# way. About 2 s and 15 s on the 2-core machine. The
# Slurm test needs root (CI runs as root) and fails, never skips, when a daemon does not come up.
set(VKSHADE_SCHEDULER_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/scheduler_test_output")
add_test(NAME scheduler_gnu_parallel
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scale_out/gnu_parallel_test.sh"
          "$<TARGET_FILE:vkshade>" "${VKSHADE_SCHEDULER_OUTPUT}/gnu_parallel"
          "${VKSHADE_FAULT_LAYER_HOME}")
add_test(NAME scheduler_slurm
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scale_out/slurm_test.sh"
          "$<TARGET_FILE:vkshade>" "${VKSHADE_SCHEDULER_OUTPUT}/slurm"
          "${VKSHADE_FAULT_LAYER_HOME}")
set_tests_properties(scheduler_gnu_parallel scheduler_slurm PROPERTIES
  LABELS scheduler ENVIRONMENT "${VKSHADE_GPU_ENV}" TIMEOUT 180)

# Kubernetes (issue 25): deploy/k8s/*.yaml parsed and checked against what docs/scale-out.md
# promises (RWX volume, Indexed Job of N completions for --shard auto/N, podFailurePolicy FailJob
# on exit code 2, resources, a merge Job), and the shard pod's command run with the binary
# (tests/scale_out/k8s_manifests_test.py). There is no cluster or container runtime here.
add_test(NAME deploy_k8s_manifests
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/scale_out/k8s_manifests_test.py"
          "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:vkshade>"
          "${CMAKE_CURRENT_BINARY_DIR}/k8s_test_output")
set_tests_properties(deploy_k8s_manifests PROPERTIES
  LABELS cli ENVIRONMENT "${VKSHADE_GPU_ENV}" TIMEOUT 300)

# The GPU tests once more with the validation layer's synchronization validation on: a hazard
# between commands (a missing barrier) is a message, and any message fails the test. They include
# whole headless captures (gpu/test_capture_validation.cpp) and a canary with a deliberate hazard
# that must be reported in this run (gpu/test_validation_canaries.cpp). Under the asan
# preset this entry does not check leaks: with synchronization validation the layer (which the
# loader dlcloses, so LeakSanitizer cannot name it) keeps ~750 KB at exit; the same tests' leak
# check is the plain entries'.
add_test(NAME gpu_tests_sync_validation COMMAND vkshade_gpu_tests)
set_tests_properties(gpu_tests_sync_validation PROPERTIES
  LABELS "gpu;slow"
  ENVIRONMENT "${VKSHADE_GPU_ENV};VKSHADE_SYNC_VALIDATION=1;ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0"
  TIMEOUT 600)

# The viewer and its compare views once more with synchronization validation: single view, split,
# difference, resizes and the panel's cache (VKSHADE_SYNC_VALIDATION=1 reaches the viewer's
# context through app/viewer/viewer_main.cpp under --validation, and the view tests' through the
# GPU fixture). Any message fails the test, as in the plain entries.
add_test(NAME viewer_tests_sync_validation COMMAND vkshade_viewer_tests
  "--gtest_filter=ViewerSession.KeysSwitch*:ViewerSession.CompareViews*:ViewerSession.SliderLightResize*:ViewerSession.ThePanelResizes*:ViewerSession.TheMeshList*:ViewerSession.ValidationIsOn*:PresentPaths.BothPaths*")
set_tests_properties(viewer_tests_sync_validation PROPERTIES
  LABELS "viewer;slow"
  ENVIRONMENT "${VKSHADE_GPU_ENV};VKSHADE_SYNC_VALIDATION=1;ASAN_OPTIONS=detect_leaks=0:verify_asan_link_order=0"
  TIMEOUT 600)
add_test(NAME view_tests_sync_validation COMMAND vkshade_view_tests)
set_tests_properties(view_tests_sync_validation PROPERTIES
  LABELS "gpu;slow"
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
set_tests_properties(compile_check_vk_function_result_is_nodiscard
                     compile_check_no_raw_vulkan_function_pointers PROPERTIES LABELS unit)

# The report's figures from a made-up report.json (issue 26 item 7): monotone times after the
# median of the shininess runs, each mode's end labelled once without overlaps, and the heat
# maps' colour-bar label inside the figure. /usr/bin/python3, as vkshade report runs the script.
add_test(NAME report_plots_figures
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/accuracy/test_report_plots.py"
          "${PROJECT_SOURCE_DIR}/app/report/report_plots.py")
set_tests_properties(report_plots_figures PROPERTIES LABELS unit ENVIRONMENT "MPLBACKEND=Agg")

# Install and package (issue 26, tests/install/): `cmake --install` into a scratch prefix, and
# `cpack -G DEB` unpacked with `dpkg -x` into a scratch root; each runs the installed vkshade (a
# capture of a sample scene by name; the viewer from lib/vkshade/ under Xvfb), reads the man page
# and calls the bash completion. They install what the build made, so the setup test only checks
# that it is there (a clear failure before a build, not a rebuild).
set(VKSHADE_INSTALL_OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/install_test_output")
add_test(NAME install_parts_built
  COMMAND ${CMAKE_COMMAND} -E md5sum "$<TARGET_FILE:vkshade>" "$<TARGET_FILE:vkshade_viewer>"
          "${PROJECT_BINARY_DIR}/generated/vkshade.1"
          "${PROJECT_BINARY_DIR}/generated/vkshade.bash-completion")
set_tests_properties(install_parts_built PROPERTIES FIXTURES_SETUP vkshade_install_parts)
add_test(NAME install_into_a_prefix
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh" "${PROJECT_BINARY_DIR}"
          "${VKSHADE_INSTALL_OUTPUT}/prefix_test" "${PROJECT_SOURCE_DIR}")
add_test(NAME install_debian_package
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh" "${PROJECT_BINARY_DIR}"
          "${VKSHADE_INSTALL_OUTPUT}/deb_test")
set_tests_properties(install_into_a_prefix install_debian_package PROPERTIES
  FIXTURES_REQUIRED vkshade_install_parts ENVIRONMENT "${VKSHADE_GPU_ENV}" TIMEOUT 120)

# --version from a tree without .git (a release tarball): no revision, and the header is only
# rewritten when its text changes (tests/install/git_revision_test.cmake).
add_test(NAME git_revision_without_a_checkout
  COMMAND ${CMAKE_COMMAND} "-DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake"
          "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DOUT_DIR=${VKSHADE_INSTALL_OUTPUT}/git_revision"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/install/git_revision_test.cmake")
# The prefix test starts the installed viewer under Xvfb; the package test takes 5-11 s.
set_tests_properties(install_parts_built git_revision_without_a_checkout PROPERTIES LABELS unit)
set_tests_properties(install_into_a_prefix PROPERTIES LABELS viewer)
set_tests_properties(install_debian_package PROPERTIES LABELS "cli;slow")

# The docs cannot go stale (issue 26): every command of every ```sh block in README.md and
# docs/*.md runs in a scratch folder per page, with the build installed into a prefix whose bin/
# is first on PATH; viewer commands under xvfb-run with --quit-after; the quick start checked
# against .ci/run; links and anchors resolved (tests/docs/docs_commands_test.py says what runs how).
add_test(NAME docs_commands
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_commands_test.py"
          "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/docs_test_output")
set_tests_properties(docs_commands PROPERTIES FIXTURES_REQUIRED vkshade_install_parts
  LABELS slow ENVIRONMENT "${VKSHADE_GPU_ENV}" TIMEOUT 600)
# The checker itself, on a small stale source tree: each kind of staleness fails, naming the file
# and line (tests/docs/docs_commands_fail_test.sh).
add_test(NAME docs_commands_reports_stale_docs
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_commands_fail_test.sh" "${PROJECT_BINARY_DIR}"
          "${CMAKE_CURRENT_BINARY_DIR}/docs_stale_test_output")
set_tests_properties(docs_commands_reports_stale_docs PROPERTIES
  FIXTURES_REQUIRED vkshade_install_parts LABELS cli ENVIRONMENT "${VKSHADE_GPU_ENV}" TIMEOUT 120)

# `vkshade figures` (tests/figures/): every lecture figure, the sheet and figures.json from one run
# on lavapipe with validation on; panels equal plain captures of their scene files; ambient alone
# against the CPU reference; bad --out / --size refused.
vkshade_test_executable(vkshade_figures_tests BINARY OUTPUT figures_test_output TIMEOUT 300
  LABEL cli
  SOURCES figures/test_figures.cpp
  LIBS vkshade_test_support vkshade_app
  DEFINES VKSHADE_FIGURE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes/figures")
