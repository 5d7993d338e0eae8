# vkshade_capture: the headless capture: the frame loop around the offscreen renderer, the encoder
# threads (zlib1g-dev: the fast PNG encoder), frame names, the per-frame log, capture.json and
# --resume.
find_package(ZLIB REQUIRED)
add_library(vkshade_capture STATIC
  capture.cpp capture_folder.cpp capture_loop.cpp capture_record.cpp capture_resume.cpp
  encoder_pool.cpp frame_check.cpp frame_encoder.cpp frame_log.cpp frame_name.cpp input_identity.cpp
  memory_limit.cpp record_reserve.cpp run_host.cpp shard.cpp video_writer.cpp)
target_link_libraries(vkshade_capture
  PUBLIC vkshade_cli vkshade_scene_io vkshade_common vkshade_rendering vkshade_view Threads::Threads ZLIB::ZLIB
  PRIVATE vkshade_warnings)
