#!/bin/bash
# tests/scale_out/gnu_parallel_test.sh VKSHADE WORK_DIR — GNU parallel (Debian's `parallel`) runs
# 4 shards of a capture into one shared folder (--shard auto/4: PARALLEL_SEQ), vkshade merge puts
# them together in place, and the result must equal a single run byte for byte.
set -euo pipefail
vkshade=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
fail() {
  echo "gnu_parallel_test: FAIL: $*" >&2
  exit 1
}
command -v parallel >/dev/null || fail "GNU parallel is not installed (cmake/install-deps.sh installs it)"
scene=(--frames 12 --size 64x48 --move-light)
rm -rf "$work"
mkdir -p "$work"
"$vkshade" "${scene[@]}" --quiet --out "$work/single" >/dev/null || fail "the single run failed"
# -N0: each of the 4 jobs gets no argument, only its PARALLEL_SEQ (1..4).
parallel --will-cite --jobs 2 -N0 --halt now,fail=1 \
  "$vkshade" "${scene[@]}" --quiet --shard auto/4 --out "$work/shared" ::: 1 2 3 4 \
  >"$work/parallel.log" 2>&1 || { cat "$work/parallel.log" >&2; fail "a parallel job failed"; }
for i in 0 1 2 3; do
  [ -f "$work/shared/shard-$i-of-4.json" ] || fail "PARALLEL_SEQ $((i + 1)) wrote no shard-$i-of-4.json"
done
"$vkshade" merge --out "$work/shared" "$work/shared" || fail "vkshade merge failed"
/usr/bin/python3 "$here/same_capture.py" "$work/single" "$work/shared" ||
  fail "the merged capture differs from the single run"
echo "gnu_parallel_test: PASS: 4 shards under GNU parallel equal the single run"
