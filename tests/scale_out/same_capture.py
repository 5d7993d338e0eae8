#!/usr/bin/python3
"""Checks that a merged capture equals a single run: usage: same_capture.py SINGLE_DIR MERGED_DIR

The frame files must be byte-identical and the same set; capture.json must be equal except what
differs from run to run (device, engine, run, summary, shards, and each frame's frame_ms / latency_ms / gpu_ms).
Exit 0 when they match; 1 with one line per difference otherwise.
"""
import json
import os
import sys

PER_RUN = ("device", "engine", "run", "summary", "shards")
PER_FRAME_TIMING = ("frame_ms", "latency_ms", "gpu_ms")


def frames(folder):
    return sorted(f for f in os.listdir(folder) if f.startswith("frame_"))


def comparable(path):
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    for key in PER_RUN:
        doc.pop(key, None)
    for record in doc.get("frames", []):
        for key in PER_FRAME_TIMING:
            record.pop(key, None)
    return doc


def main(single, merged):
    problems = []
    names = frames(single)
    if not names:
        problems.append(f"{single} holds no frames")
    if frames(merged) != names:
        problems.append(f"frame files differ: {names} vs {frames(merged)}")
    for name in names:
        with open(os.path.join(single, name), "rb") as a, \
                open(os.path.join(merged, name), "rb") as b:
            if a.read() != b.read():
                problems.append(f"{name} differs")
    a = comparable(os.path.join(single, "capture.json"))
    b = comparable(os.path.join(merged, "capture.json"))
    for key in sorted(set(a) | set(b)):
        if a.get(key) != b.get(key):
            problems.append(f"capture.json field {key!r} differs")
    for p in problems:
        print(f"same_capture: {p}", file=sys.stderr)
    if not problems:
        print(f"same_capture: {len(names)} frames and capture.json match")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
