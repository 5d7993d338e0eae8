# vkshade_params: the scene parameter table, each scene input declared once (field, flag,
# scene-file key, panel control, help text, formula symbol); the flags, the scene file and the
# panel are generated from it.
add_library(vkshade_params STATIC scene_param_table.cpp scene_entries_mesh.cpp scene_entries_light.cpp
  scene_entries_overlay.cpp)
target_link_libraries(vkshade_params PUBLIC vkshade_common vkshade_scene PRIVATE vkshade_warnings)
