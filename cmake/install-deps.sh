#!/usr/bin/env bash
# Installs everything vkshade needs to build and test, from Debian 12's packages. Idempotent:
# packages already present are skipped, so a second run changes nothing. Uses sudo only when not
# root.
set -euo pipefail

packages=(
  # toolchain
  cmake ninja-build g++ pkg-config
  # Vulkan: headers + loader, the CPU driver (lavapipe), validation layer, vulkaninfo
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  # offline shader compilation and SPIR-V validation
  glslang-tools spirv-tools
  # libraries
  libglm-dev libglfw3-dev libimgui-dev libcli11-dev nlohmann-json3-dev libstb-dev
  libtinyobjloader-dev libgtest-dev libbenchmark-dev
  # Xlib's headers: the viewer's X error handler (a window destroyed from outside closes it),
  # and libXext's MIT-SHM for presenting a CPU device's frames without the X socket copy
  libx11-dev libxext-dev
  # zlib for the capture's fast PNG encoder
  zlib1g-dev
  # meshoptimizer: heavy meshes are drawn in vertex-cache order (engine/scene/mesh_order.*)
  libmeshoptimizer-dev
  # testing the viewer in a real X window, and the report's plots
  xvfb xdotool x11-apps x11-utils imagemagick python3-matplotlib python3-numpy
  # the install tests: the package (cpack -G DEB with dpkg-shlibdeps), the man page, completion,
  # xvfb-run (which needs xauth, only a Recommends of xvfb) for the installed viewer
  dpkg-dev groff man-db bash xauth
  # `--video`: the capture pipes its frames into ffmpeg (its tests decode with ffmpeg/ffprobe)
  ffmpeg
  # a small window manager for the viewer tests: minimise/restore and the close request need one
  jwm
  # the scale-out tests' real schedulers: GNU parallel, and a single-node Slurm (its controller,
  # node daemon and client commands) with munge for its authentication
  parallel slurmctld slurmd slurm-client munge
  # the Kubernetes manifests' test parses deploy/k8s/*.yaml
  python3-yaml
  # the fuzz preset: libFuzzer and clang's sanitizer runtimes (clang 14's headers cannot compile
  # libstdc++ 12's std::expected; clang 19 can)
  clang-19 libclang-rt-19-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
