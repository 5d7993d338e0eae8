# vkshade_common: what every front end shares: the text parsers (numbers, lists, one-line
# messages) and the SIGINT/SIGTERM stop flag.
add_library(vkshade_common STATIC text.cpp stop_signal.cpp)
target_link_libraries(vkshade_common PUBLIC vkshade_core PRIVATE vkshade_warnings)
