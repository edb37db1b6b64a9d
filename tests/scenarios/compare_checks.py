#!/usr/bin/env python3
"""task.kind = "compare" end to end (issue 24).

Usage: compare_checks.py DEXCUBE COMPARE_SCENARIO OUTDIR ALONE_SCENARIO...

Runs the comparison with --json, --csv and --svg and checks that every
machine carries its fields as [lo, hi] brackets, that a row names a winner
exactly when that machine's bracket lies beyond every other's, that each
machine's edge and edge_upper equal those of `dexcube solve` of that
machine alone (ALONE_SCENARIO i, same accuracy), that the CSV read by
Python's csv module holds the JSON's numbers, that the SVG is well-formed
XML with one panel per machine, and that a planar machine's strokes over
the extruded cube are its strokes over the square plus the edge.
"""
import csv
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

dexcube, scenario, outdir, alone = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
os.makedirs(outdir, exist_ok=True)
out_json = os.path.join(outdir, "compare.json")
out_csv = os.path.join(outdir, "compare.csv")
out_svg = os.path.join(outdir, "compare.svg")
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


run = subprocess.run([dexcube, "solve", scenario, "--quiet", "--json", out_json, "--csv", out_csv, "--svg", out_svg],
                     capture_output=True, text=True)
if run.returncode != 0:
    sys.exit(f"compare run: status {run.returncode}\n{run.stderr}")
result = json.load(open(out_json))
check(result["task"] == "compare", "task is compare")
machines = result["machines"]
check(len(machines) == len(alone), f"{len(alone)} machines")

brackets = ["edge_over_L", "max_stroke_over_edge", "det_a_min", "det_b_min", "psi_margin_min"]
for i, m in enumerate(machines):
    check("name" in m and "preset" in m, f"machine {i}: name and preset")
    check(isinstance(m["edge"], float) and isinstance(m["edge_upper"], float), f"machine {i}: edge, edge_upper")
    check(m["edge"] <= m["edge_upper"], f"machine {i}: edge <= edge_upper")
    measure = "dextrous_area" if m["dimension"] == 2 else "dextrous_volume"
    for key in brackets + [measure] + [f"strokes.{k}" for k in range(3)]:
        value = m["strokes"][int(key[-1])] if key.startswith("strokes.") else m.get(key)
        check(isinstance(value, list) and len(value) == 2 and value[0] <= value[1],
              f"machine {i}: {key} is a bracket [lo, hi], got {value}")
    # The bracket of min |det| lies in [0, 1] (Hadamard), the margin's in [0, (psi_max - psi_min) / 2].
    for key in ("det_a_min", "det_b_min"):
        check(0.0 <= m[key][0] and m[key][1] <= 1.0, f"machine {i}: {key} in [0, 1]")
    if m["dimension"] == 2:
        for k in range(3):
            cube, square = m["strokes"][k], m["square_strokes"][k]
            check(cube[0] <= square[1] + m["edge"] and square[0] + m["edge"] <= cube[1],
                  f"machine {i}: stroke {k} over the cube {cube} is the square's {square} plus the edge {m['edge']}")

for row in result["rows"]:
    values = row["values"]
    larger = row["better"] == "larger"
    separated = None
    if all(v is not None for v in values) and not row["verdict"].startswith("not comparable"):
        for i, v in enumerate(values):
            others = [w for j, w in enumerate(values) if j != i]
            if all((v[0] > w[1]) if larger else (v[1] < w[0]) for w in others):
                separated = i
    if separated is None:
        check(row["winner"] is None, f"row {row['row']}: no winner when the brackets do not separate")
        check(row["verdict"] == "not separated" or row["verdict"].startswith("not comparable"),
              f"row {row['row']}: verdict {row['verdict']}")
    else:
        check(row["winner"] == machines[separated]["name"], f"row {row['row']}: winner {row['winner']}")

for i, path in enumerate(alone):
    solo = subprocess.run([dexcube, "solve", path, "--quiet", "--json", "-"], capture_output=True, text=True)
    if solo.returncode != 0:
        sys.exit(f"solve {path}: status {solo.returncode}\n{solo.stderr}")
    one = json.loads(solo.stdout)
    check(one["edge"] == machines[i]["edge"], f"machine {i}: edge {machines[i]['edge']} vs alone {one['edge']}")
    check(one["edge_upper"] == machines[i]["edge_upper"],
          f"machine {i}: edge_upper {machines[i]['edge_upper']} vs alone {one['edge_upper']}")
    check(one["center"] == machines[i]["center"], f"machine {i}: center")

with open(out_csv, newline="") as f:
    rows = list(csv.DictReader(f))
check(len(rows) == len(machines), "one CSV row per machine")
for i, (row, m) in enumerate(zip(rows, machines)):
    check(row["name"] == m["name"], f"CSV row {i}: name")
    check(float(row["edge"]) == m["edge"] and float(row["edge_upper"]) == m["edge_upper"], f"CSV row {i}: edges")
    for key in brackets:
        check([float(row[key + "_lo"]), float(row[key + "_hi"])] == m[key], f"CSV row {i}: {key}")

svg = ET.parse(out_svg).getroot()
texts = " ".join(t.text or "" for t in svg.iter("{http://www.w3.org/2000/svg}text"))
for m in machines:
    check(m["name"] in texts, f"SVG: a panel for {m['name']}")

if failures:
    sys.exit("compare checks failed:\n  " + "\n  ".join(failures))
print(f"compare checks: {len(machines)} machines, {len(result['rows'])} rows, all passed")
