#!/usr/bin/env python3
"""--png FILE beside --svg (issue 23): the SVG rendered in-process by librsvg.

Usage: png_checks.py DEXCUBE PLANAR_SCENARIO SWEEP_SCENARIO OUTDIR

Paves PLANAR_SCENARIO with --svg and --png, and solves SWEEP_SCENARIO with
--png alone, then reads each PNG with matplotlib (python3-matplotlib):
a PNG of the SVG's width and height in pixels, mostly drawn on (not a
blank page), holding the SVG's inner-box colour for the paving; and no
SVG file where none was asked for.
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

dexcube, planar, sweep, outdir = sys.argv[1:5]
os.makedirs(outdir, exist_ok=True)


def run(args):
    output_checks.run(dexcube, args)


def image(path):
    with open(path, "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{path}: the PNG signature")
    return matplotlib.image.imread(path)  # rows x columns x RGB(A), floats in [0, 1]


svg, png = os.path.join(outdir, "pave.svg"), os.path.join(outdir, "pave.png")
run(["pave", planar, "--set", "task.accuracy=0.01", "--svg", svg, "--png", png])
text = open(svg, encoding="utf-8").read()
size = re.search(r'<svg [^>]*width="([0-9.]+)" height="([0-9.]+)"', text)
pixels = image(png)
check(size is not None and pixels.shape[:2] == (math.ceil(float(size.group(2))), math.ceil(float(size.group(1)))),
      f"pave.png: {pixels.shape[:2]} pixels for the SVG's {size.groups() if size else None}")
rgb = pixels[:, :, :3]
drawn = numpy.mean(numpy.any(rgb < 0.98, axis=2))
check(drawn > 0.2, f"pave.png: only {drawn:.3f} of the pixels drawn on")
inner = re.search(r'class="inner" fill="#([0-9a-f]{6})"', text)
check(inner is not None, "pave.svg: no inner-box colour")
if inner:
    want = numpy.array([int(inner.group(1)[i:i + 2], 16) / 255 for i in (0, 2, 4)])
    share = numpy.mean(numpy.all(numpy.abs(rgb - want) < 2 / 255, axis=2))
    check(share > 0.05, f"pave.png: the inner colour #{inner.group(1)} covers only {share:.3f} of the image")

png = os.path.join(outdir, "sweep.png")
run(["solve", sweep, "--set", "task.accuracy=0.01", "--png", png])
pixels = image(png)
check(pixels.shape[0] > 200 and pixels.shape[1] > 300, f"sweep.png: {pixels.shape[:2]} pixels")
drawn = numpy.mean(numpy.any(pixels[:, :, :3] < 0.98, axis=2))
check(drawn > 0.02, f"sweep.png: only {drawn:.3f} of the pixels drawn on")
check(not [f for f in os.listdir(outdir) if f.startswith("sweep") and f.endswith(".svg")],
      "sweep: an SVG written without --svg")

finish("png", "png checks: the paving and the sweep rendered by librsvg")
