# tests/compile_checks/nodiscard_check.cmake — ctest: dropping the VkResult of a Vulkan function
# called through engine::VkFunction is a compile error, and using it is not (issue 13.7).
# Run with -DCXX=... -DSOURCE=... -DINCLUDES="dir;dir".
set(flags -std=c++23 -fsyntax-only -Werror=unused-result)
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags "-I${dir}")
endforeach()
execute_process(COMMAND "${CXX}" ${flags} "${SOURCE}" RESULT_VARIABLE used_rc ERROR_VARIABLE used_err)
if(NOT used_rc EQUAL 0)
  message(FATAL_ERROR "the snippet that uses the result does not compile:\n${used_err}")
endif()
execute_process(COMMAND "${CXX}" ${flags} -DDROP_RESULT "${SOURCE}"
                RESULT_VARIABLE dropped_rc ERROR_VARIABLE dropped_err)
if(dropped_rc EQUAL 0)
  message(FATAL_ERROR "a dropped VkResult through VkFunction compiled without an error")
endif()
if(NOT dropped_err MATCHES "nodiscard|unused-result|ignoring return value")
  message(FATAL_ERROR "the dropped result failed for another reason:\n${dropped_err}")
endif()
message(STATUS "a dropped VkResult is refused: ${dropped_err}")
