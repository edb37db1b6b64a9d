# Type stub of the dexcube package (python/dexcube/__init__.py), so that an
# editor completes and checks calls. Arrays are numpy float64 unless said.
import os
from fractions import Fraction
from typing import Any, Callable, Literal, Mapping, Sequence, Union

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
Number = Union[int, float, str, Fraction]
PathLike = Union[str, os.PathLike[str]]
Progress = Union[None, bool, Callable[[str], Any]]

__all__: list[str]

class ScenarioError(ValueError):
    file: str
    key: str
    message: str

class Interrupted(KeyboardInterrupt):
    result: Result
    def __init__(self, result: Result) -> None: ...

def version() -> str: ...
def load(source: Union[PathLike, str, Mapping[str, Any]], set: Mapping[str, Any] | None = ...) -> Scenario: ...

class Result:
    summary: str
    termination: str | None
    def __init__(self, data: dict[str, Any], summary: str = ...) -> None: ...
    def to_dict(self) -> dict[str, Any]: ...
    def to_json(self, indent: int | None = ...) -> str: ...
    def __getitem__(self, key: str) -> Any: ...

class _CubeResult(Result):
    edge: float | None
    edge_upper: float | None
    center: FloatArray | None
    gap: float | None
    stats: dict[str, Any]

class SolveResult(_CubeResult):
    certified: bool | None
    strokes: FloatArray | None
    joint_ranges: FloatArray | None
    psi_range: FloatArray | None
    binding: dict[str, Any] | None
    binding_constraint: str | None

class VerifyResult(Result):
    verdict: Literal["inside", "outside", "not_inside", "unknown"]
    center: FloatArray | None
    edge: float | None
    box: FloatArray | None
    witness: dict[str, Any] | None
    stats: dict[str, Any]

class PaveResult(Result):
    dimension: int
    region: FloatArray | None
    inner: FloatArray | None
    boundary: FloatArray | None
    outer: FloatArray | None
    unfinished: FloatArray | None
    inner_volume: float
    boundary_volume: float
    outer_volume: float | None
    unfinished_volume: float
    inner_volume_enclosure: FloatArray
    boundary_volume_enclosure: FloatArray
    outer_volume_enclosure: FloatArray | None
    unfinished_volume_enclosure: FloatArray
    counts: dict[str, int]
    stats: dict[str, Any]

class SweepResult(Result):
    parameters: list[str]
    shape: tuple[int, ...]
    grid: FloatArray
    values: list[FloatArray]
    edge: FloatArray
    edge_upper: FloatArray
    gap: FloatArray
    rows: list[SolveResult]
    best: dict[str, Any] | None
    stats: dict[str, Any]

class OptimizeResult(_CubeResult):
    parameter: str | None
    range: dict[str, Any] | None
    bracket: dict[str, Any] | None
    edge_piece: dict[str, Any] | None
    pieces: list[dict[str, Any]]

class EvalResult:
    n: int
    psi: FloatArray
    kappa: FloatArray
    joints: FloatArray
    clearance: FloatArray
    in_cylinders: npt.NDArray[np.bool_]
    margin_psi_min: FloatArray
    margin_psi_max: FloatArray
    margin: FloatArray
    margin_joint_limits: FloatArray
    det_a: FloatArray
    det_b: FloatArray
    verdict: npt.NDArray[np.int8]
    @property
    def dextrous(self) -> npt.NDArray[np.bool_]: ...

class Scenario:
    @property
    def file(self) -> str: ...
    @property
    def dimension(self) -> int: ...
    @property
    def kind(self) -> Literal["largest_cube", "pave", "verify", "sweep", "optimize"]: ...
    @property
    def description(self) -> str: ...
    @property
    def machine(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    def with_set(self, set: Mapping[str, Any]) -> Scenario: ...
    def verify(self, center: Sequence[Number] | None = ..., edge: Number | None = ..., *, single: bool = ...,
               time_limit: float | None = ..., certificate: PathLike | None = ...,
               progress: Progress = ...) -> VerifyResult: ...
    def pave(self, *, threads: int | None = ..., time_limit: float | None = ..., boxes: bool = ...,
             certificate: PathLike | None = ..., progress: Progress = ...) -> PaveResult: ...
    def solve(self, *, threads: int | None = ..., time_limit: float | None = ...,
              local: Literal["nlopt", "ipopt"] = ..., method: Literal["certified", "sampling"] = ...,
              samples: int | None = ..., pattern: Literal["grid", "sobol"] | None = ...,
              certificate: PathLike | None = ..., csv: PathLike | None = ...,
              progress: Progress = ...) -> Result: ...
    def sweep(self, *, threads: int | None = ..., time_limit: float | None = ..., local: Literal["nlopt", "ipopt"] = ...,
              csv: PathLike | None = ..., progress: Progress = ...) -> SweepResult: ...
    def optimize(self, *, threads: int | None = ..., time_limit: float | None = ...,
                 local: Literal["nlopt", "ipopt"] = ..., progress: Progress = ...) -> OptimizeResult: ...
    def eval(self, points: npt.ArrayLike, *, certified: bool = ..., threads: int = ...) -> EvalResult: ...
