#!/usr/bin/env bash
# capture.sh WxH OUT.png [PEER FLAGS]: the OpenGL peer (../../../../shared/peers/gl_phong_peer.cpp, built by its
# build.sh) drawing the default scene on llvmpipe under Xvfb, grabbed with xwd and converted to an
# 8-bit RGB PNG by ImageMagick. How the peer_*.png beside this script were made (peer_sphere_*:
# with --sphere 32,64, the mesh of `vkshade --mesh sphere`).
set -euo pipefail
size=$1; out=$2; shift 2
peer=${PEER:-/tmp/gl_phong_peer}
w=${size%x*}; h=${size#*x}
fifo=$(mktemp -u); mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 $((w + 64))x$((h + 64))x24 -nolisten tcp 3>"$fifo" 2>/dev/null &
xvfb=$!
read -r display <"$fifo"; rm -f "$fifo"
export DISPLAY=:$display LIBGL_ALWAYS_SOFTWARE=1
"$peer" --size "$size" --frames 100000 --warmup 0 "$@" 2>/dev/null &
gl=$!
sleep 2
xwd -silent -name gl_phong_peer >"$out.xwd"
kill "$gl" "$xvfb"
wait "$gl" "$xvfb" 2>/dev/null || true
/usr/bin/convert "xwd:$out.xwd" -alpha off -strip "png24:$out"
rm -f "$out.xwd"
