# vkshade_scene: the scene model, no Vulkan objects: SceneParams and their validation, transforms
# (model and normal matrices in double), meshes and their normals, their GPU order (meshoptimizer,
# libmeshoptimizer-dev), the teapot, and the C++ twin of shaders/lighting.glsl.
find_package(meshoptimizer REQUIRED)
add_library(vkshade_scene STATIC
  scene_params.cpp
  transform.cpp
  mesh.cpp
  mesh_size.cpp
  mesh_order.cpp
  mesh_parts.cpp
  frame_desc.cpp
  teapot.cpp
  crease_normals.cpp
  lighting.cpp
  lighting_probe.cpp
  terms.cpp
  mistake.cpp
  overlay_lines.cpp)
target_link_libraries(vkshade_scene PUBLIC vkshade_core PRIVATE vkshade_warnings
                                           meshoptimizer::meshoptimizer)
