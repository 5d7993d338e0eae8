# vkshade_common: what every front end shares: the text parsers (numbers, lists, one-line
# messages), error lines and exit codes, the SIGINT/SIGTERM stop flag, the statistics every
# figure is computed with, JSON text that never throws (nlohmann-json), and starting child
# processes (the bench's captures, the tests' runs).
add_library(vkshade_common STATIC
  text.cpp command.cpp stop_signal.cpp stats.cpp json_text.cpp child_process.cpp
  record_folders.cpp install_paths.cpp untrusted_file.cpp folder_lock.cpp sha256.cpp
  out_folder.cpp)
target_link_libraries(vkshade_common PUBLIC vkshade_core nlohmann_json::nlohmann_json
                                     PRIVATE vkshade_warnings)
# The install's folders (cmake/Install.cmake), for the executable to find its parts from its path.
set_source_files_properties(install_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "VKSHADE_INSTALL_MODULE_DIR=\"${VKSHADE_INSTALL_MODULE_DIR}\";VKSHADE_INSTALL_DATA_DIR=\"${VKSHADE_INSTALL_DATA_DIR}\"")
