#!/usr/bin/python3
"""Alternating A/B runs of whole commands: wall time, CPU time, page faults, peak RSS.

Each SPEC is "NAME|COMMAND|VAR=VALUE;VAR=VALUE" (the environment part may be empty). Every round
runs each spec once, in order, so all see the same load; the medians over the rounds are printed
with the load average before and after.

  /usr/bin/python3 app/bench/compare_runs.py --rounds 5 \\
      "plain|build/vkshade --frames 120 --quiet --out /tmp/a|" \\
      "tuned|build/vkshade --frames 120 --quiet --out /tmp/a|GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=67108864"

With --per-frame LONG,SHORT each command runs twice a round, with `--frames LONG` and with
`--frames SHORT` appended, and the figures are (LONG − SHORT) / (LONG − SHORT frames), in ms per
frame: start-up cancels out (the heavy-mesh figures in docs/bench.md).

Peak RSS is the child's ru_maxrss, which Linux counts from the fork, so it includes this script's
own (small) image; vkshade's own figure is capture.json's summary.peak_rss_mib.
"""
import argparse
import os
import statistics
import time


def run(cmd, env):
    pid = os.fork()
    if pid == 0:
        null = os.open("/dev/null", os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        os.execvpe(cmd[0], cmd, env)
    start = time.perf_counter()
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - start
    if not (os.WIFEXITED(status) and os.WEXITSTATUS(status) == 0):
        raise SystemExit(f"compare_runs: {' '.join(cmd)} failed ({status})")
    return {"wall": wall, "cpu": usage.ru_utime + usage.ru_stime, "sys": usage.ru_stime,
            "minflt": usage.ru_minflt, "rss": usage.ru_maxrss / 1024.0}


def load():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--per-frame", help="LONG,SHORT: report (LONG - SHORT) per frame")
    ap.add_argument("spec", nargs="+", help="NAME|COMMAND|VAR=VALUE;...")
    args = ap.parse_args()
    specs = []
    for s in args.spec:
        name, cmd, envs = s.split("|")
        extra = dict(kv.split("=", 1) for kv in envs.split(";") if kv)
        specs.append((name, cmd.split(), dict(os.environ, **extra)))
    frames = [int(x) for x in args.per_frame.split(",")] if args.per_frame else None
    results = {name: [] for name, _, _ in specs}
    before = load()
    for _ in range(args.rounds):
        for name, cmd, env in specs:
            if frames is None:
                results[name].append(run(cmd, env))
                continue
            a = run(cmd + ["--frames", str(frames[0])], env)
            b = run(cmd + ["--frames", str(frames[1])], env)
            n = frames[0] - frames[1]
            results[name].append({k: (a[k] - b[k]) / n * (1000.0 if k in ("wall", "cpu", "sys")
                                                          else 1.0) for k in a})
    unit = "ms per frame" if frames else "s"
    print(f"load average before {before}, after {load()}; {args.rounds} rounds")
    for name, runs in results.items():
        med = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
        walls = " ".join(f"{r['wall']:.3f}" for r in runs)
        print(f"{name:>14}: wall {med['wall']:.3f} {unit}, CPU {med['cpu']:.3f}, system "
              f"{med['sys']:.3f}, minor faults {med['minflt']:.0f}, peak RSS {med['rss']:.1f} MiB"
              f"  (walls: {walls})")


if __name__ == "__main__":
    main()
