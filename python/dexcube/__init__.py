"""dexcube from Python: certified dextrous workspaces and largest cubes of
three-axis parallel kinematic machines (interval analysis).

    import dexcube
    s = dexcube.load("scenarios/uranesx.toml", set={"mechanism.base_radius": "0.6"})
    r = s.solve(threads=2)
    r.edge, r.edge_upper, r.center, r.termination

Every method runs the task the ``dexcube`` command runs (the same C++
functions), so its numbers are those of ``dexcube ... --json``; ``to_dict()``
gives that JSON. Only what the command calls proven is proven: ``edge`` is
certified, ``eval`` is double precision (``certified=True`` adds the
certified verdict of each point). docs/python.md walks through a design
study.

Long calls release the GIL. ``progress=`` takes a callable (given each
progress line as a str) or True (tqdm when installed, else a line on
stderr). Ctrl-C stops the task as a time limit would and raises
:class:`Interrupted`, a KeyboardInterrupt whose ``.result`` holds the bounds
proven by then.
"""

from __future__ import annotations

import json as _json
import math as _math
import os as _os
import re as _re
import sys as _sys
from fractions import Fraction as _Fraction

import numpy as _np

from . import _core

__all__ = [
    "ScenarioError", "Interrupted", "load", "Scenario", "Result", "SolveResult", "VerifyResult",
    "PaveResult", "SweepResult", "OptimizeResult", "EvalResult", "version",
]

