"""Type stubs of the sdmesh package (see the docstrings of sdmesh's objects)."""

from os import PathLike
from typing import Any, Callable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import generate as generate

__version__: str

_Path = Union[str, PathLike[str]]
_Loops = Sequence[Sequence[int]]

class Error(Exception): ...

class InputError(Error):
    file: str
    line: int
    byte_offset: int
    problem: str
    def __init__(self, message: str, file: str = ..., line: int = ..., byte_offset: int = ..., problem: str = ...) -> None: ...

class IoError(Error):
    file: str
    def __init__(self, message: str, file: str = ...) -> None: ...

class MeshError(Error):
    patch: int
    front: list[tuple[int, int]]
    def __init__(self, message: str, patch: int = ..., front: Sequence[tuple[int, int]] = ...) -> None: ...

class Cancelled(Error): ...

class Progress:
    @property
    def fraction(self) -> float: ...
    @property
    def patches_done(self) -> int: ...
    @property
    def n_patches(self) -> int: ...
    @property
    def points_placed(self) -> int: ...
    @property
    def n_points(self) -> int: ...

class Model:
    curves: list[npt.NDArray[np.uint32]]
    patches: list[dict[str, Any]]
    owner: npt.NDArray[np.int32]
    file: str
    def __init__(self, points: npt.ArrayLike, curves: Sequence[npt.ArrayLike],
                 patches: Sequence[Union[_Loops, dict[str, Any]]], owner: Optional[npt.ArrayLike] = ...) -> None: ...
    @property
    def points(self) -> npt.NDArray[np.float64]: ...
    @property
    def n_points(self) -> int: ...
    @property
    def is_plane(self) -> bool: ...
    def check(self) -> None: ...
    def write(self, path: _Path) -> None: ...

class Result:
    model: Model
    triangles: npt.NDArray[np.int32]
    triangle_patch: npt.NDArray[np.int32]
    flipped_patches: list[int]
    patches: list[dict[str, Any]]
    parts: list[dict[str, Any]]
    seconds_mesh: float
    seconds_stitch: float
    def __init__(self, model: Model, triangles: npt.ArrayLike, triangle_patch: npt.ArrayLike,
                 flipped_patches: Sequence[int] = ..., patches: Sequence[dict[str, Any]] = ...,
                 parts: Sequence[dict[str, Any]] = ..., seconds_mesh: float = ..., seconds_stitch: float = ...) -> None: ...
    @property
    def n_triangles(self) -> int: ...
    def triangle_tags(self) -> npt.NDArray[np.int64]: ...
    def write(self, path: _Path) -> None: ...
    def to_meshio(self) -> Any: ...
    def check(self) -> dict[str, Any]: ...

def read(path: _Path) -> Model: ...
def read_mesh(path: _Path, model: Model) -> Result: ...
def mesh(model: Model, threads: int = ..., orientation: str = ..., keep_going: bool = ...,
         progress: Optional[Callable[[Progress], Optional[bool]]] = ...) -> Result: ...
def check(model: Model, triangles: Union[Result, npt.ArrayLike], triangle_patch: Optional[npt.ArrayLike] = ...,
          flipped_patches: Optional[Sequence[int]] = ...) -> dict[str, Any]: ...
