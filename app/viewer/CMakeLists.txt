# libvkshade_viewer.so: window, presenters (swapchain, MIT-SHM), ImGui panel. Loaded by the executable with dlopen.
add_library(vkshade_viewer MODULE
  viewer_main.cpp
  viewer_app.cpp
  viewer_input.cpp
  key_table.cpp
  help_window.cpp
  probe_window.cpp
  viewer_requests.cpp
  window.cpp
  frame_loop.cpp
  frame_data.cpp
  presenter_factory.cpp
  presenter_swapchain.cpp
  shm_present.cpp
  surface.cpp
  scene_view.cpp
  overlay.cpp
  panel.cpp
  panel_cache.cpp
  panel_changes.cpp
  panel_sections.cpp
  panel_params.cpp
  term_formulas.cpp
  widget_rects.cpp
  frame_stats.cpp
  file_actions.cpp
  orbit_camera.cpp
  view_framing.cpp
  screenshot.cpp)
# Debian's libimgui.a leaves the font rasteriser (stb_truetype, stb_rect_pack) to libstb
# (libstb-dev): it must follow libimgui.a on the link line, so it joins imgui_lib's interface.
find_library(VKSHADE_STB_LIBRARY stb REQUIRED)
target_link_libraries(imgui_lib INTERFACE ${VKSHADE_STB_LIBRARY})
# Xlib directly for two things: an error handler, so a window destroyed by another X client closes
# the viewer instead of ending it in Xlib's default handler (libx11-dev); and MIT-SHM presentation
# for a CPU device on a server without DRI3 (shm_present.h; XShm is in libXext, libxext-dev).
find_package(X11 REQUIRED)
if(NOT X11_Xext_FOUND)
  message(FATAL_ERROR "libXext (libxext-dev) is needed for the viewer's MIT-SHM presentation")
endif()
target_link_libraries(vkshade_viewer PRIVATE vkshade_cli vkshade_scene_io vkshade_view vkshade_probe PkgConfig::GLFW
                                             imgui_lib vkshade_common X11::X11 X11::Xext
                                             vkshade_warnings)
# A symbol missing from the module would only show at dlopen time; fail at link time instead.
target_link_options(vkshade_viewer PRIVATE "LINKER:--no-undefined")
set_target_properties(vkshade_viewer PROPERTIES PREFIX "lib" OUTPUT_NAME "vkshade_viewer"
                                                LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
add_dependencies(vkshade vkshade_viewer)
