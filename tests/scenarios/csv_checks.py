#!/usr/bin/env python3
"""The --csv tables of a sweep and of a design map (issue 23).

Usage: csv_checks.py DEXCUBE SWEEP_SCENARIO MAP_SCENARIO OUTDIR

Runs a one-parameter sweep of offsets and a small design map with --json and
--csv, then reads each table as a new user would: Python's csv module with
no options, numpy.genfromtxt(names=True) with only the comma, and pandas
when it is installed. Checks that both tables have one layout (per
parameter its number and literal, and the offset's for an axis of offsets,
then the same result columns), that every value column is a number equal
to the JSON's, and that the literals are those the JSON echoes.
"""
import csv
import io
import json
import math
import os
import subprocess
import sys

import numpy
from output_checks import check, finish

dexcube, sweep_scenario, map_scenario, outdir = sys.argv[1:5]
os.makedirs(outdir, exist_ok=True)


def run(name, scenario, *sets):
    out_json = os.path.join(outdir, name + ".json")
    out_csv = os.path.join(outdir, name + ".csv")
    args = [dexcube, "solve", scenario, "--quiet", "--threads", "2", "--json", out_json, "--csv", out_csv]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True, encoding="utf-8")
    if r.returncode != 0:
        sys.exit(f"{name}: status {r.returncode}\n{r.stderr}")
    return json.load(open(out_json, encoding="utf-8")), open(out_csv, newline="", encoding="utf-8").read()


RESULTS = ["center_x", "center_y", "center_z", "edge", "edge_upper", "paper", "termination", "seconds"]


def number(text):
    return float(text) if text != "" else math.nan


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


def check_table(name, result, text, columns, axes):
    """axes: per parameter (column name, offsets?, getter of (value, literal, given, given literal) from a row)."""
    rows = list(csv.reader(io.StringIO(text)))
    check(rows[0] == columns + RESULTS, f"{name}: header {rows[0]}")
    check(len(rows) == 1 + len(result["rows"]), f"{name}: {len(rows) - 1} lines for {len(result['rows'])} rows")
    table = numpy.genfromtxt(io.StringIO(text), delimiter=",", names=True)
    check(list(table.dtype.names) == columns + RESULTS, f"{name}: genfromtxt names {table.dtype.names}")
    check(table.shape == (len(result["rows"]),), f"{name}: genfromtxt shape {table.shape}")
    for n, (line, row) in enumerate(zip(csv.DictReader(io.StringIO(text)), result["rows"])):
        for column, offsets, get in axes:
            value, literal, given, given_literal = get(row)
            check(float(line[column]) == value, f"{name} row {n}: {column} {line[column]} vs {value}")
            check(table[column][n] == value, f"{name} row {n}: genfromtxt {column} {table[column][n]} vs {value}")
            check(line[column + "_literal"] == literal, f"{name} row {n}: {column}_literal {line[column + '_literal']}")
            # The JSON has the offset as a number (sweep) or as written (map).
            if offsets and given is not None:
                check(float(line[column + "_offset"]) == given, f"{name} row {n}: {column}_offset {line[column + '_offset']}")
            if offsets and given_literal is not None:
                check(line[column + "_offset_literal"] == given_literal, f"{name} row {n}: {column}_offset_literal")
        check(float(line["edge"]) == row["edge"], f"{name} row {n}: edge {line['edge']} vs {row['edge']}")
        check(table["edge"][n] == row["edge"], f"{name} row {n}: genfromtxt edge")
        upper = row["edge_upper"]
        upper = math.inf if upper == "inf" else upper
        check(float(line["edge_upper"]) == upper, f"{name} row {n}: edge_upper {line['edge_upper']} vs {upper}")
        center = row["center"] or []
        for k, axis in enumerate(["center_x", "center_y", "center_z"]):
            want = center[k] if k < len(center) else math.nan
            check(same(number(line[axis]), want), f"{name} row {n}: {axis} {line[axis]} vs {want}")
        check(line["termination"] == row["termination"], f"{name} row {n}: termination {line['termination']}")
        paper = row.get("paper_edge") if row.get("paper_applicable") else None
        check(same(number(line["paper"]), math.nan if paper is None else paper), f"{name} row {n}: paper {line['paper']}")
        check(float(line["seconds"]) >= 0, f"{name} row {n}: seconds {line['seconds']}")
    try:
        import pandas
    except ImportError:
        return
    frame = pandas.read_csv(io.StringIO(text))
    check(list(frame.columns) == columns + RESULTS, f"{name}: pandas columns {list(frame.columns)}")
    check(frame["edge"].dtype.kind == "f", f"{name}: pandas edge dtype {frame['edge'].dtype}")


# The file's sweep of offsets (mechanism.base_radius = 7/13 + offset, with
# the paper's edges), at a coarse accuracy.
sweep, sweep_csv = run("sweep", sweep_scenario, "task.accuracy=0.01")
check_table("sweep", sweep, sweep_csv,
            ["base_radius", "base_radius_literal", "base_radius_offset", "base_radius_offset_literal"],
            [("base_radius", True, lambda r: (r["value"], r["value_literal"], r["offset"], None))])
lines = list(csv.DictReader(io.StringIO(sweep_csv)))
check(lines[0]["base_radius_literal"] == "7/13", f"sweep: the first point's literal {lines[0]['base_radius_literal']}")
check([x["base_radius_offset_literal"] for x in lines] == ["0", "0.05", "0.10", "0.15", "0.20"],
      "sweep: the offsets as written")
check([float(x["base_radius_offset"]) for x in lines] == [0, 0.05, 0.1, 0.15, 0.2], "sweep: the offsets as numbers")
check([x["paper"] for x in lines] == ["0.51", "0.47", "0.42", "0.37", "0.32"], "sweep: the paper's edges")

# A map of offsets by values: the same layout, one group of columns per axis.
grid, grid_csv = run("map", map_scenario, "task.accuracy=0.01", "sweep.axes[0].offsets=[0, 0.1]",
                     "sweep.axes[1].values=[0.9, 1.1]")
check_table("map", grid, grid_csv,
            ["base_radius", "base_radius_literal", "base_radius_offset", "base_radius_offset_literal",
             "leg_length", "leg_length_literal"],
            [("base_radius", True,
              lambda r: (r["values"][0], r["value_literals"][0], None, r["given_literals"][0])),
             ("leg_length", False, lambda r: (r["values"][1], r["value_literals"][1], None, None))])
lines = list(csv.DictReader(io.StringIO(grid_csv)))
check([(x["base_radius_offset_literal"], x["leg_length_literal"]) for x in lines] ==
      [("0", "0.9"), ("0", "1.1"), ("0.1", "0.9"), ("0.1", "1.1")], "map: the grid in order, first axis slowest")
check(lines[2]["base_radius_literal"] == "83/130", f"map: 7/13 + 0.1 exact, {lines[2]['base_radius_literal']}")

finish("csv", "csv checks: sweep and map tables read by csv and numpy"
       + ("" if "pandas" not in sys.modules else " and pandas"))
