# vkshade_bench: `vkshade bench`, the performance table.
add_library(vkshade_bench STATIC bench.cpp bench_measure.cpp bench_process.cpp bench_table.cpp)
target_link_libraries(vkshade_bench PUBLIC vkshade_capture vkshade_cli vkshade_rendering
                                    PRIVATE vkshade_warnings)
