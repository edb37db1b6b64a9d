#!/usr/bin/env python3
"""--obj, --obj FILE.ply and --vtk FILE.vtp: the inner boxes' closed surface (issue 23).

Usage: mesh_checks.py DEXCUBE PAVE_SCENARIO SOLVE_SCENARIO PLANAR_SCENARIO OUTDIR

Paves PAVE_SCENARIO once with --json, --vtk a.vtu and --obj a.obj (one
paving, three files), and checks the OBJ's "inner_union" as a solid:

- every polygon lies in an axis-aligned plane, with axis-aligned edges and
  no repeated corner;
- every edge (pair of vertex indices) belongs to exactly two polygons that
  traverse it in opposite directions (closed and consistently oriented);
- no vertex lies strictly inside an edge (no T-junctions);
- the enclosed volume, by the divergence theorem with F = (x, 0, 0), then
  (0, y, 0), then (0, 0, z), computed exactly in integers (the coordinates
  are doubles written with 17 digits, so read back exactly), is the same
  three times, equals exactly the sum of the inner hexahedra's volumes in
  the .vtu, and lies in the JSON's inner_volume_enclosure;
- at the centre of each polygon (all of them, or a sample of 1500), a point
  just inside lies in a closed inner box and a point just outside in no
  open one: the normals point outwards face by face, not only in total.

The same paving with --obj a.ply (read by this script and by VTK's PLY
reader) must hold the same polygons over the same points. A solve of
SOLVE_SCENARIO with --vtk a.vtp (read by VTK's XML reader) holds the same
surface as its --obj, plus the cube's six faces; a planar scenario's
surface is the inner squares extruded along z, closed as well.
"""
import json
import os
import random
import struct
import sys
from bisect import bisect_right
from fractions import Fraction

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import output_checks
from output_checks import check, finish

dexcube, pave_scenario, solve_scenario, planar_scenario, outdir = sys.argv[1:6]
os.makedirs(outdir, exist_ok=True)


def run(args):
    output_checks.run(dexcube, args)


def read_obj(path):
    """{object name: (vertices as float triples, polygons as 0-based index lists)}; indices are global."""
    vertices, objects, name = [], {}, ""
    with open(path, encoding="utf-8") as f:
        for line in f:
            tag, _, rest = line.partition(" ")
            if tag == "v":
                vertices.append(tuple(float(t) for t in rest.split()))
            elif tag == "o":
                name = rest.strip()
                objects[name] = []
            elif tag == "f":
                objects.setdefault(name, []).append([int(t) - 1 for t in rest.split()])
    return vertices, objects


