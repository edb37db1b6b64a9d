"""docs/python.md's ```python blocks, run in order in one namespace from the
repository's root (CTest's working directory), as a reader would."""
import os
import pathlib
import re

import matplotlib

matplotlib.use("Agg")

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "python.md"


def test_the_walkthrough_runs(tmp_path):
    blocks = re.findall(r"```python\n(.*?)```", DOC.read_text(), re.S)
    assert len(blocks) >= 5
    os.chdir(DOC.parents[1])
    namespace = {"output_dir": tmp_path}
    for i, code in enumerate(blocks):
        exec(compile(code, f"{DOC.name}[block {i}]", "exec"), namespace)
    for name in ("uranesx-study.png", "orthoglide-section.png"):
        png = tmp_path / name
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    m = namespace["m"]
    assert m.best["edge"] == m.edge.max()
