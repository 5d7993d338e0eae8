#!/usr/bin/python3
"""Render-only frame time of vkshade against the plain OpenGL peer, alternating runs.

vkshade's render-only frame is (wall time of `--frames 600 --format none` minus that of
`--frames 60 --format none`) / 540: start-up, pipeline creation and the first frames cancel out.
The peer's is the median it prints for `gl_phong_peer --no-swap` (600 frames after 60 warm-up
frames, drawing into its window's back buffer with glFinish, no swap). Runs alternate (vkshade,
peer, vkshade, peer, ...) so both see the same load; the figure to quote is the ratio of medians.
Both also get a CPU time per frame (user + system of the process, by the same 600 − 60
subtraction), which other processes on a shared machine disturb far less than wall time.

  /usr/bin/python3 app/bench/render_vs_peer.py --rounds 7
  /usr/bin/python3 app/bench/render_vs_peer.py --variant "lp1=build/vkshade LP_NUM_THREADS=1"

The peer is built by ../shared/peers/build.sh (/tmp/gl_phong_peer). It needs an X server: this
script starts Xvfb on a free display unless DISPLAY is set, and runs the peer with
LIBGL_ALWAYS_SOFTWARE=1 (llvmpipe, the OpenGL twin of lavapipe). `--variant NAME=BINARY` adds
other vkshade builds or environments to the rotation (the levers in docs/bench.md were
measured this way).
"""
import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def uptime():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def timed(cmd, env):
    """Wall and CPU (user + system) seconds of one run, and its stdout."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    r = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, r.stdout


def vkshade_frame_ms(binary, size, env, out):
    """(wall, CPU) ms per frame: the 600-frame run minus the 60-frame run, over 540."""
    # The 600- and 60-frame runs are two captures: each gets its own folder (a folder holds one),
    # made fresh by the run, so every round does the same work.
    base = [binary, "--format", "none", "--quiet", "--size", size]
    for sub in ("long", "short"):
        shutil.rmtree(os.path.join(out, sub), ignore_errors=True)
    long_wall, long_cpu, _ = timed(base + ["--out", os.path.join(out, "long"), "--frames", "600"],
                                   env)
    short_wall, short_cpu, _ = timed(base + ["--out", os.path.join(out, "short"), "--frames", "60"],
                                     env)
    return ((long_wall - short_wall) / 540.0 * 1000.0, (long_cpu - short_cpu) / 540.0 * 1000.0)


def peer_frame_ms(peer, size, env):
    """(its printed median, CPU ms per frame by the same subtraction as vkshade's)."""
    _, long_cpu, text = timed([peer, "--no-swap", "--size", size, "--frames", "600"], env)
    _, short_cpu, _ = timed([peer, "--no-swap", "--size", size, "--frames", "60"], env)
    m = re.search(r"median ([0-9.]+)", text)
    if not m:
        sys.exit(f"render_vs_peer: unexpected peer output: {text!r}")
    return float(m.group(1)), (long_cpu - short_cpu) / 540.0 * 1000.0


def start_xvfb():
    for n in range(140, 200):
        if not os.path.exists(f"/tmp/.X11-unix/X{n}") and not os.path.exists(f"/tmp/.X{n}-lock"):
            proc = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1024x768x24"],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(1.0)
            return proc, f":{n}"
    sys.exit("render_vs_peer: no free X display")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vkshade", default="build/vkshade")
    ap.add_argument("--peer", default="/tmp/gl_phong_peer")
    ap.add_argument("--size", default="800x600")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--variant", action="append", default=[],
                    help="'NAME=BINARY [VAR=VALUE ...]': another build or setting in the rotation")
    ap.add_argument("--env", action="append", default=[], help="NAME=VALUE for every run")
    ap.add_argument("--no-peer", action="store_true", help="compare vkshade builds only")
    args = ap.parse_args()

    env = dict(os.environ)
    for e in args.env:
        k, v = e.split("=", 1)
        env[k] = v
    xvfb = None
    if not args.no_peer and "DISPLAY" not in env:
        xvfb, env["DISPLAY"] = start_xvfb()
    peer_env = dict(env, LIBGL_ALWAYS_SOFTWARE="1")
    binaries = [("vkshade", args.vkshade, {})]
    for v in args.variant:  # NAME=BINARY [VAR=VALUE ...]
        name, rest = v.split("=", 1)
        words = rest.split()
        binaries.append((name, words[0], dict(w.split("=", 1) for w in words[1:])))
    results = {name: [] for name, _, _ in binaries}
    results["peer"] = []
    out = tempfile.mkdtemp(prefix="vkshade-render-vs-peer-")
    load_before = uptime()
    try:
        for _ in range(args.rounds):
            for name, binary, extra in binaries:
                results[name].append(vkshade_frame_ms(binary, args.size, dict(env, **extra), out))
            if not args.no_peer:
                results["peer"].append(peer_frame_ms(args.peer, args.size, peer_env))
    finally:
        shutil.rmtree(out, ignore_errors=True)
        if xvfb is not None:
            xvfb.terminate()
            xvfb.wait()
    print(f"load average before {load_before}, after {uptime()}; {args.rounds} rounds, "
          f"{args.size}, env {' '.join(args.env) or '-'}")
    peer = statistics.median(v[0] for v in results["peer"]) if results["peer"] else None
    peer_cpu = statistics.median(v[1] for v in results["peer"]) if results["peer"] else None
    for name, values in results.items():
        if not values:
            continue
        wall = statistics.median(v[0] for v in values)
        cpu = statistics.median(v[1] for v in values)
        ratio = f" = {wall / peer:.2f}x the peer" if peer and name != "peer" else ""
        cpu_ratio = f" = {cpu / peer_cpu:.2f}x the peer's" if peer_cpu and name != "peer" else ""
        runs = " ".join(f"{v[0]:.3f}" for v in values)
        print(f"{name:>12}: {wall:.3f} ms per frame{ratio}; CPU {cpu:.3f} ms per frame"
              f"{cpu_ratio}  (runs: {runs})")


if __name__ == "__main__":
    main()
