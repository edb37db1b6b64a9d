"""Ctrl-C during a long call: the task stops as at a time limit, keeps its
proven bounds, and dexcube.Interrupted (a KeyboardInterrupt) carries them.
The searches asked here cannot converge (accuracy 1e-12), so only the
interrupt ends them; the signal is sent once the task has shown progress,
so it always arrives while the task runs."""
import os
import signal
import threading

import pytest

import dexcube
from conftest import scenario


def sigint_after_first_progress():
    started = threading.Event()

    def progress(text):
        started.set()

    def send():
        started.wait()
        os.kill(os.getpid(), signal.SIGINT)
    threading.Thread(target=send, daemon=True).start()
    return progress


def test_interrupted_solve_keeps_its_bounds():
    s = dexcube.load(scenario("orthoglide.toml"), set={"task.accuracy": "1e-12"})
    with pytest.raises(dexcube.Interrupted) as caught:
        s.solve(threads=2, progress=sigint_after_first_progress())
    assert isinstance(caught.value, KeyboardInterrupt)
    r = caught.value.result
    assert isinstance(r, dexcube.SolveResult)
    assert r.termination == "interrupted"
    # what was proven is kept: a certified edge below the upper bound
    assert 0.0 < r.edge <= r.edge_upper
    assert r.to_dict()["certified"] is True
    # the stop flag is cleared: the next call runs to its end
    again = dexcube.load(scenario("uranesx.toml")).solve(threads=2)
    assert again.termination == "converged"


def test_ctrl_c_inside_the_callback():
    def progress(text):
        raise KeyboardInterrupt
    s = dexcube.load(scenario("orthoglide.toml"), set={"task.accuracy": "1e-12"})
    with pytest.raises(dexcube.Interrupted) as caught:
        s.solve(threads=1, progress=progress)
    assert caught.value.result.termination == "interrupted"
    assert caught.value.result.edge > 0.0


def test_interrupted_pave_reports_unfinished_boxes():
    s = dexcube.load(scenario("orthoglide-pave.toml"), set={"task.accuracy": "1e-5"})
    with pytest.raises(KeyboardInterrupt) as caught:
        s.pave(threads=2, progress=sigint_after_first_progress())
    r = caught.value.result
    assert r.termination == "interrupted"
    assert r.unfinished.shape[0] > 0 and r.unfinished_volume > 0.0
    lo, hi = r.inner_volume_enclosure
    assert lo <= r.inner_volume <= hi


def test_interrupted_sweep_keeps_the_rows_run():
    s = dexcube.load(scenario("uranesx-map.toml"), set={"task.accuracy": "1e-12"})
    with pytest.raises(dexcube.Interrupted) as caught:
        s.sweep(threads=2, progress=sigint_after_first_progress())
    r = caught.value.result
    assert r.termination == "interrupted"
    assert r.edge.shape == (9, 9)
