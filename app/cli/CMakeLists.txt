# vkshade_cli: the command line: the flag table (CLI11 for the grammar and --help; every value is
# converted by app/common/text.h), the lists of subcommands and exit codes, the version, the man
# page and bash completion made from the table, and the entry points of the subcommands and the
# viewer module.
add_library(vkshade_cli STATIC options.cpp flag_table.cpp flag_setters.cpp flag_switches.cpp
                               shard_option.cpp input_names.cpp subcommands.cpp version.cpp
                               flag_docs.cpp man_page.cpp completion.cpp)
target_link_libraries(vkshade_cli PUBLIC vkshade_scene_io vkshade_params vkshade_common vkshade_view CLI11::CLI11
                                  PRIVATE vkshade_warnings)

# The git commit for --version, written at every build (only rewritten when it changes, so
# nothing recompiles after no commit); "" in a tree without .git.
set(VKSHADE_GIT_REVISION_HEADER "${PROJECT_BINARY_DIR}/generated/git_revision.h")
add_custom_target(vkshade_git_revision
  COMMAND ${CMAKE_COMMAND} "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
          "-DOUTPUT=${VKSHADE_GIT_REVISION_HEADER}"
          -P "${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake"
  BYPRODUCTS "${VKSHADE_GIT_REVISION_HEADER}"
  VERBATIM)
add_dependencies(vkshade_cli vkshade_git_revision)
set_source_files_properties(version.cpp PROPERTIES
  COMPILE_DEFINITIONS "VKSHADE_VERSION=\"${PROJECT_VERSION}\""
  INCLUDE_DIRECTORIES "${PROJECT_BINARY_DIR}/generated")
