"""Every task from Python against the dexcube command's JSON on the shipped
scenarios: the same functions run, so the results are equal (timings aside)."""
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import dexcube
from conftest import EXE, cli, scenario, untimed

# The optimize scenarios run within a piece budget (64 s without it for the radius one).
BUDGET = {"uranesx-optimize.toml": ["optimize.max_pieces=6"],
          "uranesx-optimize-radius.toml": ["optimize.max_pieces=4"]}
SHIPPED = sorted(f for f in os.listdir(os.path.dirname(scenario("uranesx.toml"))) if f.endswith(".toml"))


def sets(name):
    return {k: v for k, v in (a.split("=", 1) for a in BUDGET.get(name, []))}


def set_args(name):
    return [x for a in BUDGET.get(name, []) for x in ("--set", a)]


@pytest.mark.parametrize("name", SHIPPED)
def test_solve_matches_cli(name):
    path = scenario(name)
    s = dexcube.load(path, set=sets(name))
    r = s.solve(threads=2)
    expected = cli("solve", path, "--threads", "2", *set_args(name), status=(0, 3))
    assert untimed(r.to_dict()) == untimed(expected)
    assert r.termination == expected.get("termination")
    if s.kind == "largest_cube":
        assert isinstance(r, dexcube.SolveResult)
        assert r.edge == expected["edge"] and r.edge_upper == expected["edge_upper"]
        assert list(r.center) == expected["center"]
        assert list(r.strokes) == expected["strokes"]
        assert r.binding_constraint == expected["binding"]["constraint"]
        assert r.stats["verifications"] == expected["stats"]["verifications"]
        assert 0 < r.edge <= r.edge_upper
    elif s.kind == "sweep":
        assert isinstance(r, dexcube.SweepResult)
        assert r.edge.shape == r.shape and r.edge_upper.shape == r.shape
        for row in expected["rows"]:
            at = tuple(row["index"]) if "index" in row else (expected["rows"].index(row),)
            assert r.edge[at] == row["edge"] and r.edge_upper[at] == row["edge_upper"]
            values = row["values"] if "values" in row else [row["value"]]
            assert [r.grid[(k,) + at] for k in range(len(r.parameters))] == values
    elif s.kind == "optimize":
        assert isinstance(r, dexcube.OptimizeResult)
        assert r.edge == expected["edge"] and r.edge_upper == expected["edge_upper"]
        assert r.edge <= r.edge_upper


def test_map_is_an_array_over_the_grid():
    r = dexcube.load(scenario("uranesx-map.toml")).sweep(threads=2)
    assert r.parameters == ["mechanism.base_radius", "mechanism.leg_length"]
    assert r.shape == (9, 9) and r.edge.shape == (9, 9)
    # the first axis slowest: values[0] varies along axis 0 only
    assert np.allclose(r.values[1], np.linspace(0.8, 1.2, 9))
    assert np.all(r.grid[0][:, 0] == r.values[0]) and np.all(r.grid[1][0, :] == r.values[1])
    assert np.all(r.edge <= r.edge_upper)
    i, j = r.best["index"]
    assert r.edge[i, j] == r.best["edge"] == np.nanmax(r.edge)


@pytest.mark.parametrize("name,center,edge", [("uranesx.toml", ["0", "0"], "0.5"),
                                              ("uranesx.toml", ["0", "0"], "0.6"),
                                              ("orthoglide.toml", ["0.086", "0.086", "0.086"], "0.5"),
                                              ("delta.toml", ["0", "0", "-0.9"], "0.05")])
def test_verify_matches_cli(name, center, edge):
    path = scenario(name)
    r = dexcube.load(path).verify(center, edge)
    expected = cli("verify", path, "--center", ",".join(center), "--edge", edge, status=(0, 3))
    assert untimed(r.to_dict()) == untimed(expected)
    assert r.verdict == expected["verdict"]
    assert r.box.shape == (len(center), 2)


def test_verify_single_and_numbers():
    path = scenario("uranesx.toml")
    r = dexcube.load(path).verify([0.0, 0.0], 0.5, single=True)
    expected = cli("verify", path, "--center", "0.0,0.0", "--edge", "0.5", "--single")
    assert untimed(r.to_dict()) == untimed(expected)


@pytest.mark.parametrize("name,accuracy", [("uranesx.toml", "0.02"), ("orthoglide-pave.toml", "0.05"),
                                           ("delta.toml", "0.1")])
def test_pave_matches_cli(name, accuracy):
    path = scenario(name)
    r = dexcube.load(path, set={"task.accuracy": accuracy}).pave(threads=2)
    expected = cli("pave", path, "--boxes", "--threads", "2", "--set", f"task.accuracy={accuracy}")
    assert untimed(r.to_dict()) == untimed(expected)
    d = expected["dimension"]
    for kind in ("inner", "boundary", "outer"):
        boxes = getattr(r, kind)
        assert boxes.dtype == np.float64 and boxes.shape == (expected["boxes"][kind], d, 2)
        assert np.array_equal(boxes, np.asarray(expected[f"{kind}_boxes"]).reshape(-1, d, 2))
    lo, hi = r.inner_volume_enclosure
    assert lo <= r.inner_volume <= hi
    # the inner volume is the boxes' volume
    assert np.isclose(np.prod(r.inner[:, :, 1] - r.inner[:, :, 0], axis=1).sum(), r.inner_volume, rtol=1e-12)


