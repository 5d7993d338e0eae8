# vkshade_merge: `vkshade merge --out DIR SHARD_DIR...`: the shards of a capture (vkshade --shard,
# app/capture/shard.h) checked and put back together. capture_layout.* is its one view of how a
# capture names frames and lays out capture.json.
add_library(vkshade_merge STATIC capture_layout.cpp merge_plan.cpp move_journal.cpp merge.cpp)
target_link_libraries(vkshade_merge
  PUBLIC vkshade_capture vkshade_cli vkshade_common nlohmann_json::nlohmann_json
  PRIVATE vkshade_warnings)
