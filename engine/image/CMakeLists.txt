# vkshade_image: CPU images (what a read-back and the reference produce), PNG encoding and decoding
# (stb; zlib for the chunk CRCs), the metrics that compare two images, and the heat map's legend.
find_package(ZLIB REQUIRED)
add_library(vkshade_image STATIC png.cpp png_read.cpp image_compare.cpp heat_legend.cpp
                          difference_analysis.cpp ssim.cpp)
target_link_libraries(vkshade_image PUBLIC vkshade_core PRIVATE stb_headers ZLIB::ZLIB
                                    vkshade_warnings)
