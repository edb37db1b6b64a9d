#!/usr/bin/env python3
"""--png FILE beside --svg (issue 23): every kind of figure rendered in-process
by librsvg.

Usage: png_checks.py DEXCUBE SCENARIO_DIR OUTDIR

Draws each kind of figure the command makes, at coarse accuracies, with
--svg and --png: the planar paving (pave), the sections of a largest-cube
solve (Orthoglide), the sweep, the design map, the comparison, the
comparison sweep, the sections with kappa, and Tsai's 3-UPU; then the sweep
with --png alone. Each PNG is read with matplotlib (python3-matplotlib): the
PNG signature, the SVG's width and height in pixels, mostly drawn on (not a
blank page), and for the pavings the SVG's inner-box colour on a good share
of it; and no SVG file where none was asked for.
"""
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.image
import numpy
import output_checks
from output_checks import check, finish

dexcube, scenarios, outdir = sys.argv[1:4]
os.makedirs(outdir, exist_ok=True)


def scenario(name):
    return os.path.join(scenarios, name)


def image(path):
    with open(path, "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{path}: the PNG signature")
    return matplotlib.image.imread(path)  # rows x columns x RGB(A), floats in [0, 1]


# name, command and arguments, least share of the pixels drawn on, least
# share in the inner colour (None: no paving drawn).
SMALL_MAP = ["--set", "sweep.axes[0].offsets={from = 0, to = 0.2, steps = 3}", "--set", "sweep.axes[1].values=[0.9, 1.1]"]
FIGURES = [
    ("paving", ["pave", scenario("uranesx.toml"), "--set", "task.accuracy=0.01"], 0.2, 0.05),
    ("sections", ["solve", scenario("orthoglide.toml"), "--set", "task.accuracy=0.01", "--figure-accuracy", "0.05"],
     0.2, 0.05),
    ("sweep", ["solve", scenario("uranesx-sweep.toml"), "--set", "task.accuracy=0.01"], 0.02, None),
    ("map", ["solve", scenario("uranesx-map.toml"), "--set", "task.accuracy=0.01"] + SMALL_MAP, 0.2, None),
    ("comparison", ["solve", scenario("paper-comparison.toml"), "--set", "task.accuracy=0.01",
                    "--set", "compare.pave_accuracy=0.05"], 0.2, 0.05),
    ("comparison-sweep", ["solve", scenario("paper-comparison-sweep.toml"), "--set", "task.accuracy=0.01",
                          "--set", "compare.pave_accuracy=0.1"], 0.02, None),
    ("kappa", ["solve", scenario("orthoglide-kappa.toml"), "--set", "task.accuracy=0.01", "--figure-accuracy", "0.05"],
     0.2, 0.03),
    ("tsai", ["solve", scenario("tsai-3upu.toml"), "--set", "task.accuracy=0.002", "--figure-accuracy", "0.01"],
     0.2, 0.03),
]

for name, args, least_drawn, least_inner in FIGURES:
    svg, png = os.path.join(outdir, name + ".svg"), os.path.join(outdir, name + ".png")
    output_checks.run(dexcube, args + ["--svg", svg, "--png", png])
    text = open(svg, encoding="utf-8").read()
    size = re.search(r'<svg [^>]*width="([0-9.]+)" height="([0-9.]+)"', text)
    pixels = image(png)
    check(size is not None and pixels.shape[:2] == (math.ceil(float(size.group(2))), math.ceil(float(size.group(1)))),
          f"{name}.png: {pixels.shape[:2]} pixels for the SVG's {size.groups() if size else None}")
    rgb = pixels[:, :, :3]
    drawn = numpy.mean(numpy.any(rgb < 0.98, axis=2))
    check(drawn > least_drawn, f"{name}.png: only {drawn:.3f} of the pixels drawn on")
    if least_inner is None:
        continue
    inner = re.search(r'class="inner" fill="(#[0-9a-f]{6})"', text)
    check(inner is not None, f"{name}.svg: no inner-box colour")
    if inner:
        want = numpy.array([int(inner.group(1)[i:i + 2], 16) / 255 for i in (1, 3, 5)])
        share = numpy.mean(numpy.all(numpy.abs(rgb - want) < 2 / 255, axis=2))
        check(share > least_inner, f"{name}.png: the inner colour {inner.group(1)} covers only {share:.3f} of the image")

png = os.path.join(outdir, "sweep-alone.png")
output_checks.run(dexcube, ["solve", scenario("uranesx-sweep.toml"), "--set", "task.accuracy=0.01", "--png", png])
pixels = image(png)
check(pixels.shape[0] > 200 and pixels.shape[1] > 300, f"sweep-alone.png: {pixels.shape[:2]} pixels")
check(not [f for f in os.listdir(outdir) if f.startswith("sweep-alone") and f.endswith(".svg")],
      "sweep: an SVG written without --svg")

finish("png", "png checks: " + ", ".join(f[0] for f in FIGURES) + " rendered by librsvg")
