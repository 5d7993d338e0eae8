# vkshade_scene_io: scenes in and out of files: OBJ models (tinyobjloader), scene files and the
# scene's JSON form (nlohmann-json), with the size checks every input file gets.
add_library(vkshade_scene_io STATIC obj_loader.cpp obj_lines.cpp
  mtl_file.cpp mtl_reader.cpp scene_file.cpp scene_json.cpp scene_schema.cpp
  bounded_json.cpp input_file.cpp)
target_link_libraries(vkshade_scene_io
  PUBLIC vkshade_common vkshade_params vkshade_scene vkshade_rendering nlohmann_json::nlohmann_json
  PRIVATE vkshade_warnings tinyobjloader::tinyobjloader)
