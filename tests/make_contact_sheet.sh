#!/usr/bin/env bash
# Renders every sample scene in scenes/ with the project's binary, in Phong and in Gouraud, and
# tiles the images into app/docs/contact_sheet.png (ImageMagick's montage) for the README.
#   tests/make_contact_sheet.sh [BUILD_DIR]      (default: build)
# Each row holds two scenes, each as a Phong | Gouraud pair, 320x240 per image.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
bin=$build/vkshade
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

tiles=()
for scene in "$root"/scenes/*.json; do
  name=$(basename "$scene" .json)
  for shading in phong gouraud; do
    extra=()
    frames=1
    if [ "$name" = moving_light ]; then
      # Frame 0 (t = 0) has the light level with the cube's centre; show t = 3 s, light in front.
      extra=(--fps 1)
      frames=4
    fi
    out="$tmp/$name-$shading"
    "$bin" --scene "$scene" --shading "$shading" --size 320x240 --frames "$frames" --quiet \
      --out "$out" "${extra[@]}" > /dev/null
    cp "$(ls "$out"/frame_*.png | tail -1)" "$tmp/$name-$shading.png"
    tiles+=(-label "$name ($shading)" "$tmp/$name-$shading.png")
  done
done
montage "${tiles[@]}" -tile 4x -geometry +4+4 -background '#202020' -fill white -pointsize 14 \
  "$root/app/docs/contact_sheet.png"
echo "wrote $root/app/docs/contact_sheet.png"
