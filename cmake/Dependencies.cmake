# Dependency lookup. Everything comes from Debian's packages (cmake/install-deps.sh installs them).
find_package(Vulkan REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

find_package(glm REQUIRED)          # libglm-dev ships glmConfig.cmake
find_package(CLI11 REQUIRED)        # libcli11-dev
find_package(nlohmann_json 3 REQUIRED)  # nlohmann-json3-dev
find_package(tinyobjloader REQUIRED)   # libtinyobjloader-dev (float build: tinyobjloader::tinyobjloader)

# stb (libstb-dev): header-only stb_image_write and stb_image for PNG encoding and decoding, and
# stb_easy_font for the text of image legends.
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
add_library(stb_headers INTERFACE)
target_include_directories(stb_headers SYSTEM INTERFACE ${STB_INCLUDE_DIR})

find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

# The viewer needs GLFW and Dear ImGui; headless code never links them into the engine.
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)
add_library(imgui_lib INTERFACE)
target_include_directories(imgui_lib SYSTEM INTERFACE ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(imgui_lib INTERFACE ${IMGUI_LIBRARY})
