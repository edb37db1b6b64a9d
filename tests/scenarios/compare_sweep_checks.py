#!/usr/bin/env python3
"""A comparison over a parameter end to end (issue 24).

Usage: compare_sweep_checks.py DEXCUBE SCENARIO OUTDIR ALONE_0 ALONE_1

Runs SCENARIO (a [compare] of two machines with a [sweep] of machine 1's
compare.machines[1].mechanism.KEY) with --json, --csv and --svg and checks
that there is one comparison per point, each with its parameter; that a
row names a winner exactly when that machine's bracket lies beyond every
other's; that machine 0 at the first point and machine 1 at the last are
the solves of ALONE_0 and of ALONE_1 with --set KEY=LITERAL, alone; that
the CSV (read by Python's csv module) has one row per machine and point,
the parameter's columns first, every value column a number that is the
JSON's; and that the SVG is well-formed with one bracket per machine and
point.
"""
import csv
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

dexcube, scenario, outdir, alone0, alone1 = sys.argv[1:6]
os.makedirs(outdir, exist_ok=True)
paths = {k: os.path.join(outdir, "compare-sweep." + k) for k in ("json", "csv", "svg")}
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


run = subprocess.run([dexcube, "solve", scenario, "--quiet", "--json", paths["json"], "--csv", paths["csv"],
                      "--svg", paths["svg"]], capture_output=True, text=True)
if run.returncode != 0:
    sys.exit(f"compare sweep run: status {run.returncode}\n{run.stderr}")
result = json.load(open(paths["json"]))
check(result["task"] == "compare", "task is compare")
parameter = result["sweep"]["parameters"][0]
check(parameter.startswith("compare.machines[1].mechanism."), f"the swept parameter {parameter}")
key = parameter[len("compare.machines[1]."):]
points = result["points"]
check(len(points) == result["sweep"]["points"] and len(points) >= 2, f"{len(points)} points")

for n, point in enumerate(points):
    check(point["parameters"][0]["parameter"] == parameter, f"point {n}: its parameter")
    machines = point["machines"]
    check(len(machines) == 2, f"point {n}: two machines")
    for row in point["rows"]:
        values = row["values"]
        larger = row["better"] == "larger"
        separated = None
        if all(v is not None for v in values) and not row["verdict"].startswith("not comparable"):
            for i, v in enumerate(values):
                if all((v[0] > w[1]) if larger else (v[1] < w[0]) for j, w in enumerate(values) if j != i):
                    separated = i
        if separated is None:
            check(row["winner"] is None, f"point {n}, row {row['row']}: no winner when the brackets do not separate")
        else:
            check(row["winner"] == machines[separated]["name"], f"point {n}, row {row['row']}: winner {row['winner']}")

# Each machine of a point is that machine solved alone with the point's value.
literal = points[-1]["parameters"][0]["literal"]
for path, sets, got in ((alone0, [], points[0]["machines"][0]),
                        (alone1, ["--set", f"{key}={literal}"], points[-1]["machines"][1])):
    solo = subprocess.run([dexcube, "solve", path, "--quiet", "--json", "-"] + sets, capture_output=True, text=True)
    if solo.returncode != 0:
        sys.exit(f"solve {path} {sets}: status {solo.returncode}\n{solo.stderr}")
    one = json.loads(solo.stdout)
    check(one["edge"] == got["edge"] and one["edge_upper"] == got["edge_upper"],
          f"{path} {sets}: edge [{got['edge']}, {got['edge_upper']}] vs alone [{one['edge']}, {one['edge_upper']}]")
# The value swept reaches the machine: its edge changes along the sweep.
check(points[0]["machines"][1]["edge"] != points[-1]["machines"][1]["edge"], "machine 1's edge changes")
check(points[0]["machines"][0]["edge"] == points[-1]["machines"][0]["edge"], "machine 0's edge does not")

with open(paths["csv"], newline="") as f:
    reader = csv.DictReader(f)
    header = reader.fieldnames
    rows = list(reader)
column = "machines_1_" + key[len("mechanism."):]
check(header[0] == column and header[1] == column + "_literal", f"CSV: the parameter's columns first, got {header[:4]}")
check(len(rows) == 2 * len(points), f"CSV: one row per machine and point, got {len(rows)}")
for r, row in enumerate(rows):
    point, machine = points[r // 2], points[r // 2]["machines"][r % 2]
    check(float(row[column]) == point["parameters"][0]["value"], f"CSV row {r}: the parameter's value")
    check(row[column + "_literal"] == point["parameters"][0]["literal"], f"CSV row {r}: its literal")
    check(row["name"] == machine["name"], f"CSV row {r}: name")
    check(float(row["edge"]) == machine["edge"] and float(row["edge_upper"]) == machine["edge_upper"],
          f"CSV row {r}: edges")
    check([float(row["edge_over_L_lo"]), float(row["edge_over_L_hi"])] == machine["edge_over_L"],
          f"CSV row {r}: edge_over_L")

svg = ET.parse(paths["svg"]).getroot()
ns = "{http://www.w3.org/2000/svg}"
texts = " ".join(t.text or "" for t in svg.iter(ns + "text"))
for m in points[0]["machines"]:
    check(m["name"] in texts, f"SVG: {m['name']} in the legend")
dots = [c for c in svg.iter(ns + "circle")]
check(len(dots) >= 2 * len(points), f"SVG: a bracket per machine and point, {len(dots)} dots")

if failures:
    sys.exit("compare sweep checks failed:\n  " + "\n  ".join(failures))
print(f"compare sweep checks: {len(points)} points, all passed")
