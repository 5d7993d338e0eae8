# vkshade_image: CPU images (what a read-back and the reference produce), PNG encoding (stb), and
# the metrics that compare two images.
add_library(vkshade_image STATIC png.cpp image_compare.cpp)
target_link_libraries(vkshade_image PUBLIC vkshade_core PRIVATE stb_headers vkshade_warnings)
