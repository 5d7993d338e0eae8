# vkshade_view: the views of a scene that need float images — Phong | Gouraud split at a line or
# side by side, |Phong − Gouraud| as a heat map with its scale, and sRGB output — drawn through
# one composite pass into any UNORM output (the viewer's window, a headless target). No window code.
vkshade_add_shaders(TARGET vkshade_view_shaders SOURCES
  shaders/composite.vert shaders/composite.frag)

add_library(vkshade_view STATIC
  annotations.cpp
  pair_layout.cpp
  terms_layout.cpp
  scene_targets.cpp
  composite.cpp
  compare_view.cpp
  view_pass.cpp
  render_view.cpp)
target_link_libraries(vkshade_view
  PUBLIC vkshade_rendering
  PRIVATE vkshade_view_shaders vkshade_warnings)