def read_ply(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    check(header[1] == "format binary_little_endian 1.0", f"{path}: {header[1]}")
    nv = next(int(l.split()[2]) for l in header if l.startswith("element vertex"))
    nf = next(int(l.split()[2]) for l in header if l.startswith("element face"))
    count = next(l.split()[2] for l in header if l.startswith("property list"))
    pos = end
    vertices = [struct.unpack_from("<3d", data, pos + 24 * i) for i in range(nv)]
    pos += 24 * nv
    polygons = []
    for _ in range(nf):
        if count == "uchar":
            k = data[pos]
            pos += 1
        else:
            (k,) = struct.unpack_from("<I", data, pos)
            pos += 4
        polygons.append(list(struct.unpack_from(f"<{k}i", data, pos)))
        pos += 4 * k
    check(pos == len(data), f"{path}: {len(data) - pos} bytes after the faces")
    return vertices, polygons


def exact_scale(values):
    """The power of two D making every value an integer: doubles are dyadic."""
    d = 1
    for x in values:
        d = max(d, Fraction(x).denominator)
    return d


def solid_checks(what, vertices, polygons):
    """The closed-surface checks; returns the enclosed volume as a Fraction (None when not closed)."""
    used = sorted({i for p in polygons for i in p})
    ok = True
    planes = []
    for p in polygons:
        pts = [vertices[i] for i in p]
        constant = [k for k in range(3) if len({q[k] for q in pts}) == 1]
        if not check(len(p) >= 4 and len(set(p)) == len(p) and len(constant) == 1,
                     f"{what}: polygon {p} is not a planar axis-aligned polygon of 4 or more distinct corners"):
            return None
        for a, b in zip(pts, pts[1:] + pts[:1]):
            ok = ok and sum(1 for k in range(3) if a[k] != b[k]) == 1
        planes.append(constant[0])
    check(ok, f"{what}: an edge that is not axis-aligned")
    # Closed and oriented: each undirected edge once each way.
    edges = {}
    for p in polygons:
        for a, b in zip(p, p[1:] + p[:1]):
            edges.setdefault((min(a, b), max(a, b)), []).append((a, b))
    bad = [e for e, uses in edges.items() if len(uses) != 2 or uses[0] == uses[1]]
    if not check(not bad, f"{what}: {len(bad)} of {len(edges)} edges not shared by exactly two polygons "
                          f"in opposite directions, e.g. {bad[:3]}"):
        return None
    # No T-junctions: no vertex strictly inside an edge.
    lines = {}
    for i in used:
        v = vertices[i]
        for k in range(3):
            lines.setdefault((k, v[(k + 1) % 3], v[(k + 2) % 3]), []).append(v[k])
    for l in lines.values():
        l.sort()
    t_junctions = 0
    for a, b in edges:
        p, q = vertices[a], vertices[b]
        k = next(k for k in range(3) if p[k] != q[k])
        l = lines[(k, p[(k + 1) % 3], p[(k + 2) % 3])]
        lo, hi = min(p[k], q[k]), max(p[k], q[k])
        j = bisect_right(l, lo)
        t_junctions += j < len(l) and l[j] < hi
    check(t_junctions == 0, f"{what}: {t_junctions} edges with a vertex inside them")
    # Divergence theorem along each axis, exactly: for F = x e_a the flux
    # through a polygon in the plane x_a = c is c times its signed area
    # projected on the other two axes (shoelace, (a+1, a+2) right-handed).
    d = exact_scale(x for i in used for x in vertices[i])
    ints = {i: tuple(int(Fraction(x) * d) for x in vertices[i]) for i in used}
    flux = [0, 0, 0]
    for p, a in zip(polygons, planes):
        u, w = (a + 1) % 3, (a + 2) % 3
        pts = [ints[i] for i in p]
        twice_area = sum(s[u] * t[w] - t[u] * s[w] for s, t in zip(pts, pts[1:] + pts[:1]))
        flux[a] += pts[0][a] * twice_area
    check(flux[0] == flux[1] == flux[2], f"{what}: the fluxes along x, y, z differ: {flux}")
    volume = Fraction(flux[0], 2 * d ** 3)
    check(volume > 0, f"{what}: enclosed volume {float(volume)} not positive")
    return volume


def read_vtu_boxes(path, verdict):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    values = vtk_to_numpy(grid.GetCellData().GetArray("verdict"))
    boxes = [grid.GetCell(i).GetBounds() for i in range(grid.GetNumberOfCells()) if values[i] == verdict]
    return np.array(boxes, dtype=np.float64).reshape(-1, 6)


def exact_volume(boxes):
    return sum((Fraction(b[1]) - Fraction(b[0])) * (Fraction(b[3]) - Fraction(b[2])) * (Fraction(b[5]) - Fraction(b[4]))
               for b in boxes.tolist())


def normals_outward(what, vertices, polygons, boxes, sample=1500):
    """Just inside each polygon's centre: an inner box; just outside: none."""
    lo, hi = boxes[:, 0::2], boxes[:, 1::2]
    span = float(np.max(hi - lo))
    chosen = polygons if len(polygons) <= sample else random.Random(23).sample(polygons, sample)
    inside, outside = [], []
    for p in chosen:
        pts = np.array([vertices[i] for i in p])
        a = int(np.flatnonzero(np.ptp(pts, axis=0) == 0)[0])
        centre = (pts.min(axis=0) + pts.max(axis=0)) / 2
        # The outward normal's sign along a: the shoelace area's.
        u, w = (a + 1) % 3, (a + 2) % 3
        twice_area = np.sum(pts[:, u] * np.roll(pts[:, w], -1) - np.roll(pts[:, u], -1) * pts[:, w])
        step = np.zeros(3)
        step[a] = np.sign(twice_area) * span * 1e-9
        inside.append(centre - step)
        outside.append(centre + step)
    bad = 0
    for chunk in range(0, len(chosen), 64):
        pin = np.array(inside[chunk:chunk + 64])[:, None, :]
        pout = np.array(outside[chunk:chunk + 64])[:, None, :]
        in_closed = np.all((lo <= pin) & (pin <= hi), axis=2).any(axis=1)
        out_open = np.all((lo < pout) & (pout < hi), axis=2).any(axis=1)
        bad += int(np.sum(~in_closed | out_open))
    check(bad == 0, f"{what}: {bad} of {len(chosen)} polygons not between an inner box and the outside")


def inner_object(path):
    vertices, objects = read_obj(path)
    check("inner_union" in objects, f"{path}: no inner_union object ({list(objects)})")
    return vertices, objects


# The shipped Orthoglide paving: one run, three files.
pave_json, vtu, obj, ply = (os.path.join(outdir, "pave." + e) for e in ("json", "vtu", "obj", "ply"))
run(["pave", pave_scenario, "--json", pave_json, "--vtk", vtu, "--obj", obj])
result = json.load(open(pave_json, encoding="utf-8"))
vertices, objects = inner_object(obj)
check(list(objects) == ["inner_union"], f"pave.obj: objects {list(objects)}, no cube in a pave")
polygons = objects.get("inner_union", [])
volume = solid_checks("pave.obj", vertices, polygons)
inner = read_vtu_boxes(vtu, 1)
check(len(inner) == result["boxes"]["inner"], f"pave.vtu: {len(inner)} inner boxes, the JSON {result['boxes']}")
if volume is not None:
    boxes_volume = exact_volume(inner)
    check(volume == boxes_volume, f"pave.obj: volume {float(volume)!r} != the inner boxes' {float(boxes_volume)!r}")
    lo, hi = result["inner_volume_enclosure"]
    check(Fraction(lo) <= volume <= Fraction(hi), f"pave.obj: volume {float(volume)!r} outside [{lo!r}, {hi!r}]")
normals_outward("pave.obj", vertices, polygons, inner)
print(f"pave.obj: {len(vertices)} vertices, {len(polygons)} polygons "
      f"(up to {max(map(len, polygons))} corners), {result['boxes']['inner']} inner boxes, "
      f"volume {float(volume or 0):.17g}")

run(["pave", pave_scenario, "--obj", ply])
ply_vertices, ply_polygons = read_ply(ply)
check(ply_vertices == vertices, "pave.ply: not the OBJ's vertices")
check(ply_polygons == polygons, "pave.ply: not the OBJ's polygons")
reader = vtk.vtkPLYReader()
reader.SetFileName(ply)
reader.Update()
check(reader.GetOutput().GetNumberOfPolys() == len(polygons),
      f"pave.ply: VTK reads {reader.GetOutput().GetNumberOfPolys()} polygons, not {len(polygons)}")

# A solve: the cube beside the surface, in the OBJ and in the .vtp.
solve_obj, vtp = os.path.join(outdir, "solve.obj"), os.path.join(outdir, "solve.vtp")
args = ["solve", solve_scenario, "--set", "task.accuracy=0.01", "--figure-accuracy", "0.05"]
run(args + ["--obj", solve_obj])
run(args + ["--vtk", vtp])
vertices, objects = inner_object(solve_obj)
check(list(objects) == ["cube", "inner_union"], f"solve.obj: objects {list(objects)}")
cube_volume = solid_checks("solve.obj cube", vertices, objects.get("cube", []))
volume = solid_checks("solve.obj", vertices, objects.get("inner_union", []))
reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(vtp)
reader.Update()
poly = reader.GetOutput()
part = vtk_to_numpy(poly.GetCellData().GetArray("part"))
points = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
vtp_polygons = []
for i in range(poly.GetNumberOfCells()):
    ids = poly.GetCell(i).GetPointIds()
    vtp_polygons.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
surface = [p for p, k in zip(vtp_polygons, part) if k == 1]
cube = [p for p, k in zip(vtp_polygons, part) if k == 3]
check(len(cube) == 6 and len(surface) + 6 == len(vtp_polygons), f"solve.vtp: parts {sorted(set(part.tolist()))}")
vtp_vertices = [tuple(p) for p in points.tolist()]
check(solid_checks("solve.vtp", vtp_vertices, surface) == volume, "solve.vtp: not the OBJ's volume")
check(solid_checks("solve.vtp cube", vtp_vertices, cube) == cube_volume, "solve.vtp: not the OBJ's cube")
obj_surface = {tuple(vertices[i] for i in p) for p in objects.get("inner_union", [])}
check({tuple(vtp_vertices[i] for i in p) for p in surface} == obj_surface, "solve.vtp: not the OBJ's polygons")

# A planar machine: the inner squares extruded, closed all the same.
planar_obj, planar_vtu = os.path.join(outdir, "planar.obj"), os.path.join(outdir, "planar.vtu")
run(["pave", planar_scenario, "--set", "task.accuracy=0.05", "--obj", planar_obj, "--vtk", planar_vtu])
vertices, objects = inner_object(planar_obj)
polygons = objects.get("inner_union", [])
volume = solid_checks("planar.obj", vertices, polygons)
inner = read_vtu_boxes(planar_vtu, 1)
check(volume == exact_volume(inner), "planar.obj: not the extruded inner squares' volume")
check(all(v[2] >= 0 for v in vertices), "planar.obj: squares extruded from z = 0")
normals_outward("planar.obj", vertices, polygons, inner)

finish("mesh", "mesh checks: pave .obj/.ply, solve .obj/.vtp and planar .obj closed, oriented, exact volumes")
