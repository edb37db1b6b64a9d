#!/usr/bin/env python3
"""--vtk FILE.vtu read by VTK itself (issue 23).

Usage: vtu_checks.py DEXCUBE PAVE_SCENARIO SOLVE_SCENARIO PLANAR_SCENARIO OUTDIR

Paves PAVE_SCENARIO with --json and --vtk a.vtu, and again with --vtk a.vtk
(the legacy ASCII writer), and opens both with Debian's python3-vtk9:
the XML file must read without an error, hold one hexahedron per inner,
boundary and outer box with the JSON's counts in its "verdict" field,
inner boxes whose volumes add up to the JSON's inner volume, a "width"
that is each box's largest side, and the very boxes the legacy file holds.
A solve of SOLVE_SCENARIO adds the certified cube as a cell of its own,
and a planar scenario's squares are extruded along z.
"""
import json
import os
import sys

import vtk
from vtk.util.numpy_support import vtk_to_numpy
import output_checks
from output_checks import check, finish

dexcube, pave_scenario, solve_scenario, planar_scenario, outdir = sys.argv[1:6]
os.makedirs(outdir, exist_ok=True)


def run(args):
    output_checks.run(dexcube, args)


class Errors:
    """VTK reports a malformed file as an ErrorEvent, not an exception."""

    def __init__(self, algorithm):
        self.messages = []
        algorithm.AddObserver("ErrorEvent", lambda obj, event: self.messages.append(event))


def read(path, legacy=False):
    reader = vtk.vtkUnstructuredGridReader() if legacy else vtk.vtkXMLUnstructuredGridReader()
    errors = Errors(reader)
    reader.SetFileName(path)
    reader.Update()
    check(not errors.messages, f"{path}: VTK reported errors")
    return reader.GetOutput()


def cells(grid, field):
    """Per cell its bounds (xmin, xmax, ymin, ymax, zmin, zmax), its type and the field's value."""
    out = []
    values = vtk_to_numpy(grid.GetCellData().GetArray(field))
    for i in range(grid.GetNumberOfCells()):
        out.append((grid.GetCell(i).GetBounds(), grid.GetCellType(i), int(values[i])))
    return out


# A pave: every box, counted and measured.
pave_json = os.path.join(outdir, "pave.json")
vtu = os.path.join(outdir, "pave.vtu")
legacy = os.path.join(outdir, "pave.vtk")
run(["pave", pave_scenario, "--set", "task.accuracy=0.05", "--json", pave_json, "--vtk", vtu])
run(["pave", pave_scenario, "--set", "task.accuracy=0.05", "--vtk", legacy])
result = json.load(open(pave_json, encoding="utf-8"))
boxes = result["boxes"]
grid = read(vtu)
check(grid.GetNumberOfCells() == boxes["inner"] + boxes["boundary"] + boxes["outer"],
      f"pave.vtu: {grid.GetNumberOfCells()} cells for {boxes}")
xml = cells(grid, "verdict")
widths = vtk_to_numpy(grid.GetCellData().GetArray("width"))
count = {v: sum(1 for _, _, k in xml if k == v) for v in (0, 1, 2, 3)}
check(count == {1: boxes["inner"], 2: boxes["boundary"], 0: boxes["outer"], 3: 0}, f"pave.vtu: verdicts {count}")
check(all(t == vtk.VTK_HEXAHEDRON for _, t, _ in xml), "pave.vtu: every cell a hexahedron")
inner = 0.0
for (x0, x1, y0, y1, z0, z1), _, v in xml:
    if v == 1:
        inner += (x1 - x0) * (y1 - y0) * (z1 - z0)
lo, hi = result["inner_volume_enclosure"]
# The exact sum lies in the enclosure; Python's sum of the products is
# within a few ulps per box of it.
slack = 1e-12 * boxes["inner"] * hi
check(lo - slack <= inner <= hi + slack, f"pave.vtu: inner volume {inner!r} outside [{lo!r}, {hi!r}]")
check(all(w == max(b[1] - b[0], b[3] - b[2], b[5] - b[4]) for (b, _, _), w in zip(xml, widths)),
      "pave.vtu: width is each box's largest side")
