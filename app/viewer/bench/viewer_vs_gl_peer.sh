#!/usr/bin/env bash
# The viewer against a plain OpenGL program drawing the same scene (../shared/peers/gl_phong_peer,
# built by ../shared/peers/build.sh into /tmp), in one Xvfb server, runs alternating viewer, peer,
# viewer, peer... so both see the same load. Both draw without vsync: the viewer with the light
# moving (it would otherwise sleep), the peer as it always does (LIBGL_ALWAYS_SOFTWARE=1: llvmpipe,
# the OpenGL twin of lavapipe). Prints every run, then the medians as a Markdown table.
#
#   app/viewer/bench/viewer_vs_gl_peer.sh [ROUNDS=5] [FRAMES=600]
#
# Frame interval: the viewer's --quit-after summary (median of present-to-present intervals) and
# the peer's "ms per frame median" (its loop interval, glFinish and swap included). Peak RSS:
# /usr/bin/time's maximum resident set size (getrusage, the kernel's VmHWM at exit).
set -euo pipefail
rounds=${1:-5}
frames=${2:-600}
here=$(cd "$(dirname "$0")/../../.." && pwd)
viewer=${VKSHADE:-$here/build/vkshade}
peer=${GL_PHONG_PEER:-/tmp/gl_phong_peer}
[ -x "$peer" ] || { echo "build the peer first: ../shared/peers/build.sh" >&2; exit 2; }
export VK_ICD_FILENAMES=${VK_ICD_FILENAMES:-$(ls /usr/share/vulkan/icd.d/lvp_icd*.json | head -1)}

exec 3< <(Xvfb -displayfd 1 -screen 0 2560x1440x24 -nolisten tcp 2>/dev/null)
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
read -r display <&3
export DISPLAY=:$display
panel=299  # the panel's default width in pixels at content scale 1 (Xvfb's), panel.cpp

run_viewer() {  # SIZE (the 3D view) -> "ms rss_kb"
    local out
    out=$( { /usr/bin/time -f "rss %M" "$viewer" --vsync off --move-light --quit-after "$frames" \
             --size "$1" --out /tmp/vkshade_bench_shots; } 2>&1 )
    echo "$(sed -n 's/.*frame ms median \([0-9.]*\),.*/\1/p' <<<"$out") $(sed -n 's/^rss //p' <<<"$out")"
}
run_peer() {  # SIZE -> "ms rss_kb"
    local out
    out=$( { LIBGL_ALWAYS_SOFTWARE=1 /usr/bin/time -f "rss %M" "$peer" --size "$1" \
             --frames "$frames"; } 2>&1 )
    echo "$(sed -n 's/.*ms per frame median \([0-9.]*\),.*/\1/p' <<<"$out") $(sed -n 's/^rss //p' <<<"$out")"
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

echo "# $(date -u +%FT%TZ), $(nproc) cores, load: $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A v_ms v_rss p_ms p_rss
cases=("800x600" "1920x1080" "window800x600" "window1920x1080")
for r in $(seq "$rounds"); do
    for c in "${cases[@]}"; do
        size=$c
        peer_size=$c
        if [[ $c == window* ]]; then  # the whole window as large as the peer's: the view is what is left
            peer_size=${c#window}
            size="$((${peer_size%x*} - panel))x${peer_size#*x}"
        fi
        read -r ms rss < <(run_viewer "$size")
        v_ms[$c]+="$ms "; v_rss[$c]+="$rss "
        echo "round $r $c viewer: $ms ms, $rss KB"
        read -r ms rss < <(run_peer "$peer_size")
        p_ms[$c]+="$ms "; p_rss[$c]+="$rss "
        echo "round $r $c peer:   $ms ms, $rss KB"
    done
done
echo "# done, load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| case | viewer median ms | peer median ms | viewer / peer | viewer peak RSS MiB | peer peak RSS MiB |"
echo "|---|---:|---:|---:|---:|---:|"
for c in "${cases[@]}"; do
    vm=$(tr ' ' '\n' <<<"${v_ms[$c]}" | grep . | median)
    pm=$(tr ' ' '\n' <<<"${p_ms[$c]}" | grep . | median)
    vr=$(tr ' ' '\n' <<<"${v_rss[$c]}" | grep . | median)
    pr=$(tr ' ' '\n' <<<"${p_rss[$c]}" | grep . | median)
    label=$c
    case $c in
        800x600) label="800x600 view (1099x600 window)";;
        1920x1080) label="1920x1080 view (2219x1080 window)";;
        window800x600) label="800x600 window (501x600 view)";;
        window1920x1080) label="1920x1080 window (1621x1080 view)";;
    esac
    printf '| %s | %.2f | %.2f | %.2f | %.1f | %.1f |\n' "$label" "$vm" "$pm" \
        "$(awk -v a="$vm" -v b="$pm" 'BEGIN {print a / b}')" \
        "$(awk -v k="$vr" 'BEGIN {print k / 1024}')" "$(awk -v k="$pr" 'BEGIN {print k / 1024}')"
done
