#!/usr/bin/env python3
"""The paving figures of issue 23, read back from the SVG: refined around the
cube, and zoomed to the workspace (--view).

Usage: figure_checks.py DEXCUBE SCENARIO_DIR OUTDIR

1. `solve orthoglide.toml --svg` at the default figure accuracy (0.02): the
   boundary boxes near the cube are paved again at 0.005, so in each of the
   three sections the boundary boxes cover less than 0.3% of the cube's
   square (0.093%; 1.75% at 0.02 alone) and less than 1% of that square
   grown by two figure accuracies (0.61%; 4.39% at 0.02 alone). What is
   left lies along W's boundary, which passes between the cube's binding
   corner and its binding point, and beyond it: as much as paving
   everywhere at 0.005 leaves (0.093% and 0.61%).
2. `pave uranesx.toml` over a region of [-2, 2]^2: the x axis's ticks span
   the workspace (under 1.6 wide) by default and --view workspace, the
   region (at least 3.5 wide) with --view region.
"""
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import output_checks
from output_checks import check, finish

dexcube, scenarios, outdir = sys.argv[1:4]
os.makedirs(outdir, exist_ok=True)
NS = "{http://www.w3.org/2000/svg}"
# Every class a boundary box is drawn with (paving_svg.cpp, kKindStyles).
BOUNDARY = {"boundary", "conjunction", "psi_min", "psi_max", "reach", "joint_limit", "passive_limit", "kappa",
            "several"}


def rect(e):
    return [float(e.get(k)) for k in ("x", "y", "width", "height")]


def panels(path):
    """Per panel (its clip-path group): the cube's square and the boundary
    rectangles, in pixels."""
    out = []
    for g in ET.parse(path).getroot().iter(NS + "g"):
        if not g.get("clip-path"):
            continue
        cube = next((rect(e) for e in g.iter(NS + "rect") if e.get("class") == "cube"), None)
        boundary = [rect(r) for sub in g.iter(NS + "g") if sub.get("class") in BOUNDARY for r in sub.iter(NS + "rect")]
        out.append((g.get("clip-path"), cube, boundary))
    return out


def overlap(a, b):
    w = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    h = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    return max(w, 0.0) * max(h, 0.0)


# 1. Refined around the cube.
svg = os.path.join(outdir, "orthoglide.svg")
r = subprocess.run([dexcube, "solve", os.path.join(scenarios, "orthoglide.toml"), "--svg", svg, "--quiet"],
                   capture_output=True, text=True, encoding="utf-8")
check(r.returncode == 0, f"solve orthoglide.toml --svg: status {r.returncode}\n{r.stderr}")
check(re.search(r"figures: the \d+ boundary boxes near the cube paved again at accuracy 0\.005", r.stdout),
      "solve orthoglide.toml: no refinement near the cube reported:\n" + r.stdout)
edge = re.search(r"certified cube edge ([0-9.]+)", open(svg, encoding="utf-8").read())
check(edge is not None, "orthoglide.svg: no certified edge in the subtitle")
check("(0.005 near the cube)" in open(svg, encoding="utf-8").read(), "orthoglide.svg: the finer accuracy not said")
drawn = panels(svg)
check(len(drawn) == 3 and all(c is not None for _, c, _ in drawn), f"orthoglide.svg: {len(drawn)} panels with a cube")
for name, cube, boundary in drawn:
    if cube is None or edge is None:
        continue
    grow = 2 * 0.02 * cube[2] / float(edge.group(1))  # two figure accuracies, in pixels
    near = [cube[0] - grow, cube[1] - grow, cube[2] + 2 * grow, cube[3] + 2 * grow]
    for what, square, most in (("the cube's square", cube, 0.003), ("its neighbourhood", near, 0.01)):
        share = sum(overlap(b, square) for b in boundary) / (square[2] * square[3])
        check(share < most, f"orthoglide.svg {name}: boundary boxes cover {share:.4%} of {what}")

# 2. --view: the x ticks of the paving's panel.
def x_ticks(path):
    root = ET.parse(path).getroot()
    ticks = next(g for g in root.iter(NS + "g") if g.get("class") == "ticks")
    return [float(t.text) for t in ticks.iter(NS + "text") if t.get("text-anchor") == "middle"]


spans = {}
for view in (None, "workspace", "region"):
    path = os.path.join(outdir, f"uranesx-{view or 'default'}.svg")
    args = ["pave", os.path.join(scenarios, "uranesx.toml"), "--set", "task.accuracy=0.05",
            "--set", "task.region=[[-2, 2], [-2, 2]]", "--svg", path] + (["--view", view] if view else [])
    output_checks.run(dexcube, args)
    t = x_ticks(path)
    spans[view] = max(t) - min(t)
check(spans[None] == spans["workspace"], f"--view: the default is not workspace ({spans})")
check(spans["workspace"] < 1.6, f"--view workspace: x ticks span {spans['workspace']}, not the workspace")
check(spans["region"] >= 3.5, f"--view region: x ticks span {spans['region']}, not the region [-2, 2]")

finish("figure", "figure checks: the cube's neighbourhood decided, --view workspace and region")