ScenarioError = _core.ScenarioError
ScenarioError.__module__ = "dexcube"


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during a task: the task stopped as at a time limit
    (``termination == "interrupted"``) and ``result`` holds what it had
    proven by then, as valid as any result (looser than the accuracy)."""

    def __init__(self, result: "Result"):
        super().__init__("interrupted: the task stopped with the bounds it had proven (see .result)")
        self.result = result


def version() -> str:
    """The dexcube version, as ``dexcube --version`` prints it."""
    return _core.version()


# ---------------------------------------------------------------- TOML text

_BARE_KEY = _re.compile(r"^[A-Za-z0-9_-]+$")


def _toml_key(k: str) -> str:
    if not isinstance(k, str):
        raise TypeError(f"scenario dict: key {k!r} is not a str")
    return k if _BARE_KEY.match(k) else _json.dumps(k)


def _toml_value(v) -> str:
    # A float is written as its shortest repr, the decimal a user would
    # type: 0.1 is the real 1/10, enclosed, not the double nearest it.
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if _math.isnan(v):
            return "nan"
        if _math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, _Fraction):
        return _json.dumps(f"{v.numerator}/{v.denominator}")
    if isinstance(v, str):
        return _json.dumps(v)
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_toml_key(k)} = {_toml_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple, _np.ndarray)):
        return "[" + ", ".join(_toml_value(x.item() if isinstance(x, _np.generic) else x) for x in v) + "]"
    if isinstance(v, _np.generic):
        return _toml_value(v.item())
    raise TypeError(f"scenario value {v!r}: expected a str, number, bool, list or dict")


def _toml_table(d: dict, path: str, out: list) -> None:
    tables = []
    for k, v in d.items():
        if isinstance(v, dict):
            tables.append((k, v, False))
        elif isinstance(v, (list, tuple)) and v and all(isinstance(x, dict) for x in v):
            tables.append((k, v, True))
        else:
            out.append(f"{_toml_key(k)} = {_toml_value(v)}")
    for k, v, many in tables:
        sub = f"{path}.{_toml_key(k)}" if path else _toml_key(k)
        for t in (v if many else [v]):
            out.append("")
            out.append(f"[[{sub}]]" if many else f"[{sub}]")
            _toml_table(t, sub, out)


def _toml_dumps(d: dict) -> str:
    out: list = []
    _toml_table(d, "", out)
    return "\n".join(out) + "\n"


def _override_value(v) -> str:
    """A --set value: a str as the command takes it (TOML, or a bare word
    such as 7/13), anything else written as TOML."""
    return v if isinstance(v, str) else _toml_value(v)


def _overrides(set_: dict | None) -> list:
    if set_ is None:
        return []
    if not isinstance(set_, dict):
        raise TypeError("set: expected a dict {key: literal}")
    return [(str(k), _override_value(v), "") for k, v in set_.items()]


def load(source, set: dict | None = None) -> "Scenario":
    """Load a scenario as ``dexcube`` does.

    ``source`` is a file path (str or os.PathLike), the text of a TOML
    scenario (a str holding a newline or ``=``), or a dict shaped like the
    TOML file. ``set`` maps keys to literals, each applied like
    ``--set KEY=VALUE`` (a str is taken as the command takes VALUE; numbers,
    lists and bools are written as TOML). A scenario that cannot be used
    raises :class:`ScenarioError` (a ValueError) with the command's message.
    """
    overrides = _overrides(set)
    if isinstance(source, dict):
        return Scenario(_core.load_text(_toml_dumps(source), "<dict>", overrides))
    if isinstance(source, _os.PathLike):
        return Scenario(_core.load_file(_os.fspath(source), overrides))
    if not isinstance(source, str):
        raise TypeError("load: expected a path, a TOML string or a dict")
    if ("\n" in source or "=" in source) and not _os.path.exists(source):
        return Scenario(_core.load_text(source, "<string>", overrides))
    return Scenario(_core.load_file(source, overrides))


# ---------------------------------------------------------------- progress

class _StderrLine:
    def __call__(self, text: str) -> None:
        _sys.stderr.write("\r" + text + "\033[K")
        _sys.stderr.flush()

    def close(self) -> None:
        _sys.stderr.write("\r\033[K")
        _sys.stderr.flush()


class _Tqdm:
    def __init__(self, tqdm):
        self.bar = tqdm(total=None, bar_format="{desc}", leave=False)

    def __call__(self, text: str) -> None:
        self.bar.set_description_str(text)

    def close(self) -> None:
        self.bar.close()


def _progress_sink(progress):
    if progress is None or progress is False:
        return None, None
    if progress is True:
        try:
            from tqdm import tqdm
        except ImportError:
            sink = _StderrLine()
        else:
            sink = _Tqdm(tqdm)
        return sink, sink.close
    if not callable(progress):
        raise TypeError("progress: expected None, True or a callable taking a str")
    return progress, None


# ---------------------------------------------------------------- results

def _array(v, shape=None):
    if v is None:
        return None
    a = _np.asarray([_np.nan if x is None else x for x in v] if isinstance(v, list) and v and not isinstance(v[0], list)
                    else v, dtype=float)
    return a.reshape(shape) if shape is not None else a


class Result:
    """A task's result: ``to_dict()`` is the JSON ``dexcube ... --json``
    writes, ``summary`` the text it prints; attributes give the main
    numbers typed."""

    def __init__(self, data: dict, summary: str = ""):
        self._data = data
        self.summary = summary
        self.termination = data.get("termination")

    def to_dict(self) -> dict:
        """The command's JSON result, as a dict (a copy)."""
        return _json.loads(self.to_json(indent=None))

    def to_json(self, indent: int | None = 2) -> str:
        """The command's JSON result as text (keys sorted, as it writes them)."""
        return _json.dumps(self._data, indent=indent, sort_keys=True, ensure_ascii=False)

    def __getitem__(self, key: str):
        return self._data[key]

    def __repr__(self) -> str:
        return f"<dexcube.{type(self).__name__} {self._brief()}>"

    def _brief(self) -> str:
        return f"termination={self.termination!r}"


class _CubeResult(Result):
    """What a solve and an optimize both give: ``edge`` (certified),
    ``edge_upper`` (proven; None while not), ``center``, ``gap``,
    ``stats``."""

    def __init__(self, data: dict, summary: str = ""):
        super().__init__(data, summary)
        self.edge = data.get("edge")
        self.edge_upper = data.get("edge_upper")
        self.center = _array(data.get("center"))
        self.gap = data.get("gap")
        self.stats = data.get("stats", {})

    def _brief(self) -> str:
        return f"edge={self.edge!r} edge_upper={self.edge_upper!r} termination={self.termination!r}"


class SolveResult(_CubeResult):
    """A largest-cube solve: ``edge`` (certified: the cube of that edge at
    ``center`` is inside), ``edge_upper`` (no larger cube anywhere in the
    region; None while not proven), ``termination``, ``strokes``,
    ``joint_ranges`` (d... (3, 2)), ``psi_range`` (3, 2), ``binding`` (the
    constraint that stops the cube growing), ``stats``."""

    def __init__(self, data: dict, summary: str = ""):
        super().__init__(data, summary)
        self.certified = data.get("certified")
        self.strokes = _array(data.get("strokes"))
        self.joint_ranges = _array(data.get("joint_ranges"))
        self.psi_range = _array(data.get("psi_range"))
        self.binding = data.get("binding")
        self.binding_constraint = (self.binding or {}).get("constraint")


