# vkshade_core: errors, RAII handles, the Vulkan context (instance, device, queue, messenger),
# buffers and images with their memory, the pipeline cache file, the swapchain, atomic file writes.
add_library(vkshade_core STATIC
  error.cpp
  param.cpp
  atomic_file.cpp
  context.cpp
  device.cpp
  memory.cpp
  instance.cpp
  buffer.cpp
  gpu_image.cpp
  pipeline_cache.cpp
  render_pass.cpp
  graphics_pipeline.cpp
  pipeline_layout.cpp
  commands.cpp
  timestamps.cpp
  swapchain.cpp)
target_include_directories(vkshade_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_definitions(vkshade_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
                                               GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(vkshade_core PUBLIC Vulkan::Vulkan glm::glm PRIVATE vkshade_warnings)
