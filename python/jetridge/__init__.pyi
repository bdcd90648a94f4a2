import os
from typing import Callable, Literal, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import polysurf as polysurf

__version__: str
FLAGS: dict[str, int]
MAX_DEGREE: int
UMBILIC_KINDS: Tuple[str, str, str]
COLORS: Tuple[str, str]
TYPES: Tuple[str, str, str]
CLASSES: Tuple[str, str, str, str]
CLASS_RGB: npt.NDArray[np.uint8]

_Path = Union[str, os.PathLike]
_Float3 = npt.ArrayLike  # (n, 3) float64 or float32
_Index3 = npt.ArrayLike  # (m, 3) int32 or int64
_Progress = Optional[Callable[[int, int], object]]

def read_mesh(path: _Path, *, lenient: bool = ...) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int32]]: ...
def read_points(path: _Path) -> Tuple[npt.NDArray[np.float64], Optional[npt.NDArray[np.float64]]]: ...
def write_off(path: _Path, V: _Float3, F: _Index3) -> None: ...
def write_curvature(path: _Path, V: _Float3, result: Curvature, F: Optional[_Index3] = ...) -> None: ...

class Curvature:
    data: np.ndarray
    seconds: float
    def __len__(self) -> int: ...
    @property
    def normal(self) -> npt.NDArray[np.float64]: ...
    @property
    def k1(self) -> npt.NDArray[np.float64]: ...
    @property
    def k2(self) -> npt.NDArray[np.float64]: ...
    @property
    def d1(self) -> npt.NDArray[np.float64]: ...
    @property
    def d2(self) -> npt.NDArray[np.float64]: ...
    @property
    def b(self) -> npt.NDArray[np.float64]: ...
    @property
    def c(self) -> npt.NDArray[np.float64]: ...
    @property
    def P1(self) -> npt.NDArray[np.float64]: ...
    @property
    def P2(self) -> npt.NDArray[np.float64]: ...
    @property
    def cond(self) -> npt.NDArray[np.float64]: ...
    @property
    def sigma_min(self) -> npt.NDArray[np.float64]: ...
    @property
    def degree(self) -> npt.NDArray[np.int32]: ...
    @property
    def flags(self) -> npt.NDArray[np.uint32]: ...
    @property
    def origin(self) -> npt.NDArray[np.float64]: ...
    @property
    def mean_curvature(self) -> npt.NDArray[np.float64]: ...
    @property
    def gaussian_curvature(self) -> npt.NDArray[np.float64]: ...
    @property
    def shape_index(self) -> npt.NDArray[np.float64]: ...
    @property
    def curvedness(self) -> npt.NDArray[np.float64]: ...

def curvature(
    V: _Float3,
    F: Optional[_Index3] = ...,
    *,
    degree: int = ...,
    monge_degree: Optional[int] = ...,
    fit: Literal["approx", "interp"] = ...,
    frame: Literal["pca", "axis"] = ...,
    rings: Optional[int] = ...,
    neighbors: Optional[int] = ...,
    radius: Union[float, str, None] = ...,
    threads: int = ...,
    max_condition: float = ...,
    normals: Optional[_Float3] = ...,
    lenient: bool = ...,
    progress: _Progress = ...,
) -> Curvature: ...

class Ridges:
    umbilic_positions: npt.NDArray[np.float64]
    umbilic_triangle: npt.NDArray[np.int32]
    umbilic_index: npt.NDArray[np.float64]
    umbilic_kind: npt.NDArray[np.uint8]
    umbilic_ridges: npt.NDArray[np.uint8]
    umbilic_symmetric: npt.NDArray[np.bool_]
    umbilic_k1_minus_k2: npt.NDArray[np.float64]
    umbilic_patches: npt.NDArray[np.int32]
    umbilic_patch_offsets: npt.NDArray[np.int32]
    points: npt.NDArray[np.float64]
    point_faces: npt.NDArray[np.int32]
    offsets: npt.NDArray[np.int64]
    color: npt.NDArray[np.uint8]
    type: npt.NDArray[np.uint8]
    length: npt.NDArray[np.float64]
    strength: npt.NDArray[np.float64]
    sharpness: npt.NDArray[np.float64]
    closed: npt.NDArray[np.bool_]
    crest: npt.NDArray[np.bool_]
    line_umbilics: npt.NDArray[np.int32]
    segments: npt.NDArray[np.int64]
    segment_type: npt.NDArray[np.uint8]
    segment_class: npt.NDArray[np.uint8]
    segment_line: npt.NDArray[np.int32]
    turning_points: npt.NDArray[np.float64]
    purple_points: npt.NDArray[np.float64]
    odd_triangles: int
    model_size: float
    timings_s: dict[str, float]
    def line(self, l: int) -> npt.NDArray[np.float64]: ...
    def report_json(self, input: str = ...) -> str: ...
    def write_report(self, path: _Path, input: str = ...) -> None: ...
    def write(self, path: _Path, *, binary: bool = ...) -> None: ...
    def render(
        self,
        *,
        width: int = ...,
        height: int = ...,
        view: Optional[Tuple[float, float]] = ...,
        white: bool = ...,
        legend: bool = ...,
        turning_points: bool = ...,
        purple_points: bool = ...,
        threads: int = ...,
    ) -> npt.NDArray[np.uint8]: ...
    def write_png(self, path: _Path, **render_options: object) -> None: ...
    def to_open3d(self) -> object: ...
    def to_meshio(self) -> object: ...

def ridges(
    V: _Float3,
    F: _Index3,
    *,
    degree: int = ...,
    monge_degree: Optional[int] = ...,
    fit: Literal["approx", "interp"] = ...,
    frame: Literal["pca", "axis"] = ...,
    rings: Optional[int] = ...,
    neighbors: Optional[int] = ...,
    radius: Union[float, str, None] = ...,
    tag: Literal[3, 4] = ...,
    umbilic_patch: float = ...,
    filter: Optional[Literal["strength", "sharpness"]] = ...,
    threshold: Optional[float] = ...,
    crest: bool = ...,
    umbilic_method: Literal["auto", "thesis", "regions"] = ...,
    threads: int = ...,
    max_condition: float = ...,
    curvature: Optional[Curvature] = ...,
    lenient: bool = ...,
    progress: _Progress = ...,
) -> Ridges: ...

def view(
    path: Union[str, os.PathLike],
    V: _Float3,
    F: _Index3,
    *,
    curvature: Union[Curvature, None, Literal[False]] = ...,
    ridges: Optional[Ridges] = ...,
    up: str = ...,
    title: str = ...,
    deflate: bool = ...,
) -> None: ...
