#!/usr/bin/python3
"""tests/accuracy/test_report_plots.py — the report's figures, from a made-up report.json.

usage: test_report_plots.py PATH/report_plots.py

The error-against-time figure plots one time per (mode, rings), the median of its shininess runs,
so one slow run cannot bend a curve back; it labels each mode's fine end once, and no two of its
labels overlap. The heat maps' colour-bar label lies inside the figure (it was clipped at both
ends).
"""
import importlib.util
import itertools
import os
import sys
import tempfile
import unittest

import numpy as np

RINGS = [8, 16, 32, 64]
SHININESS = [8.0, 32.0, 128.0, 512.0]


def load_plots(path):
    spec = importlib.util.spec_from_file_location("report_plots", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def made_up_doc():
    """Times that grow with the triangles, except one slow run a ring count (at a different
    shininess each time) that would send a per-run curve back on itself. Phong's errors are the
    same at every shininess, as the measured ones nearly are, so its curves end on one point."""
    cases = []
    for mode, (i, rings), s in itertools.product(("phong", "gouraud"), enumerate(RINGS),
                                                SHININESS):
        gpu_ms = 3.0 + 0.001 * rings * rings * (1.5 if mode == "phong" else 1.0)
        if s == SHININESS[i]:
            gpu_ms += 5.0  # slower than the next ring count's time
        rmse = 0.5 / rings ** 2 if mode == "phong" else s ** 0.25 / rings ** 2
        cases.append({"mode": mode, "rings": rings, "shininess": s, "gpu_ms": gpu_ms,
                      "rmse": rmse, "triangles": 4 * rings * rings})
    return {"cases": cases, "device": {"name": "made-up device"},
            "config": {"shininess": SHININESS, "rings": RINGS, "width": 800, "height": 600}}


def extents(fig, texts):
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    return [t.get_window_extent(renderer) for t in texts]


class ErrorVsTime(unittest.TestCase):
    def setUp(self):
        self.fig = PLOTS.error_vs_time_figure(made_up_doc())
        self.ax = self.fig.axes[0]

    def tearDown(self):
        PLOTS.plt.close(self.fig)

    def test_each_curve_is_monotone_in_triangles_after_the_median(self):
        curves = [line for line in self.ax.get_lines() if line.get_label().startswith(
            ("phong,", "gouraud,"))]
        self.assertEqual(len(curves), 8)
        for line in curves:
            x = list(line.get_xdata())
            self.assertEqual(len(x), len(RINGS), line.get_label())
            self.assertEqual(x, sorted(x), f"{line.get_label()} goes back: {x}")

    def test_a_modes_curves_share_their_times(self):
        for mode in ("phong", "gouraud"):
            xs = {tuple(line.get_xdata()) for line in self.ax.get_lines()
                  if line.get_label().startswith(mode + ",")}
            self.assertEqual(len(xs), 1, f"{mode}: {xs}")

    def test_each_modes_end_is_labelled_once_and_no_labels_overlap(self):
        labels = [t for t in self.ax.texts if "rings" in t.get_text()]
        self.assertEqual(sorted(t.get_text() for t in labels),
                         ["gouraud: 64 rings", "phong: 64 rings"])
        boxes = extents(self.fig, self.ax.texts)
        for (a, ta), (b, tb) in itertools.combinations(zip(boxes, self.ax.texts), 2):
            self.assertFalse(a.overlaps(b), f"'{ta.get_text()}' over '{tb.get_text()}'")


class ExtraSeries(unittest.TestCase):
    """Flat shading and Blinn-Phong per fragment are series of their own, at one shininess: they
    neither join the Phong curves (Blinn-Phong's cases are per-fragment too) nor move their
    times."""

    def test_flat_and_blinn_phong_are_their_own_curves(self):
        doc = made_up_doc()
        for mode, lighting, rmse in (("flat", "phong", 0.5), ("phong", "blinn-phong", 0.01)):
            for rings in RINGS:
                doc["cases"].append({"mode": mode, "lighting": lighting, "rings": rings,
                                     "shininess": 32.0, "gpu_ms": 100.0 + rings,
                                     "rmse": rmse / rings, "triangles": 4 * rings * rings})
        fig = PLOTS.error_vs_time_figure(doc)
        lines = {line.get_label(): line for line in fig.axes[0].get_lines()}
        self.assertIn("flat, shininess 32", lines)
        self.assertIn("blinn-phong per fragment, shininess 32", lines)
        self.assertEqual(list(lines["flat, shininess 32"].get_xdata()),
                         [100.0 + r for r in RINGS])
        phong = lines["phong, shininess 32"]
        self.assertEqual(len(phong.get_xdata()), len(RINGS), "no Blinn-Phong case among Phong's")
        self.assertTrue(all(x < 100.0 for x in phong.get_xdata()), "Phong's times are its own")
        PLOTS.plt.close(fig)


class HeatMaps(unittest.TestCase):
    def test_the_colour_bar_label_is_inside_the_figure(self):
        with tempfile.TemporaryDirectory() as out:
            maps = []
            for i, mode in enumerate(("gouraud", "phong", "gouraud", "phong")):
                err = np.full((60, 80), 1e-3, dtype=np.float32)
                err[:5, :] = np.nan
                np.save(os.path.join(out, f"e{i}.npy"), err)
                PLOTS.plt.imsave(os.path.join(out, f"i{i}.png"), np.zeros((60, 80, 3)))
                maps.append({"mode": mode, "rings": 16, "shininess": 32.0,
                             "error": f"e{i}.npy", "image": f"i{i}.png"})
            fig = PLOTS.heat_maps_figure({"maps": maps}, out)
            label = fig.axes[-1].yaxis.label
            self.assertIn("GPU", label.get_text())
            box, = extents(fig, [label])
            whole = fig.bbox
            self.assertGreaterEqual(box.y0, whole.y0, "clipped at the bottom")
            self.assertLessEqual(box.y1, whole.y1, "clipped at the top")
            self.assertLessEqual(box.x1, whole.x1, "clipped at the right")
            PLOTS.plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: test_report_plots.py PATH/report_plots.py")
    PLOTS = load_plots(sys.argv.pop(1))
    unittest.main()
