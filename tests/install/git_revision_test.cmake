# tests/install/git_revision_test.cmake — cmake/GitRevision.cmake writes "" for a tree without
# .git (a release tarball: --version says "vkshade X.Y.Z" alone), the commit for a checkout, and
# leaves the header untouched when nothing changed (so a build after no commit recompiles nothing).
#   cmake -DSCRIPT=.../GitRevision.cmake -DSOURCE_DIR=<checkout> -DOUT_DIR=<scratch> -P this
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}/tarball")
file(WRITE "${OUT_DIR}/tarball/CMakeLists.txt" "project(x)\n")

execute_process(COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${OUT_DIR}/tarball"
                        "-DOUTPUT=${OUT_DIR}/tarball.h" -P "${SCRIPT}" RESULT_VARIABLE status)
file(READ "${OUT_DIR}/tarball.h" text)
if(NOT status EQUAL 0 OR NOT text MATCHES "#define VKSHADE_GIT_REVISION \"\"\n")
  message(FATAL_ERROR "a tree without .git: status ${status}, header:\n${text}")
endif()

if(EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${SOURCE_DIR}"
                          "-DOUTPUT=${OUT_DIR}/checkout.h" -P "${SCRIPT}" RESULT_VARIABLE status)
  file(READ "${OUT_DIR}/checkout.h" text)
  if(NOT status EQUAL 0 OR
     NOT text MATCHES "#define VKSHADE_GIT_REVISION \"[0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f](-dirty)?\"\n")
    message(FATAL_ERROR "a checkout: status ${status}, header:\n${text}")
  endif()
  # Same text: the file keeps its time stamp.
  file(TIMESTAMP "${OUT_DIR}/checkout.h" before "%s%f")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E sleep 1.1)
  execute_process(COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${SOURCE_DIR}"
                          "-DOUTPUT=${OUT_DIR}/checkout.h" -P "${SCRIPT}")
  file(TIMESTAMP "${OUT_DIR}/checkout.h" after "%s%f")
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "an unchanged revision rewrote the header (${before} -> ${after})")
  endif()
endif()
message(STATUS "git revision header: tarball and checkout as expected")
