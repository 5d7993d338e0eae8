#!/bin/bash
# tests/scale_out/gnu_parallel_test.sh VKSHADE WORK_DIR FAULT_LAYER_HOME — GNU parallel (Debian's
# `parallel`) runs 4 shards of a capture into one shared folder (--shard auto/4: PARALLEL_SEQ).
# The job of shard 1 is SIGKILLed mid-way (killed_task.sh); merge refuses the folder; the same
# parallel command with --resume-failed reruns that job alone (its --resume continues the shard),
# vkshade merge puts the shards together in place, and the result must equal a single run byte
# for byte.
set -euo pipefail
vkshade=$1
work=$2
fault_home=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=tests/scale_out/killed_task.sh
source "$here/killed_task.sh"
fail() {
  echo "gnu_parallel_test: FAIL: $*" >&2
  exit 1
}
command -v parallel >/dev/null || fail "GNU parallel is not installed (cmake/install-deps.sh installs it)"
scene=(--frames 40 --size 64x48 --move-light) # 10 frames a shard (killed_task.sh)
rm -rf "$work"
mkdir -p "$work"
"$vkshade" "${scene[@]}" --quiet --out "$work/single" >/dev/null || fail "the single run failed"
slow_first_try "$work/vkshade" "$vkshade" "$fault_home" "$work/killed.pid" PARALLEL_SEQ 2
# -N0: each of the 4 jobs gets no argument, only its PARALLEL_SEQ (1..4). The joblog records
# which jobs failed, for --resume-failed.
run_parallel() {
  parallel --will-cite --jobs 2 -N0 --joblog "$work/jobs.log" "$@" \
    "$work/vkshade" "${scene[@]}" --quiet --shard auto/4 --resume --out "$work/shared" ::: 1 2 3 4
}
run_parallel >"$work/parallel.log" 2>&1 &
parallel_pid=$!
kill_when_written "$work/shared/frame_0010.png" "$work/killed.pid" # shard 1's first frame
if wait "$parallel_pid"; then
  fail "parallel exited 0 although the job of shard 1 was killed"
fi
expect_partial "$work/shared/shard-1-of-4.json"
if "$vkshade" merge --out "$work/shared" "$work/shared" 2>"$work/merge_refused.txt"; then
  fail "vkshade merge accepted a folder whose shard 1 was killed mid-way"
fi
grep -q "shard-1-of-4.json" "$work/merge_refused.txt" ||
  fail "merge's refusal does not name shard 1's record: $(cat "$work/merge_refused.txt")"
run_parallel --resume-failed >"$work/parallel_rerun.log" 2>&1 ||
  { cat "$work/parallel_rerun.log" >&2; fail "parallel --resume-failed failed"; }
reruns=$(awk 'NR > 1 { n[$1]++ } END { for (s in n) if (n[s] > 1) printf "%s ", s }' "$work/jobs.log")
[ "$reruns" = "2 " ] || fail "--resume-failed reran the jobs '$reruns', not job 2 alone"
for i in 0 1 2 3; do
  [ -f "$work/shared/shard-$i-of-4.json" ] || fail "PARALLEL_SEQ $((i + 1)) wrote no shard-$i-of-4.json"
done
"$vkshade" merge --out "$work/shared" "$work/shared" || fail "vkshade merge failed"
/usr/bin/python3 "$here/same_capture.py" "$work/single" "$work/shared" ||
  fail "the merged capture differs from the single run"
echo "gnu_parallel_test: PASS: 4 shards under GNU parallel, one killed and rerun, equal the single run"
