#!/usr/bin/env bash
# Renders each classic mistake (--mistake) beside the correct image of the same scene, the scenes
# of tests/support/mistake_scenes.h at 240x180, and tiles them into app/docs/mistakes.png
# (ImageMagick's montage) for docs/compare.md.
#   tests/make_mistake_sheet.sh [BUILD_DIR]      (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
bin=$build/vkshade
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

sphere() {  # rings segments light
  echo "--mesh sphere --sphere-rings $1 --sphere-segments $2 --light-pos $3 --no-lamp" \
       "--camera-pos 0.6,0.9,2.8"
}
side=$(sphere 12 24 1.5,1.2,0.3)
declare -A scene=(
  [model-matrix-normals]="$side --scale 1.6,0.6,1"
  [no-renormalize]="$(sphere 6 8 1.5,1.2,0.3)"
  [unclamped-diffuse]="$side"
  [specular-behind]="$(sphere 12 24 -0.4,0.3,-2) --shininess 4"
  [reflect-sign]="$side --shininess 4"
  [gouraud-specular-only-vertices]="$(sphere 8 12 1.5,1.2,0.3) --shininess 8"
  [gamma-twice]="$side"
  [view-space-mix]="$side"
)
order=(model-matrix-normals no-renormalize unclamped-diffuse specular-behind reflect-sign
       gouraud-specular-only-vertices gamma-twice view-space-mix)

tiles=()
for mistake in "${order[@]}"; do
  for m in none "$mistake"; do
    out="$tmp/$mistake-$m"
    # shellcheck disable=SC2086  # the scene is a list of flags
    "$bin" --frames 1 --quiet --size 240x180 ${scene[$mistake]} --mistake "$m" --out "$out" \
      > /dev/null
    label=$([ "$m" = none ] && echo "correct" || echo "$m")
    tiles+=(-label "$label" "$out/frame_0000.png")
  done
done
montage "${tiles[@]}" -tile 4x -geometry +4+4 -background '#202020' -fill white -font DejaVu-Sans -pointsize 14 \
  "$root/app/docs/mistakes.png"
echo "wrote $root/app/docs/mistakes.png"