# Issue 23's goal, kept: the XML file (with the outer boxes too) at most
# an eighth of the legacy ASCII file (inner and boundary boxes only).
check(b'compressor="vtkLZMADataCompressor"' in open(vtu, "rb").read(4000), "pave.vtu: not LZMA-compressed")
check(8 * os.path.getsize(vtu) <= os.path.getsize(legacy),
      f"pave.vtu: {os.path.getsize(vtu)} bytes, more than 1/8 of the legacy file's {os.path.getsize(legacy)}")
# The criterion at each box's centre, a guide beside the proof: an inner
# box's centre is dextrous (margin >= 0), an outer box's is not (<= 0), up
# to double-precision rounding; "binding" names the least term (1..5), and
# on a machine with no joint limit and no kappa it is psi_min, psi_max or
# the reach.
margins = vtk_to_numpy(grid.GetCellData().GetArray("margin"))
binding = vtk_to_numpy(grid.GetCellData().GetArray("binding"))
verdicts = [v for _, _, v in xml]
check(all(m >= -1e-9 for m, v in zip(margins, verdicts) if v == 1), "pave.vtu: an inner box's centre has margin < 0")
check(all(m <= 1e-9 for m, v in zip(margins, verdicts) if v == 0), "pave.vtu: an outer box's centre has margin > 0")
check(set(int(b) for b in binding) <= {1, 2, 5} and {1, 2} <= set(int(b) for b in binding),
      f"pave.vtu: binding codes {sorted(set(int(b) for b in binding))}")
check(b"binding: which term it is" in open(vtu, "rb").read(2000), "pave.vtu: the comment naming the binding codes")
old = read(legacy, legacy=True)
old_cells = cells(old, "kind")
check(sorted((b, k) for b, _, k in old_cells) == sorted((b, k) for b, _, k in xml if k != 0),
      "pave.vtu: the inner and boundary boxes are the legacy file's")

# A solve: the figure's paving and the certified cube.
solve_json = os.path.join(outdir, "solve.json")
vtu = os.path.join(outdir, "solve.vtu")
run(["solve", solve_scenario, "--set", "task.accuracy=0.01", "--figure-accuracy", "0.1", "--json", solve_json,
     "--vtk", vtu])
result = json.load(open(solve_json, encoding="utf-8"))
solve_grid = read(vtu)
cube = [(b, v) for b, _, v in cells(solve_grid, "verdict") if v == 3]
cube_margin = [m for m, v in zip(vtk_to_numpy(solve_grid.GetCellData().GetArray("margin")),
                                 vtk_to_numpy(solve_grid.GetCellData().GetArray("verdict"))) if v == 3]
check(len(cube_margin) == 1 and cube_margin[0] != cube_margin[0], f"solve.vtu: the cube's margin {cube_margin}, not NaN")
check(len(cube) == 1, f"solve.vtu: {len(cube)} cube cells")
if cube:
    c, e = result["center"], result["edge"]
    want = (c[0] - e / 2, c[0] + e / 2, c[1] - e / 2, c[1] + e / 2, c[2] - e / 2, c[2] + e / 2)
    check(all(abs(a - b) <= 1e-15 for a, b in zip(cube[0][0], want)), f"solve.vtu: cube {cube[0][0]} vs {want}")

# A planar machine: squares extruded along z, from 0.
vtu = os.path.join(outdir, "planar.vtu")
planar_json = os.path.join(outdir, "planar.json")
run(["pave", planar_scenario, "--set", "task.accuracy=0.05", "--json", planar_json, "--vtk", vtu])
boxes = json.load(open(planar_json, encoding="utf-8"))["boxes"]
planar = cells(read(vtu), "verdict")
check(len(planar) == boxes["inner"] + boxes["boundary"] + boxes["outer"], f"planar.vtu: {len(planar)} cells")
check(all(b[4] == 0.0 and b[5] > 0 for b, _, _ in planar), "planar.vtu: every square extruded from z = 0")

finish("vtu", "vtu checks: pave, solve and planar .vtu files read by VTK")
