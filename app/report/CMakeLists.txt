# vkshade_report: `vkshade report`, error against run time and the extreme-case suite.
add_library(vkshade_report STATIC
  report.cpp
  report_sweep.cpp
  report_extreme.cpp
  report_extreme_cases.cpp
  report_writer.cpp
  report_markdown.cpp
  report_shard.cpp
  report_shard_json.cpp)
target_link_libraries(vkshade_report
  PUBLIC vkshade_cli vkshade_rendering vkshade_reference vkshade_image
  PRIVATE vkshade_warnings)
# `vkshade report` runs its plotting script from next to the executable (copied there at configure
# time), or from the source tree when the copy is missing.
configure_file(report_plots.py "${PROJECT_BINARY_DIR}/report_plots.py" COPYONLY)
set_source_files_properties(report_writer.cpp PROPERTIES COMPILE_DEFINITIONS
  "VKSHADE_REPORT_PLOTS_SOURCE=\"${CMAKE_CURRENT_SOURCE_DIR}/report_plots.py\"")