class VerifyResult(Result):
    """verify: ``verdict`` ("inside", "outside", "not_inside" or "unknown";
    the first three proven), ``center``, ``edge``, ``box`` (d, 2),
    ``witness`` (a point not dextrous, for not_inside), ``stats``."""

    def __init__(self, data: dict, summary: str = ""):
        super().__init__(data, summary)
        self.verdict = data.get("verdict")
        self.center = _array(data.get("center"))
        self.edge = data.get("edge")
        self.box = _array(data.get("box"))
        self.witness = data.get("witness")
        self.stats = data.get("stats", {})

    def _brief(self) -> str:
        return f"verdict={self.verdict!r} termination={self.termination!r}"


class PaveResult(Result):
    """A paving: ``inner``, ``boundary``, ``outer``, ``unfinished`` boxes as
    float arrays of shape (n, d, 2) (d = 3, or 2 for a planar machine),
    ``region`` (d, 2), volumes (areas when planar) with their certified
    enclosures ``inner_volume_enclosure`` etc., ``stats``."""

    def __init__(self, data: dict, summary: str = ""):
        super().__init__(data, summary)
        d = data.get("dimension", 3)
        self.dimension = d
        self.region = _array(data.get("region"))
        for kind in ("inner", "boundary", "outer", "unfinished"):
            boxes = data.get(f"{kind}_boxes")
            setattr(self, kind, None if boxes is None else _np.asarray(boxes, dtype=float).reshape(-1, d, 2))
            setattr(self, f"{kind}_volume", data.get(f"{kind}_volume"))
            setattr(self, f"{kind}_volume_enclosure", _array(data.get(f"{kind}_volume_enclosure")))
        self.counts = data.get("boxes", {})
        self.stats = data.get("stats", {})

    def _set_boxes(self, boxes: dict) -> None:
        # The box lists come as arrays (not through JSON); to_dict() lists them again.
        for key, a in boxes.items():
            setattr(self, key[: -len("_boxes")], a)
        self._boxes = boxes

    def to_json(self, indent: int | None = 2) -> str:
        data = dict(self._data)
        for key, a in getattr(self, "_boxes", {}).items():
            data[key] = a.tolist()
        return _json.dumps(data, indent=indent, sort_keys=True, ensure_ascii=False)

    def _brief(self) -> str:
        return (f"inner_volume={self.inner_volume!r} boundary_volume={self.boundary_volume!r} "
                f"termination={self.termination!r}")


class SweepResult(Result):
    """A sweep (one parameter) or a design map (``[[sweep.axes]]``): arrays
    over the grid. ``parameters`` names the axes, ``values[k]`` the k-th
    axis' values, ``shape`` the grid; ``edge``, ``edge_upper``, ``gap`` have
    that shape (NaN for a point not run); ``grid[k]`` the k-th parameter at
    every grid point; ``rows`` the points' SolveResults in grid order (the
    first axis slowest)."""

    def __init__(self, data: dict, summary: str = ""):
        super().__init__(data, summary)
        rows = data.get("rows", [])
        self.rows = [SolveResult(r) for r in rows]
        if "parameters" in data:  # a map
            self.parameters = list(data["parameters"])
            self.shape = tuple(data["shape"])
        else:
            self.parameters = [data["parameter"]]
            self.shape = (int(data.get("stats", {}).get("points", len(rows))),)
        n = int(_np.prod(self.shape))
        k = len(self.parameters)
        grid = _np.full((k, n), _np.nan)
        edge, upper, gap = (_np.full(n, _np.nan) for _ in range(3))
        for i, r in enumerate(rows):
            at = i
            if "index" in r:
                at = int(_np.ravel_multi_index(tuple(r["index"]), self.shape))
            grid[:, at] = r["values"] if "values" in r else [r["value"]]
            edge[at] = _nan(r.get("edge"))
            upper[at] = _nan(r.get("edge_upper"))
            gap[at] = _nan(r.get("gap"))
        self.grid = grid.reshape((k,) + self.shape)
        self.values = [_axis(self.grid[j], j) for j in range(k)]
        self.edge = edge.reshape(self.shape)
        self.edge_upper = upper.reshape(self.shape)
        self.gap = gap.reshape(self.shape)
        self.best = data.get("best")
        self.stats = data.get("stats", {})

    def _brief(self) -> str:
        return f"parameters={self.parameters!r} shape={self.shape!r} termination={self.termination!r}"


def _nan(x):
    return _np.nan if x is None else x


