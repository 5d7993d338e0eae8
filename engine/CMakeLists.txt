# vkshade_engine: the renderer as a library. No window code: GLFW and ImGui live in app/.
add_library(vkshade_engine STATIC
  error.cpp
  scene_params.cpp
  mesh.cpp
  teapot.cpp
  crease_normals.cpp
  transform.cpp
  lighting.cpp
  reference_renderer.cpp
  image_compare.cpp
  png.cpp
  atomic_file.cpp
  context.cpp
  buffer.cpp
  gpu_image.cpp
  render_target.cpp
  pipelines.cpp
  renderer.cpp
  offscreen.cpp
  sphere_truth.cpp
  pipeline_cache.cpp
  swapchain.cpp)
target_include_directories(vkshade_engine PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_definitions(vkshade_engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
                                                 GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(vkshade_engine
  PUBLIC Vulkan::Vulkan glm::glm
  PRIVATE vkshade_shaders stb_headers vkshade_warnings)
