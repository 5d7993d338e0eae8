#!/usr/bin/python3
"""Plots of `vkshade report`: reads DIR/report.json (and DIR/maps/*.npy) and writes the PNGs.

usage: report_plots.py DIR

Run by vkshade itself after it wrote the data; also runnable by hand to re-plot a report.
Needs matplotlib and numpy (Debian: python3-matplotlib, python3-numpy).
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display: the report runs headless
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

TARGET = 1.0 / 255.0
STYLE = {"phong": "-", "gouraud": "--"}
MARKER = {"phong": "o", "gouraud": "s"}
# The extra series at one shininess: (mode, lighting model) -> label, line style, marker, colour.
EXTRA = {("flat", "phong"): ("flat", "-.", "^", "C3"),
         ("phong", "blinn-phong"): ("blinn-phong per fragment", ":", "D", "C1")}


def model(case):
    """The case's reflection model (reports written before there was a choice: phong)."""
    return case.get("lighting", "phong")


def series(cases, mode, shininess, lighting="phong"):
    rows = [c for c in cases if c["mode"] == mode and c["shininess"] == shininess
            and model(c) == lighting]
    return sorted(rows, key=lambda c: c["rings"])


def colours(shininesses):
    cmap = plt.get_cmap("viridis")
    n = max(len(shininesses) - 1, 1)
    return {s: cmap(0.9 * i / n) for i, s in enumerate(shininesses)}


def target_line(ax):
    ax.axhline(TARGET, color="0.4", linestyle=":", linewidth=1)
    ax.annotate("RMSE 1/255", (1.0, TARGET), xycoords=("axes fraction", "data"),
                ha="right", va="bottom", fontsize=8, color="0.3")


def save(fig, out, name, dpi):
    """Writes `fig` to out/name and frees it (pyplot keeps every open figure)."""
    fig.savefig(os.path.join(out, name), dpi=dpi)
    plt.close(fig)


def median_gpu_ms(cases, mode):
    """{rings: median gpu_ms} over the shininess runs of `mode`.

    Each case's time is already the median of its frames; the runs at different shininess draw
    the same mesh over the same pixels (only the exponent differs), so they are repeats of one
    cost. Their median keeps one slow run (another process on the cores) from bending a curve
    back on itself at the coarse end, where all the times are within a millisecond.
    """
    by_rings = {}
    for c in cases:
        if c["mode"] == mode and model(c) == "phong":
            by_rings.setdefault(c["rings"], []).append(c["gpu_ms"])
    return {r: float(np.median(t)) for r, t in by_rings.items()}


