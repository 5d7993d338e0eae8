# The vkshade executable and its parts. Each folder is one target; an arrow only points down:
#   main.cpp -> cli, capture, merge, report, bench, compare, probe, figures, scene_io, common (dlopens
#               the viewer)
#   viewer   -> cli, scene_io                 (libvkshade_viewer.so: window, swapchain, ImGui)
#   bench    -> capture, cli                  (vkshade bench)
#   merge    -> capture, cli, common          (vkshade merge: a capture's shards put together)
#   report   -> cli                           (vkshade report; runs report_plots.py)
#   compare  -> cli                           (vkshade compare IMAGE.png)
#   probe    -> cli                           (vkshade probe X,Y: one pixel explained)
#   figures  -> cli                           (vkshade figures: the lecture figures, the sheet)
#   capture  -> cli, scene_io, common         (headless frames, encoders, --resume)
#   cli      -> scene_io, params, common      (the flag table; --scene is read while parsing)
#   scene_io -> params, common                (OBJ files, scene files and their JSON)
#   params   -> common                        (the scene parameter table: flags, keys, panel)
#   common                                    (text parsers, the stop signal, install paths)
#   docgen   -> cli                           (build-time tool: man page, bash completion)
# and every part uses the engine's libraries (engine/CMakeLists.txt).
add_subdirectory(common)
add_subdirectory(params)
add_subdirectory(scene_io)
add_subdirectory(cli)
add_subdirectory(capture)
add_subdirectory(merge)
add_subdirectory(report)
add_subdirectory(bench)
add_subdirectory(compare)
add_subdirectory(probe)
add_subdirectory(figures)
add_subdirectory(docgen)

# Everything the executable links, for the tests and fuzzers that drive the same code.
add_library(vkshade_app INTERFACE)
target_link_libraries(vkshade_app INTERFACE vkshade_common vkshade_params vkshade_scene_io vkshade_cli
                                            vkshade_capture vkshade_merge vkshade_report
                                            vkshade_bench
                                            vkshade_compare
                                            vkshade_probe
                                            vkshade_figures
                                            vkshade_reference vkshade_rendering)

add_executable(vkshade main.cpp)
target_link_libraries(vkshade PRIVATE vkshade_app vkshade_warnings ${CMAKE_DL_LIBS})
# The viewer module (app/viewer/) is loaded with dlopen from the executable's folder.
add_subdirectory(viewer)
set_target_properties(vkshade PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
