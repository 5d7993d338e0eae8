#!/bin/bash
# tests/scale_out/measure_throughput.sh VKSHADE WORK_DIR [FRAMES] [ROUNDS] — the README's scale-out
# throughput table (not a test: ctest does not run it). For 1, 2 and 4 shards, alternating, ROUNDS
# times: GNU parallel starts the shards of one FRAMES-frame 800x600 capture at once into a shared
# folder, then vkshade merge merges it in place. Prints one line per run: shards, wall seconds of
# the shards, of the merge, frames/s overall, and the median per-shard rate from the records
# (frames / wall_s), with the load average before the run.
set -euo pipefail
vkshade=$1
work=$2
frames=${3:-480}
rounds=${4:-3}
scene=(--frames "$frames" --move-light --quiet)
now() { date +%s.%N; }
echo "shards  shards_s  merge_s  frames_per_s  per_shard_fps  load_1min"
for round in $(seq "$rounds"); do
  for n in 1 2 4; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    rm -rf "$work"
    t0=$(now)
    parallel --will-cite --jobs "$n" -N0 "$vkshade" "${scene[@]}" --shard "auto/$n" \
      --out "$work" ::: $(seq "$n") >/dev/null
    t1=$(now)
    "$vkshade" merge --out "$work" "$work" >/dev/null
    t2=$(now)
    /usr/bin/python3 - "$work" "$n" "$frames" "$t0" "$t1" "$t2" "$load" <<'PY'
import json, statistics, sys
work, n, frames, t0, t1, t2, load = sys.argv[1:]
n, frames, t0, t1, t2 = int(n), int(frames), float(t0), float(t1), float(t2)
rates = [s["summary"]["frames"] / s["summary"]["wall_s"]
         for s in json.load(open(f"{work}/capture.json"))["shards"]]
print(f"{n:6d}  {t1 - t0:8.2f}  {t2 - t1:7.2f}  {frames / (t2 - t0):12.1f}  "
      f"{statistics.median(rates):13.1f}  {load:>9}")
PY
  done
done
