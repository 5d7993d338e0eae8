#!/usr/bin/env bash
# tests/install/deb_test.sh BUILD_DIR OUT_DIR — `cpack -G DEB` makes a package whose Depends name
# the runtime libraries and a Vulkan driver; unpacked with `dpkg -x` into a scratch root, its
# vkshade renders a frame (lavapipe; ctest sets the ICD), its man page reads with `man -l` and its
# bash completion completes.
set -euo pipefail
build=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/completion_check.sh"
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$out"
mkdir -p "$out"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$out/package" > "$out/cpack.log" 2>&1 ||
    fail "cpack: $(tail -5 "$out/cpack.log")"
debs=("$out"/package/vkshade_*.deb)
[[ ${#debs[@]} == 1 && -f ${debs[0]} ]] || fail "no single vkshade_*.deb in $out/package"
deb=${debs[0]}

depends=$(dpkg-deb -f "$deb" Depends)
for lib in libvulkan1 libglfw3 libc6 libstdc++6 "mesa-vulkan-drivers | vulkan-icd"; do
    [[ $depends == *"$lib"* ]] || fail "Depends has no '$lib': $depends"
done
[[ $(dpkg-deb -f "$deb" Package) == vkshade ]] || fail "Package is not vkshade"

root="$out/root"
dpkg -x "$deb" "$root"
[[ -x $root/usr/bin/vkshade && -f $root/usr/lib/vkshade/libvkshade_viewer.so ]] ||
    fail "the package lacks usr/bin/vkshade or usr/lib/vkshade/libvkshade_viewer.so"
mkdir -p "$out/cwd"
cd "$out/cwd"
"$root/usr/bin/vkshade" --frames 1 --scene sphere_coarse.json --out frames --quiet ||
    fail "capture from the unpacked package"
[[ -f frames/frame_0000.png && -f frames/capture.json ]] || fail "no frame or capture.json"

page="$root/usr/share/man/man1/vkshade.1"
man -l "$page" 2>/dev/null | grep -q "EXIT STATUS" || fail "man -l shows no EXIT STATUS"
check_completion "$root/usr/share/bash-completion/completions/vkshade" "$root/usr/bin/vkshade" || fail "completion"
echo "deb test passed: $(basename "$deb"), Depends: $depends"