@pytest.mark.parametrize("name,at", [("uranesx.toml", [0.1, -0.2]), ("orthoglide.toml", [0.1, 0.2, -0.3]),
                                     ("delta.toml", [0.05, 0.0, -0.9]), ("linear-delta.toml", [10.0, -5.0])])
def test_eval_point_matches_cli(name, at):
    path = scenario(name)
    s = dexcube.load(path)
    e = s.eval(np.array([at]), certified=True)
    expected = cli("eval", path, "--at", ",".join(repr(x) for x in at))
    assert bool(e.in_cylinders[0]) == expected["in_cylinders"]
    assert list(e.clearance[0]) == expected["clearance"]
    if expected["in_cylinders"]:
        assert list(e.psi[0]) == expected["psi"]
        assert e.kappa[0] == expected["condition_number"]
        assert e.margin_psi_min[0] == expected["margin_psi_min"]
        assert e.margin_psi_max[0] == expected["margin_psi_max"]
        assert list(e.joints[0]) == expected["rho"]
        if "det_a" in expected:
            assert e.det_a[0] == expected["det_a"] and e.det_b[0] == expected["det_b"]
    verdict = {1: "inside", -1: "outside", 0: "unknown"}[int(e.verdict[0])]
    assert verdict == expected["verdict"]


def test_sampling_method_matches_cli():
    path = scenario("uranesx.toml")
    r = dexcube.load(path).solve(threads=2, method="sampling", samples=2000, pattern="grid")
    expected = cli("solve", path, "--threads", "2", "--method", "sampling", "--samples", "2000", "--pattern", "grid")
    assert untimed(r.to_dict()) == untimed(expected)
    assert r.certified is False


def test_certificate_is_the_commands_and_checks(tmp_path):
    path = scenario("uranesx.toml")
    mine, theirs = tmp_path / "py.json", tmp_path / "cli.json"
    r = dexcube.load(path).solve(threads=2, certificate=mine)
    cli("solve", path, "--threads", "2", "--certificate", str(theirs))
    assert json.loads(mine.read_text()) == json.loads(theirs.read_text())
    check = os.path.join(os.path.dirname(EXE), "dexcube-check")
    run = subprocess.run([check, str(mine)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    assert r.edge > 0
    pave_cert = tmp_path / "pave.cbor"
    dexcube.load(path, set={"task.accuracy": "0.05"}).pave(certificate=pave_cert)
    assert subprocess.run([check, str(pave_cert)], capture_output=True).returncode == 0


def test_every_certificate_the_command_writes(tmp_path):
    # The module takes the command's certificate checks (certificate_refusal):
    # an optimize run and a comparison write theirs, which dexcube-check
    # accepts, and a sampling solve is refused as on the command line.
    check = os.path.join(os.path.dirname(EXE), "dexcube-check")
    for name in ("uranesx-optimize.toml", "paper-comparison.toml"):
        cert = tmp_path / (name + ".cert.json")
        dexcube.load(scenario(name)).solve(threads=2, certificate=cert)
        run = subprocess.run([check, str(cert)], capture_output=True, text=True)
        assert run.returncode == 0, name + ": " + run.stdout + run.stderr
    with pytest.raises(ValueError, match="certificate: only verify, pave, a certified largest_cube solve"):
        dexcube.load(scenario("uranesx.toml")).solve(method="sampling", samples=100, certificate=tmp_path / "s.json")


def test_csv_of_a_sweep(tmp_path):
    path = scenario("uranesx-sweep.toml")
    table = tmp_path / "sweep.csv"
    r = dexcube.load(path).sweep(threads=2, csv=table)
    lines = table.read_text().splitlines()
    assert len(lines) == 1 + len(r.rows)


def test_progress_callback_gets_lines():
    lines = []
    s = dexcube.load(scenario("orthoglide.toml"), set={"task.accuracy": "0.0001"})
    r = s.solve(threads=2, progress=lines.append)
    assert r.termination == "converged"
    assert lines and all(isinstance(x, str) for x in lines)
    assert "edge in [" in lines[-1]


def test_progress_callback_error_is_raised_after_the_task_stops():
    def fail(text):
        raise RuntimeError("callback failed")
    s = dexcube.load(scenario("orthoglide.toml"), set={"task.accuracy": "1e-12"})
    with pytest.raises(RuntimeError, match="callback failed"):
        s.solve(threads=2, progress=fail)


def test_gil_released_during_solve():
    # A Python thread counts while a solve runs; holding the GIL through
    # the solve would leave it at (nearly) nothing. A box budget, not a
    # time: the solve stops at task.max_boxes.
    s = dexcube.load(scenario("orthoglide.toml"),
                     set={"task.accuracy": "1e-12", "task.max_boxes": 3000})
    running = threading.Event()
    stop = threading.Event()
    counts = []

    def count():
        n = 0
        running.set()
        while not stop.is_set():
            n += 1
            counts.append(n) if n % 1000 == 0 else None
    t = threading.Thread(target=count)
    t.start()
    running.wait()
    before = len(counts)
    r = s.solve(threads=1)
    during = len(counts) - before
    stop.set()
    t.join()
    assert r.termination == "box_limit"
    assert during >= 10, during
