# libvkshade_viewer.so: window, swapchain, ImGui overlay. Loaded by the executable with dlopen.
# The composite shaders are viewer-only, so they are compiled here rather than into the engine.
vkshade_add_shaders(TARGET vkshade_viewer_shaders SOURCES
  shaders/composite.vert shaders/composite.frag)

add_library(vkshade_viewer MODULE
  viewer_main.cpp
  viewer_app.cpp
  window.cpp
  frame_loop.cpp
  scene_targets.cpp
  composite.cpp
  overlay.cpp
  panel.cpp
  orbit_camera.cpp
  screenshot.cpp)
# Debian's libimgui.a leaves the font rasteriser (stb_truetype, stb_rect_pack) to libstb
# (libstb-dev): it must follow libimgui.a on the link line, so it joins imgui_lib's interface.
find_library(VKSHADE_STB_LIBRARY stb REQUIRED)
target_link_libraries(imgui_lib INTERFACE ${VKSHADE_STB_LIBRARY})
target_link_libraries(vkshade_viewer PRIVATE vkshade_cli vkshade_scene_io vkshade_rendering vkshade_viewer_shaders PkgConfig::GLFW
                                             imgui_lib vkshade_warnings)
# A symbol missing from the module would only show at dlopen time; fail at link time instead.
target_link_options(vkshade_viewer PRIVATE "LINKER:--no-undefined")
set_target_properties(vkshade_viewer PROPERTIES PREFIX "lib" OUTPUT_NAME "vkshade_viewer"
                                                LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
add_dependencies(vkshade vkshade_viewer)
