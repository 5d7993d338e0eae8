# The vkshade executable: options, headless capture, viewer.
add_library(vkshade_app STATIC
  options.cpp
  text.cpp
  capture.cpp
  capture_resume.cpp
  input_file.cpp
  stop_signal.cpp
  frame_encoder.cpp
  scene_json.cpp
  scene_file.cpp
  obj_loader.cpp
  report.cpp
  report_sweep.cpp
  report_extreme.cpp
  report_writer.cpp
  report_markdown.cpp
  bench.cpp
  bench_measure.cpp
  bench_table.cpp)
target_include_directories(vkshade_app PUBLIC "${PROJECT_SOURCE_DIR}")
# zlib (zlib1g-dev): the capture's fast PNG encoder (app/frame_encoder.cpp).
find_package(ZLIB REQUIRED)
target_link_libraries(vkshade_app
  PUBLIC vkshade_engine CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE vkshade_warnings ZLIB::ZLIB tinyobjloader::tinyobjloader)

add_executable(vkshade main.cpp)
target_link_libraries(vkshade PRIVATE vkshade_app vkshade_warnings ${CMAKE_DL_LIBS})
# The viewer module (app/viewer/) is loaded with dlopen from the executable's folder.
add_subdirectory(viewer)
set_target_properties(vkshade PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
# `vkshade report` runs its plotting script from next to the executable (copied there at configure
# time), or from the source tree when the copy is missing.
configure_file(report_plots.py "${PROJECT_BINARY_DIR}/report_plots.py" COPYONLY)
set_source_files_properties(report_writer.cpp PROPERTIES COMPILE_DEFINITIONS
  "VKSHADE_REPORT_PLOTS_SOURCE=\"${CMAKE_CURRENT_SOURCE_DIR}/report_plots.py\"")
