"""The Python module's speed (issue 22, docs/python.md), medians of several
runs in one process:
  1. Scenario.eval on 10^6 points against the same model in NumPy
     (tests/python/numpy_model.py), runs interleaved, the ratio of the two
     medians;
  2. a largest-cube solve from Python against the dexcube command on the
     same scenario and threads (the command's own "seconds", and its wall
     time as a process, against the module's call).
Run: PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py --exe build/dexcube
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "python"))
import dexcube  # noqa: E402
import numpy_model  # noqa: E402


def median_time(f, runs):
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default="build/dexcube")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--scenario", default="scenarios/orthoglide.toml")
    a = ap.parse_args()

    print(f"# dexcube Python bench, {os.cpu_count()} cores, {a.runs} runs each, medians\n")
    for name in ("scenarios/orthoglide.toml", "scenarios/uranesx.toml"):
        s = dexcube.load(name)
        pts = np.random.default_rng(0).uniform(-0.9, 0.9, size=(a.points, s.dimension))
        d = s.to_dict()
        # interleaved, so that on a shared machine both see the same load
        runs = [(lambda: numpy_model.evaluate(d, pts, 0.5, 2.0)), (lambda: s.eval(pts, threads=1)),
                (lambda: s.eval(pts))]
        times = [[] for _ in runs]
        for _ in range(a.runs):
            for f, t in zip(runs, times):
                t.append(median_time(f, 1))
        t_np, t_1, t_all = (statistics.median(t) for t in times)
        print(f"eval {name}, {a.points} points: NumPy {t_np:.3f} s, s.eval 1 thread {t_1:.3f} s "
              f"({t_np / t_1:.1f}x), all cores {t_all:.3f} s ({t_np / t_all:.1f}x)")

    s = dexcube.load(a.scenario)
    py_wall, py_task, cli_wall, cli_task = [], [], [], []
    for _ in range(a.runs):  # interleaved, so that both see the same machine
        t0 = time.perf_counter()
        r = s.solve(threads=2)
        py_wall.append(time.perf_counter() - t0)
        py_task.append(r.stats["seconds"])
        t0 = time.perf_counter()
        out = subprocess.run([a.exe, "solve", a.scenario, "--threads", "2", "--json", "-", "--quiet"],
                             capture_output=True, text=True, check=True).stdout
        cli_wall.append(time.perf_counter() - t0)
        cli_task.append(json.loads(out)["stats"]["seconds"])
    m = statistics.median
    print(f"\nsolve {a.scenario}, threads 2: Python call {m(py_wall):.3f} s (search {m(py_task):.3f} s), "
          f"command {m(cli_wall):.3f} s as a process (search {m(cli_task):.3f} s); "
          f"search time ratio Python/command {m(py_task) / m(cli_task):.3f}, "
          f"call/process {m(py_wall) / m(cli_wall):.3f}")


if __name__ == "__main__":
    main()
