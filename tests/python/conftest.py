"""Shared by the module's tests: the dexcube command (DEXCUBE_EXE, set by
CTest) and its JSON with the timings taken out."""
import json
import os
import subprocess

import pytest

EXE = os.environ.get("DEXCUBE_EXE", "build/dexcube")
SCENARIOS = os.path.join(os.path.dirname(__file__), "..", "..", "scenarios")


def scenario(name):
    return os.path.normpath(os.path.join(SCENARIOS, name))


def cli(*args, status=(0,)):
    """dexcube ARGS --json - --quiet: the JSON result as a dict."""
    run = subprocess.run([EXE, *args, "--json", "-", "--quiet"], capture_output=True, text=True)
    assert run.returncode in status, run.stderr
    return json.loads(run.stdout)


def cli_error(*args):
    """The command's message for a refused run (exit status 2)."""
    run = subprocess.run([EXE, *args, "--quiet"], capture_output=True, text=True)
    assert run.returncode == 2, (run.returncode, run.stderr)
    prefix = "dexcube: error: "
    assert run.stderr.startswith(prefix), run.stderr
    return run.stderr[len(prefix):].rstrip("\n")


def untimed(x):
    """x without its wall-clock fields (every "seconds")."""
    if isinstance(x, dict):
        return {k: untimed(v) for k, v in x.items() if k != "seconds"}
    if isinstance(x, list):
        return [untimed(v) for v in x]
    return x


@pytest.fixture
def same_as_cli():
    def check(result, *args, status=(0,)):
        expected = untimed(cli(*args, status=status))
        got = untimed(result.to_dict())
        assert got == expected
    return check
