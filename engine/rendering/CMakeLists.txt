# vkshade_rendering: drawing a SceneParams: render targets and their read-back, the Phong, Gouraud
# and lamp pipelines (with the embedded SPIR-V), the scene renderer, the offscreen frame loop.
add_library(vkshade_rendering STATIC
  render_target.cpp
  pipelines.cpp
  renderer.cpp
  shortcuts.cpp
  draw_constants.cpp
  overlay_renderer.cpp
  frame_slot.cpp
  offscreen.cpp
  probe_readback.cpp)
target_link_libraries(vkshade_rendering
  PUBLIC vkshade_core vkshade_image vkshade_scene
  PRIVATE vkshade_shaders vkshade_warnings)