def _axis(g, j):
    # The j-th axis' values: along axis j of the grid, the others at 0.
    index = [0] * g.ndim
    index[j] = slice(None)
    return g[tuple(index)].copy()


class OptimizeResult(_CubeResult):
    """optimize: the largest certified cube over an interval of one design
    parameter. ``edge`` (certified, at the design ``edge_piece`` and
    ``center``), ``edge_upper`` (no design of the range does better),
    ``parameter``, ``range``, ``bracket``, ``pieces``, ``stats``."""

    def __init__(self, data: dict, summary: str = ""):
        super().__init__(data, summary)
        self.parameter = data.get("parameter")
        self.range = data.get("range")
        self.bracket = data.get("bracket")
        self.edge_piece = data.get("edge_piece")
        self.pieces = data.get("pieces", [])


class EvalResult:
    """``Scenario.eval`` at n points, in double precision (not proven), the
    numbers ``dexcube eval --at`` gives at each: ``psi`` (n, 3) ascending,
    ``kappa`` (n,) the condition number psi_3/psi_1, ``joints`` (n, 3) the
    actuator coordinates (rho_i, or t_i = tan(theta_i/2) for the Delta),
    ``clearance`` (n, 3), ``in_cylinders`` (n,) bool, ``margin_psi_min``,
    ``margin_psi_max``, ``margin`` (>= 0 iff dextrous), and where they apply
    ``margin_joint_limits``, ``det_a``, ``det_b``; NaN outside a leg
    cylinder. With ``certified=True``, ``verdict`` (n,) int8: 1 proven
    inside, -1 proven outside, 0 unknown (the thin box at the point)."""

    def __init__(self, arrays: dict):
        self.__dict__.update(arrays)
        self.n = len(arrays["kappa"])

    @property
    def dextrous(self):
        """margin >= 0 (double precision, not proven)."""
        return self.margin >= 0.0

    def __repr__(self) -> str:
        return f"<dexcube.EvalResult n={self.n}>"


_RESULTS = {"largest_cube": SolveResult, "verify": VerifyResult, "pave": PaveResult,
            "sweep": SweepResult, "optimize": OptimizeResult}


# ---------------------------------------------------------------- scenarios

def _literal(x, what: str) -> str:
    if isinstance(x, _Fraction):
        return f"{x.numerator}/{x.denominator}"
    if isinstance(x, bool) or not isinstance(x, (int, float, str, _np.integer, _np.floating)):
        raise TypeError(f"{what}: expected a number or a literal str, got {x!r}")
    if isinstance(x, (float, _np.floating)):
        return repr(float(x))
    return str(x)


