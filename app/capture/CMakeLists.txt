# vkshade_capture: the headless capture: the frame loop around the offscreen renderer, the encoder
# threads (zlib1g-dev: the fast PNG encoder), capture.json and --resume.
find_package(ZLIB REQUIRED)
add_library(vkshade_capture STATIC capture.cpp capture_resume.cpp frame_encoder.cpp shard.cpp)
target_link_libraries(vkshade_capture
  PUBLIC vkshade_cli vkshade_scene_io vkshade_common vkshade_rendering Threads::Threads
  PRIVATE vkshade_warnings ZLIB::ZLIB)
