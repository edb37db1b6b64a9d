#!/usr/bin/python3
"""Two dexcube builds side by side on the same scenarios, in one run.

    bench/compare_binaries.py OLD/dexcube NEW/dexcube [--runs 5] [SCENARIO ...]

Runs `solve SCENARIO --json -` with each binary in turn (old, new, old, new,
...), so that both see the same machine load, and prints per scenario the
median of the search's own time (stats.seconds of the JSON) for each binary
and the ratio new / old of the medians. It also says whether the results
agree apart from timings (edge, edge_upper, centre, termination), since a
speed comparison of different answers means little.

Used to show that a refactor costs no speed (docs/performance.md); the
numbers depend on the machine and its load, which the output states.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

DEFAULT = ["orthoglide.toml", "uranesx.toml", "delta.toml", "linear-delta.toml"]


def solve(binary, scenario, threads):
    out = subprocess.run([binary, "--quiet", "solve", scenario, "--threads", str(threads), "--json", "-"],
                         check=True, capture_output=True, text=True).stdout
    result = json.loads(out)
    answer = tuple(result.get(k) for k in ("edge", "edge_upper", "termination")) + (
        tuple(result.get("center") or ()),)
    return result["stats"]["seconds"], answer


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("scenarios", nargs="*")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_intermixed_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    scenarios = args.scenarios or [os.path.join(root, "scenarios", s) for s in DEFAULT]
    print(f"{'scenario':<22} {'old (s)':>9} {'new (s)':>9} {'new/old':>8}  answers")
    print(f"  {args.runs} runs each, interleaved, {args.threads} threads; load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores at the start")
    ratios = []
    for scenario in scenarios:
        times = {"old": [], "new": []}
        answers = {"old": set(), "new": set()}
        for _ in range(args.runs):
            for which in ("old", "new"):
                seconds, answer = solve(getattr(args, which), scenario, args.threads)
                times[which].append(seconds)
                answers[which].add(answer)
        old, new = statistics.median(times["old"]), statistics.median(times["new"])
        ratio = new / old if old > 0 else float("nan")
        ratios.append(ratio)
        same = "same" if answers["old"] == answers["new"] and len(answers["old"]) == 1 else "DIFFER"
        print(f"{os.path.basename(scenario):<22} {old:9.3f} {new:9.3f} {ratio:8.3f}  {same}")
    print(f"median ratio new/old: {statistics.median(ratios):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
