# vkshade_docgen: a build-time tool that writes the man page and the bash completion from the flag
# table (app/cli/), so they say what --help says. Its outputs are installed (cmake/Install.cmake);
# the tool is not.
add_executable(vkshade_docgen docgen_main.cpp)
target_link_libraries(vkshade_docgen PRIVATE vkshade_cli vkshade_warnings)
add_custom_command(
  OUTPUT "${PROJECT_BINARY_DIR}/generated/vkshade.1"
         "${PROJECT_BINARY_DIR}/generated/vkshade.bash-completion"
  COMMAND vkshade_docgen man "${PROJECT_BINARY_DIR}/generated/vkshade.1"
  COMMAND vkshade_docgen completion "${PROJECT_BINARY_DIR}/generated/vkshade.bash-completion"
  DEPENDS vkshade_docgen
  COMMENT "Generating the man page and the bash completion from the flag table"
  VERBATIM)
add_custom_target(vkshade_docs ALL
  DEPENDS "${PROJECT_BINARY_DIR}/generated/vkshade.1"
          "${PROJECT_BINARY_DIR}/generated/vkshade.bash-completion")