def error_vs_time_figure(doc):
    cases, shin = doc["cases"], doc["config"]["shininess"]
    col = colours(shin)
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for mode in ("gouraud", "phong"):
        gpu_ms = median_gpu_ms(cases, mode)
        ends = []
        for s in shin:
            rows = series(cases, mode, s)
            ax.plot([gpu_ms[c["rings"]] for c in rows], [c["rmse"] for c in rows], STYLE[mode],
                    marker=MARKER[mode], color=col[s], markersize=4,
                    label=f"{mode}, shininess {s:g}")
            if rows:
                ends.append(rows[-1])
        if ends:
            # One label a mode: its curves end at one time (the median), and Phong's at one error.
            top = max(ends, key=lambda c: c["rmse"])
            ax.annotate(f"{mode}: {top['rings']} rings", (gpu_ms[top["rings"]], top["rmse"]),
                        fontsize=7, textcoords="offset points", xytext=(-4, 6), ha="right",
                        color="0.2")
    for (mode, lighting), (label, style, marker, colour) in EXTRA.items():
        for s in shin:
            rows = series(cases, mode, s, lighting)
            if rows:
                ax.plot([c["gpu_ms"] for c in rows], [c["rmse"] for c in rows], style,
                        marker=marker, color=colour, markersize=4,
                        label=f"{label}, shininess {s:g}")
    target_line(ax)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("GPU time per frame, ms (timestamp queries; median of the shininess runs, "
                  "each the median of its frames)", fontsize=9)
    ax.set_ylabel("RMSE against the exact sphere")
    cfg = doc["config"]
    ax.set_title(f"Error against cost: rings {cfg['rings'][0]}..{cfg['rings'][-1]}, "
                 f"{cfg['width']}x{cfg['height']}, {doc['device']['name']}", fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig


def plot_error_vs_time(doc, out):
    save(error_vs_time_figure(doc), out, "error_vs_gpu_time.png", 110)


def plot_error_vs_rings(doc, out):
    cases, shin = doc["cases"], doc["config"]["shininess"]
    col = colours(shin)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, key, label in ((axes[0], "rmse", "RMSE"), (axes[1], "max_abs", "max error")):
        for s in shin:
            for mode in ("gouraud", "phong"):
                rows = series(cases, mode, s)
                ax.plot([c["rings"] for c in rows], [c[key] for c in rows], STYLE[mode],
                        marker=MARKER[mode], color=col[s], markersize=4,
                        label=f"{mode}, shininess {s:g}")
        rings = np.array(sorted({c["rings"] for c in cases}), dtype=float)
        phong = series(cases, "phong", shin[0])
        anchor = phong[0][key] if phong else 1.0
        ax.plot(rings, anchor * (rings[0] / rings) ** 2, color="0.5", linewidth=3, alpha=0.35,
                label="h² (slope −2)")
        if key == "rmse":
            target_line(ax)
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("rings (segments = 2 × rings)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.25)
    axes[0].set_title("RMSE against tessellation", fontsize=10)
    axes[1].set_title("Largest per-pixel error (0.5 = the whole specular peak)", fontsize=10)
    axes[1].legend(fontsize=7, ncol=2)
    fig.tight_layout()
    save(fig, out, "error_vs_rings.png", 110)


def heat_maps_figure(doc, out):
    """The figure of doc's maps (read from out), or None without maps."""
    maps = doc.get("maps", [])
    if not maps:
        return None
    fig, axes = plt.subplots(2, len(maps), figsize=(3.4 * len(maps) + 1.0, 5.4), squeeze=False,
                             layout="constrained")
    norm = LogNorm(vmin=1e-5, vmax=1.0)
    image = None
    for i, m in enumerate(maps):
        err = np.load(os.path.join(out, m["error"]))
        rgb = plt.imread(os.path.join(out, m["image"]))
        axes[0][i].imshow(rgb)
        axes[0][i].set_title(f"{m['mode']}, rings {m['rings']}, shininess {m['shininess']:g}",
                             fontsize=9)
        masked = np.ma.masked_invalid(np.maximum(err, 1e-6))
        image = axes[1][i].imshow(masked, norm=norm, cmap="inferno")
        axes[1][i].set_facecolor("0.85")  # masked pixels: background and silhouette band
        finite = err[np.isfinite(err)]
        axes[1][i].set_title(f"max {finite.max():.3f}, RMSE {np.sqrt((finite**2).mean()):.1e}"
                             if finite.size else "no compared pixels", fontsize=8)
        for ax in (axes[0][i], axes[1][i]):
            ax.set_xticks([])
            ax.set_yticks([])
    # The bar is as tall as the error row; its label, on two short lines, fits inside it.
    bar = fig.colorbar(image, ax=axes[1].tolist())
    bar.set_label("|GPU − truth|, max over RGB\n(black: < 1e-5)", fontsize=8)
    fig.suptitle("Rendered image (top) and per-pixel error against the exact sphere (bottom; grey: "
                 "not compared)", fontsize=10)
    return fig


def plot_heat_maps(doc, out):
    fig = heat_maps_figure(doc, out)
    if fig is not None:
        save(fig, out, "heat_maps.png", 100)


def plot_normals(doc, out):
    rows = doc.get("normals", [])
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for w, c in (("unweighted", "C0"), ("area", "C1"), ("angle", "C2")):
        sel = sorted((r for r in rows if r["weighting"] == w), key=lambda r: r["rings"])
        ax.plot([r["rings"] for r in sel], [max(r["max_deg"], 1e-7) for r in sel], "-o",
                color=c, markersize=4, label=f"{w}: max")
        ax.plot([r["rings"] for r in sel], [max(r["mean_deg"], 1e-7) for r in sel], "--",
                color=c, label=f"{w}: mean")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("rings (segments = 2 × rings)")
    ax.set_ylabel("angle to the analytic normal, degrees")
    ax.set_title("Smooth vertex normals of the UV sphere", fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out, "normals.png", 110)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: report_plots.py DIR")
    out = sys.argv[1]
    with open(os.path.join(out, "report.json"), encoding="utf-8") as f:
        doc = json.load(f)
    plot_error_vs_time(doc, out)
    plot_error_vs_rings(doc, out)
    plot_heat_maps(doc, out)
    plot_normals(doc, out)


if __name__ == "__main__":
    main()
