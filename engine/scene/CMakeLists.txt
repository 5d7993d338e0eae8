# vkshade_scene: the scene model, no Vulkan objects: SceneParams and their validation, transforms
# (model and normal matrices in double), meshes and their normals, the teapot, and the C++ twin of
# shaders/lighting.glsl.
add_library(vkshade_scene STATIC
  scene_params.cpp
  transform.cpp
  mesh.cpp
  teapot.cpp
  crease_normals.cpp
  lighting.cpp)
target_link_libraries(vkshade_scene PUBLIC vkshade_core PRIVATE vkshade_warnings)
