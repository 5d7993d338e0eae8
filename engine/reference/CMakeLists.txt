# vkshade_reference: the ground truths the GPU is checked against: the CPU reference renderer of
# the mesh (double, pixel centres, perspective-correct) and the exact ray-cast sphere.
add_library(vkshade_reference STATIC ray_cast.cpp reference_renderer.cpp sphere_truth.cpp)
target_link_libraries(vkshade_reference PUBLIC vkshade_scene vkshade_image PRIVATE vkshade_warnings)
