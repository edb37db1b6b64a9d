"""What the output checks share (png_checks.py, vtu_checks.py, csv_checks.py,
mesh_checks.py): the failures they collect, running the dexcube command, and
the exit that lists the failures."""
import subprocess
import sys

failures = []


def check(ok, what):
    """Records `what` as a failure unless `ok`; returns `ok`."""
    if not ok:
        failures.append(what)
    return ok


def run(dexcube, args):
    """`dexcube ARGS --quiet`, exiting with its stderr when it fails."""
    r = subprocess.run([dexcube] + args + ["--quiet"], capture_output=True, text=True, encoding="utf-8")
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)}: status {r.returncode}\n{r.stderr}")


def finish(name, passed):
    """Exits listing the failures, or prints `passed`."""
    if failures:
        sys.exit(f"{name} checks failed:\n  " + "\n  ".join(failures))
    print(passed)
