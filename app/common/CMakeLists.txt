# vkshade_common: what every front end shares: the text parsers (numbers, lists, one-line
# messages), error lines and exit codes, the SIGINT/SIGTERM stop flag, and the statistics every
# figure is computed with, and JSON text that never throws (nlohmann-json).
add_library(vkshade_common STATIC text.cpp command.cpp stop_signal.cpp stats.cpp json_text.cpp)
target_link_libraries(vkshade_common PUBLIC vkshade_core nlohmann_json::nlohmann_json PRIVATE vkshade_warnings)
