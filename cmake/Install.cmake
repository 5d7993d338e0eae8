# Install and package. `cmake --install build --prefix P` puts:
#   P/bin/vkshade                                 the executable
#   P/lib/vkshade/libvkshade_viewer.so            the viewer module it dlopens (found from
#                                                 bin/../lib/vkshade: app/common/install_paths.h)
#   P/share/man/man1/vkshade.1                    the man page   } generated at build time from the
#   P/share/bash-completion/completions/vkshade   the completion } flag table (app/docgen/)
#   P/share/vkshade/scenes/*.json                 the sample scenes (--scene NAME.json finds them)
#   P/share/vkshade/report_plots.py               vkshade report's plots
# `cpack -G DEB` (in the build folder) makes vkshade_VERSION_ARCH.deb of the same files under /usr.
install(TARGETS vkshade RUNTIME DESTINATION bin)
install(TARGETS vkshade_viewer LIBRARY DESTINATION "${VKSHADE_INSTALL_MODULE_DIR}")
install(FILES "${PROJECT_BINARY_DIR}/generated/vkshade.1" DESTINATION share/man/man1)
install(FILES "${PROJECT_BINARY_DIR}/generated/vkshade.bash-completion"
        DESTINATION share/bash-completion/completions RENAME vkshade)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/scenes/" DESTINATION "${VKSHADE_INSTALL_DATA_DIR}/scenes"
        FILES_MATCHING PATTERN "*.json")
install(FILES "${PROJECT_SOURCE_DIR}/app/report/report_plots.py"
        DESTINATION "${VKSHADE_INSTALL_DATA_DIR}")

set(CPACK_PACKAGE_NAME vkshade)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Phong and Gouraud shading with Vulkan: viewer, headless capture, image comparison")
set(CPACK_PACKAGE_CONTACT "vkshade maintainers <vkshade@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
# The build keeps its debug information (RelWithDebInfo); the package is stripped.
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# The shared libraries the executable and the viewer module link (libvulkan1, libglfw3, libx11-6,
# libxext6, libstdc++6, libc6, ...) with their versions, from dpkg-shlibdeps; and a Vulkan driver,
# which nothing links (the loader finds it at run time): lavapipe on a machine without a GPU.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "mesa-vulkan-drivers | vulkan-icd")
# --video pipes into ffmpeg; vkshade report draws its plots with python3-matplotlib.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, python3, python3-matplotlib")
include(CPack)
