import os
from fractions import Fraction
from typing import Callable, Dict, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

PIXEL_COLOURS: Tuple[str, ...]
VERTEX_KINDS: Tuple[str, ...]
EDGE_COLOURS: Tuple[str, ...]

_Box = Tuple[Fraction, Fraction, Fraction, Fraction]
_Width = Union[int, Fraction, str, float]
_StepProgress = Optional[Callable[[str], object]]

class Polynomial:
    text: str
    exponents: npt.NDArray[np.int64]
    coefficients: List[int]
    @property
    def terms(self) -> int: ...
    @property
    def total_degree(self) -> int: ...
    @property
    def degree_u(self) -> int: ...
    @property
    def degree_v(self) -> int: ...
    def __call__(self, u: Union[int, Fraction], v: Union[int, Fraction]) -> Fraction: ...

class Surface:
    def __init__(self, text: str, source: str = ..., *, max_degree: int = ...) -> None: ...
    @property
    def kind(self) -> str: ...
    @property
    def domain(self) -> _Box: ...
    @property
    def x(self) -> str: ...
    @property
    def y(self) -> str: ...
    @property
    def z(self) -> str: ...
    @property
    def total_degree(self) -> int: ...

def parse_surface(text: str, source: str = ..., *, max_degree: int = ...) -> Surface: ...
def read_surface(path: Union[str, os.PathLike], *, max_degree: int = ...) -> Surface: ...

class RidgeCurve:
    surface: Surface
    P: Polynomial
    detI_power: int
    seconds: float
    @property
    def a(self) -> Polynomial: ...
    @property
    def b(self) -> Polynomial: ...
    @property
    def ap(self) -> Polynomial: ...
    @property
    def bp(self) -> Polynomial: ...

_SurfaceArg = Union[Surface, str, os.PathLike]

def ridge_curve(
    surface: _SurfaceArg, *, check: str = ..., time_limit: Optional[float] = ..., progress: _StepProgress = ...
) -> RidgeCurve: ...
def turning_curve(
    curve: Union[RidgeCurve, _SurfaceArg],
    *,
    check: str = ...,
    time_limit: Optional[float] = ...,
    progress: _StepProgress = ...,
) -> Polynomial: ...

class Umbilics:
    complex_solutions: int
    real_solutions: int
    in_domain: int
    boxes: List[_Box]
    ridges: npt.NDArray[np.int32]
    method: str
    resultant_degree: int
    eliminant_degree: int
    seconds: float
    @property
    def centres(self) -> npt.NDArray[np.float64]: ...
    def json(self) -> str: ...
    def write_json(self, path: Union[str, os.PathLike]) -> None: ...

def umbilics(
    surface: _SurfaceArg, *, width: _Width = ..., time_limit: Optional[float] = ..., progress: _StepProgress = ...
) -> Umbilics: ...

class Plot:
    flags: npt.NDArray[np.uint8]
    lit: npt.NDArray[np.int32]
    counts: Dict[str, float]
    @property
    def resolution(self) -> int: ...
    def image(self) -> npt.NDArray[np.uint8]: ...

def plot(
    curve: Union[RidgeCurve, _SurfaceArg],
    *,
    resolution: int = ...,
    threads: int = ...,
    progress: Optional[Callable[[int, int], object]] = ...,
) -> Plot: ...

class Topology:
    kind: npt.NDArray[np.int32]
    boxes: List[_Box]
    positions: List[Tuple[Fraction, Fraction]]
    edges: npt.NDArray[np.int32]
    edge_color: npt.NDArray[np.int32]
    counts: Dict[str, int]
    components: int
    systems: Dict[str, Dict[str, int]]
    degree_violations: List[str]
    fibres: str
    fibres_choice: str
    def json(self) -> str: ...
    def svg(self) -> str: ...
    def obj(self) -> str: ...
    def write_json(self, path: Union[str, os.PathLike]) -> None: ...
    def write_svg(self, path: Union[str, os.PathLike]) -> None: ...
    def write_obj(self, path: Union[str, os.PathLike]) -> None: ...

def topology(
    surface: _SurfaceArg,
    *,
    width: _Width = ...,
    threads: int = ...,
    time_limit: Optional[float] = ...,
    progress: _StepProgress = ...,
) -> Topology: ...

def view(
    surface: _SurfaceArg,
    path: Union[str, os.PathLike],
    *,
    topology: Optional[Topology] = ...,
    grid: int = ...,
    up: str = ...,
    title: Optional[str] = ...,
    deflate: bool = ...,
) -> None: ...
