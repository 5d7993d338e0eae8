# The renderer as libraries, no window code (GLFW and ImGui live in app/viewer/). Each folder is one
# target; an arrow only points down this list:
#   view       -> rendering                     (split / difference / sRGB views: float targets and
#                                                the composite with its labels; headless or viewer)
#   rendering  -> core, image, scene, shaders   (render targets, pipelines, scene renderer, offscreen)
#   reference  -> scene, image                  (the CPU reference renderer, the exact sphere)
#   scene      -> core (Error only)             (parameters, transforms, meshes, the lighting twin)
#   image      -> core (Error only)             (CPU images, PNG, image metrics, heat legend)
#   core                                        (errors, RAII handles, Vulkan context, memory, cache,
#                                                swapchain, atomic files)
add_subdirectory(core)
add_subdirectory(image)
add_subdirectory(scene)
add_subdirectory(reference)
add_subdirectory(rendering)
add_subdirectory(view)
