# vkshade_compare: `vkshade compare IMAGE.png [scene flags]`: checks an image against vkshade's
# rendering of the scene (the scene flags come from the flag table, app/cli/scene_command.h).
add_library(vkshade_compare STATIC
  compare.cpp
  compare_options.cpp
  compare_check.cpp
  compare_rule.cpp
  compare_diagnose.cpp
  compare_output.cpp)
target_link_libraries(vkshade_compare
  PUBLIC vkshade_cli vkshade_rendering vkshade_reference vkshade_image nlohmann_json::nlohmann_json
  PRIVATE vkshade_warnings)