class Scenario:
    """A loaded scenario (:func:`load`): the machine, the criterion and the
    task, checked. Methods run the tasks; none changes the scenario."""

    def __init__(self, core):
        self._core = core

    file = property(lambda self: self._core.file, doc="The scenario's file name (or <string>, <dict>).")
    dimension = property(lambda self: self._core.dimension, doc="3, or 2 for a planar machine.")
    kind = property(lambda self: self._core.kind, doc="task.kind: largest_cube, pave, verify, sweep or optimize.")
    description = property(lambda self: self._core.description, doc="The scenario's description.")
    machine = property(lambda self: self._core.machine, doc="The machine, as the command's summary names it.")

    def to_dict(self) -> dict:
        """The scenario as parsed, the ``scenario`` object of every result."""
        return _json.loads(self._core.scenario_json())

    def with_set(self, set: dict) -> "Scenario":
        """The same scenario with more overrides (after its own)."""
        return Scenario(self._core.with_overrides(_overrides(set)))

    def __repr__(self) -> str:
        return f"<dexcube.Scenario {self.file!r} {self.kind} {self.machine}>"

    def _limits(self, threads, time_limit) -> "Scenario":
        more = []
        if threads is not None:
            more.append(("task.threads", str(int(threads)), "--threads"))
        if time_limit is not None:
            more.append(("task.time_limit", _literal(time_limit, "time_limit"), "--time-limit"))
        return Scenario(self._core.with_overrides(more)) if more else self

    def _run(self, task: str, progress, **fields) -> Result:
        request = _core.RunRequest()
        request.task = task
        for k, v in fields.items():
            setattr(request, k, v)
        sink, close = _progress_sink(progress)
        try:
            text, boxes, summary, interrupted = _core.run(self._core, request, sink)
        finally:
            if close is not None:
                close()
        data = _json.loads(text)
        result = _RESULTS.get(data.get("task"), Result)(data, summary)
        if boxes:
            result._set_boxes(boxes)
        if interrupted:
            raise Interrupted(result)
        return result

    def verify(self, center=None, edge=None, *, single: bool = False, time_limit=None,
               certificate: str | _os.PathLike | None = None, progress=None) -> VerifyResult:
        """Is the cube of edge ``edge`` centred at ``center`` inside the
        dextrous workspace? ``dexcube verify --center ... --edge ...``:
        bisects until every piece is proven (``single=True``: one
        verification). Each coordinate is a number or a literal str ("1/3");
        a float is read as its shortest repr. Without them, task.center and
        task.edge. ``certificate``: a path for the proof certificate."""
        more = []
        if center is not None:
            coords = ", ".join(_json.dumps(_literal(c, "center")) for c in center)
            more.append(("task.center", f"[{coords}]", "--center"))
        if edge is not None:
            more.append(("task.edge", _json.dumps(_literal(edge, "edge")), "--edge"))
        s = Scenario(self._core.with_overrides(more)) if more else self
        s = s._limits(None, time_limit)
        return s._run("verify", progress, single=single, certificate=_path(certificate))

    def pave(self, *, threads=None, time_limit=None, boxes: bool = True,
             certificate: str | _os.PathLike | None = None, progress=None) -> PaveResult:
        """Pave the search region (``dexcube pave --boxes``): inner,
        boundary and outer boxes as (n, d, 2) arrays and their volumes with
        certified enclosures. ``boxes=False`` leaves the box lists out."""
        s = self._limits(threads, time_limit)
        return s._run("pave", progress, boxes=boxes, certificate=_path(certificate))

    def solve(self, *, threads=None, time_limit=None, local: str = "nlopt", method: str = "certified",
              samples: int | None = None, pattern: str | None = None,
              certificate: str | _os.PathLike | None = None, csv: str | _os.PathLike | None = None,
              progress=None) -> Result:
        """Run the scenario's own task (``dexcube solve``): a SolveResult
        for largest_cube, a SweepResult for a sweep or a map, an
        OptimizeResult for optimize (and the verify or pave results).
        ``local`` nlopt|ipopt, ``method`` certified|sampling (with
        ``samples`` and ``pattern`` grid|sobol), ``certificate`` and ``csv``
        (a sweep's table) paths, as the command's options."""
        _choice("local", local, ("nlopt", "ipopt"))
        _choice("method", method, ("certified", "sampling"))
        if pattern is not None:
            _choice("pattern", pattern, ("grid", "sobol"))
        sampling = method == "sampling"
        if not sampling and (samples is not None or pattern is not None):
            raise ValueError("samples, pattern: only method='sampling' draws samples")
        if samples is not None and (not isinstance(samples, int) or samples <= 0):
            raise ValueError(f"samples: expected an integer > 0, got {samples!r}")
        s = self._limits(threads, time_limit)
        fields = dict(local=local, sampling=sampling, certificate=_path(certificate), csv=_path(csv))
        if samples is not None:
            fields["samples"] = samples
        if pattern is not None:
            fields["pattern"] = pattern
        return s._run("solve", progress, **fields)

    def sweep(self, **kw) -> SweepResult:
        """solve() for a sweep or design map scenario (task.kind = "sweep"):
        edge, edge_upper over the grid as arrays."""
        if self.kind != "sweep":
            raise ValueError(f"{self.file}: task.kind: sweep() runs a sweep; this scenario's task.kind is {self.kind!r}")
        return self.solve(**kw)

    def optimize(self, **kw) -> OptimizeResult:
        """solve() for an [optimize] scenario (task.kind = "optimize")."""
        if self.kind != "optimize":
            raise ValueError(f"{self.file}: task.kind: optimize() runs [optimize]; this scenario's task.kind is {self.kind!r}")
        return self.solve(**kw)

    def eval(self, points, *, certified: bool = False, threads: int = 0) -> EvalResult:
        """psi, kappa, joint values and margins at every row of ``points``
        (shape (n, d)), in C++ over ``threads`` threads (0: all cores);
        ``certified=True`` also proves each point's verdict."""
        return EvalResult(_core.eval_points(self._core, points, certified, int(threads)))


def _path(p) -> str:
    return "" if p is None else _os.fspath(p)


def _choice(name: str, value, words) -> None:
    if value not in words:
        raise ValueError(f"{name}: unknown value {value!r}; expected " + " or ".join(words))
