# vkshade_probe: `vkshade probe X,Y [scene flags]`: the GPU's and the CPU reference's values at
# one pixel, side by side (the scene flags come from the flag table, app/cli/scene_command.h).
add_library(vkshade_probe STATIC
  probe.cpp
  probe_options.cpp
  probe_json.cpp)
target_link_libraries(vkshade_probe
  PUBLIC vkshade_cli vkshade_rendering vkshade_reference vkshade_image nlohmann_json::nlohmann_json
  PRIVATE vkshade_warnings)
