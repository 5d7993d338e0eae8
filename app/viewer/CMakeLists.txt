# libvkshade_viewer.so: window, swapchain, ImGui overlay. Loaded by the executable with dlopen.
add_library(vkshade_viewer MODULE viewer_main.cpp)
target_link_libraries(vkshade_viewer PRIVATE vkshade_app PkgConfig::GLFW imgui_lib vkshade_warnings)
set_target_properties(vkshade_viewer PROPERTIES PREFIX "lib" OUTPUT_NAME "vkshade_viewer"
                                                LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
add_dependencies(vkshade vkshade_viewer)
