cmake_minimum_required(VERSION 3.25)
project(vkshade VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries are linked into the viewer module (a shared object) too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VKSHADE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VKSHADE_WERROR "Treat warnings as errors" OFF)
# The tests' own code (tests/CMakeLists.txt) is compiled with these flags after the build type's;
# the code under test (engine/, app/) keeps the build type's. The presets set them (CMakePresets.json).
set(VKSHADE_TEST_CODE_FLAGS "" CACHE STRING "Compile flags for the tests' own code")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Warnings)
include(Dependencies)
include(VulkanNodiscard)
include(Shaders)

# Where an install puts vkshade's parts, relative to the prefix (cmake/Install.cmake); bin/vkshade
# finds them from its own path (app/common/install_paths.h), so any prefix works.
set(VKSHADE_INSTALL_MODULE_DIR "lib/vkshade")
set(VKSHADE_INSTALL_DATA_DIR "share/vkshade")

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(app)

include(Install)

if(VKSHADE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VKSHADE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
