# vkshade_figures: `vkshade figures --out DIR`: the lecture figures of scenes/figures/ (each term
# alone, the factor pairs, Gouraud against Phong, Mach bands) as PNGs and one contact sheet.
# The scene files are built into the executable (figure_scenes.cpp, written from them at build
# time), so an installed vkshade renders the same figures as the build tree.
set(VKSHADE_FIGURE_SCENES
  ambient_015 ambient_050 diffuse_alone specular_alone
  diffuse_1 diffuse_02 ambient_1 ambient_01 specular_04 specular_1 shininess_32 shininess_256
  light_white light_green vertex_highlight_gouraud vertex_highlight_phong
  face_highlight_gouraud face_highlight_phong mach_bands_gouraud mach_bands_phong)
set(scene_files)
foreach(name IN LISTS VKSHADE_FIGURE_SCENES)
  list(APPEND scene_files "${PROJECT_SOURCE_DIR}/scenes/figures/${name}.json")
endforeach()
set(VKSHADE_FIGURE_SCENES_CPP "${CMAKE_CURRENT_BINARY_DIR}/figure_scenes.cpp")
add_custom_command(
  OUTPUT "${VKSHADE_FIGURE_SCENES_CPP}"
  COMMAND ${CMAKE_COMMAND} "-DNAMES=${VKSHADE_FIGURE_SCENES}"
          "-DFOLDER=${PROJECT_SOURCE_DIR}/scenes/figures" "-DOUTPUT=${VKSHADE_FIGURE_SCENES_CPP}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake"
  DEPENDS ${scene_files} "${CMAKE_CURRENT_SOURCE_DIR}/embed_scenes.cmake"
  COMMENT "Embedding the figure scenes of scenes/figures/"
  VERBATIM)

add_library(vkshade_figures STATIC
  figures.cpp
  figure_list.cpp
  figure_canvas.cpp
  figure_layout.cpp
  "${VKSHADE_FIGURE_SCENES_CPP}")
target_include_directories(vkshade_figures PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(vkshade_figures
  PUBLIC vkshade_cli vkshade_rendering vkshade_image nlohmann_json::nlohmann_json
  PRIVATE stb_headers vkshade_warnings)
