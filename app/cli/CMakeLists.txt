# vkshade_cli: the command line: the flag table (CLI11 for the grammar and --help; every value is
# converted by app/common/text.h) and the entry points of the subcommands and the viewer module.
add_library(vkshade_cli STATIC options.cpp flag_table.cpp flag_setters.cpp flag_switches.cpp
                               shard_option.cpp input_names.cpp)
target_link_libraries(vkshade_cli PUBLIC vkshade_scene_io vkshade_common vkshade_view CLI11::CLI11
                                  PRIVATE vkshade_warnings)
