#!/usr/bin/python3
"""Render-only frame time of vkshade against the plain OpenGL peer, alternating runs.

vkshade's render-only frame is (wall time of `--frames 600 --format none` minus that of
`--frames 60 --format none`) / 540: start-up, pipeline creation and the first frames cancel out.
The peer's is the median it prints for `gl_phong_peer --no-swap` (600 frames after 60 warm-up
frames, drawing into its window's back buffer with glFinish, no swap). Runs alternate (vkshade,
peer, vkshade, peer, ...) so both see the same load; the figure to quote is the ratio of medians.

  /usr/bin/python3 app/bench/render_vs_peer.py --rounds 7
  /usr/bin/python3 app/bench/render_vs_peer.py --variant "lp1=build/vkshade LP_NUM_THREADS=1"

The peer is built by ../shared/peers/build.sh (/tmp/gl_phong_peer). It needs an X server: this
script starts Xvfb on a free display unless DISPLAY is set, and runs the peer with
LIBGL_ALWAYS_SOFTWARE=1 (llvmpipe, the OpenGL twin of lavapipe). `--variant NAME=BINARY` adds
other vkshade builds or environments to the rotation (the levers in app/docs/bench.md were
measured this way).
"""
import argparse
import os
import re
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
    start = time.perf_counter()
    subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def vkshade_frame_ms(binary, size, env, out):
    base = [binary, "--format", "none", "--quiet", "--size", size, "--out", out]
    long_s = timed(base + ["--frames", "600"], env)
    short_s = timed(base + ["--frames", "60"], env)
    return (long_s - short_s) / 540.0 * 1000.0


def peer_frame_ms(peer, size, env):
    r = subprocess.run([peer, "--no-swap", "--size", size], env=env, check=True,
                       capture_output=True, text=True)
    m = re.search(r"median ([0-9.]+)", r.stdout)
    if not m:
        sys.exit(f"render_vs_peer: unexpected peer output: {r.stdout!r} {r.stderr!r}")
    return float(m.group(1))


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
    peer = statistics.median(results["peer"]) if results["peer"] else None
    for name, values in results.items():
        if not values:
            continue
        med = statistics.median(values)
        ratio = f", {med / peer:.2f}x the peer" if peer and name != "peer" else ""
        runs = " ".join(f"{v:.3f}" for v in values)
        print(f"{name:>12}: median {med:.3f} ms per frame{ratio}  (runs: {runs})")


if __name__ == "__main__":
    main()
