# tests/compile_checks/no_raw_function_pointers.cmake — ctest: engine/ and app/ call Vulkan
# functions loaded through vkGetInstanceProcAddr only via engine::VkFunction, whose VkResult cannot
# be dropped (issue 13.7). A raw reinterpret_cast to a PFN_vk* type escapes that check.
# Run with -DROOT=<source dir>.
file(GLOB_RECURSE sources "${ROOT}/engine/*.cpp" "${ROOT}/engine/*.h" "${ROOT}/app/*.cpp"
     "${ROOT}/app/*.h")
set(found "")
foreach(source IN LISTS sources)
  if(source MATCHES "engine/core/vk_function\\.h$")
    continue()
  endif()
  file(STRINGS "${source}" hits REGEX "reinterpret_cast<PFN_vk")
  if(hits)
    string(APPEND found "\n${source}: ${hits}")
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "Vulkan function pointers cast by hand (use engine::VkFunction):${found}")
endif()
list(LENGTH sources count)
message(STATUS "${count} files checked")
