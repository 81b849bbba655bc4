"""The multipatch model (include/sdmesh/model.h) on numpy arrays."""

import os

import numpy as np

from . import _sdmesh
from ._errors import InputError

__all__ = ["Model", "read"]

_UINT32_MAX = 0xFFFFFFFF


def _points(points):
    """points as an (N, 3) C-contiguous float64 array: the same object when it is
    one already, else converted once."""
    a = np.asarray(points)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"points must be an (N, 3) array, got shape {a.shape}")
    if a.dtype == np.float64 and a.flags.c_contiguous and a.flags.aligned:
        return a
    if a.dtype.kind not in "iuf":
        raise TypeError(f"points must hold numbers, got dtype {a.dtype}")
    return np.ascontiguousarray(a, dtype=np.float64)


def _indices(values, what):
    """A curve's point indices as a 1-D uint32 array, checked to fit."""
    a = np.asarray(values)
    if a.size == 0:
        a = a.astype(np.int64)
    if a.ndim != 1 or a.dtype.kind not in "iu":
        raise TypeError(f"{what} must be a 1-D sequence of integers")
    if a.size and (int(a.min()) < 0 or int(a.max()) > _UINT32_MAX):
        bad = int(a.min()) if int(a.min()) < 0 else int(a.max())
        problem = f"{what}: point index {bad} out of range"
        raise InputError("<model>: " + problem, problem=problem)
    return np.ascontiguousarray(a, dtype=np.uint32)


def _patch(patch, p):
    """A patch as {"tag": int, "loops": [[signed 1-based curve references]]}."""
    if isinstance(patch, dict):
        tag, loops = int(patch.get("tag", p + 1)), patch["loops"]
    else:
        tag, loops = p + 1, patch
    out = []
    for l, loop in enumerate(loops):
        refs = [int(r) for r in loop]
        for r in refs:
            if r == 0 or abs(r) - 1 > _UINT32_MAX:
                problem = (f"patch {p}, loop {l + 1}: curve reference {r} (references are signed and "
                           f"1-based: k for curve k-1 as written, -k reversed)")
                raise InputError("<model>: " + problem, problem=problem)
        out.append(refs)
    return {"tag": tag, "loops": out}


def _owner(owner, points, curves, n_patches):
    """owner as an int32 array; None: -1 on the curves and 0 elsewhere, for one-patch
    models (the C++ make_model()'s rule)."""
    n = len(points)
    if owner is None:
        if n_patches > 1:
            problem = (f"owner is needed for a model of {n_patches} patches (which patch holds each "
                       "interior point)")
            raise InputError("<model>: " + problem, problem=problem)
        a = np.zeros(n, dtype=np.int32)
        for c in curves:
            a[c[c < n]] = -1
        return a
    a = np.asarray(owner)
    if a.ndim != 1 or a.dtype.kind not in "iu":
        raise TypeError("owner must be a 1-D sequence of integers")
    return np.ascontiguousarray(a, dtype=np.int32)


class Model:
    """A multipatch surface as given: points, boundary curves through them shared by
    patches, and patches bounded by loops of those curves (MPC 1, docs/formats.md).
    Every point becomes vertex i of the mesh.

    ``points``: an (N, 3) array of coordinates. A C-contiguous float64 array is
    used as it is (``model.points is points``; the model sees later changes to it);
    anything else is converted once. ``curves``: a list of integer sequences, each
    a polyline through point indices (closed when the first equals the last).
    ``patches``: a list of patches, each a list of loops (or a dict ``{"tag": T,
    "loops": loops}``; the tag defaults to the patch's index + 1); a loop is a list
    of signed 1-based curve references as in MPC files (``k``: curve k-1 as
    written, ``-k``: reversed), outer loops counter-clockwise seen from the side
    the patch's normal points to, holes clockwise. ``owner``: per point, the
    0-based patch whose interior holds it, -1 for a point on a curve; None (one
    patch only) derives it.

    ``file``: the file a model was read from (empty otherwise).

    The constructor runs the library's check_model() (the MPC rules) and raises
    InputError with its message."""

    __slots__ = ("_points", "curves", "patches", "owner", "file")

    def __init__(self, points, curves, patches, owner=None):
        """Builds and checks the model (see the class's docstring)."""
        pts = _points(points)
        self._points = pts
        self.curves = [_indices(c, f"curve {i + 1}") for i, c in enumerate(curves)]
        self.patches = [_patch(p, i) for i, p in enumerate(patches)]
        self.owner = _owner(owner, pts, self.curves, len(self.patches))
        self.file = ""
        self.check()

    @classmethod
    def _from_parts(cls, parts):
        """A Model of the parts the C++ module returns (already checked)."""
        m = cls.__new__(cls)
        m._points = parts["points"]
        m.curves = parts["curves"]
        m.patches = parts["patches"]
        m.owner = parts["owner"]
        m.file = parts.get("file", "")
        return m

    @property
    def points(self):
        """The (N, 3) float64 coordinates (C order); row i is point i."""
        return self._points

    @property
    def n_points(self):
        """The number of points."""
        return len(self._points)

    @property
    def is_plane(self):
        """True when every point has z == 0 exactly (a plane domain)."""
        return bool(np.all(self._points[:, 2] == 0))

    def _parts(self):
        """The positional arguments of the C++ module's model functions."""
        return (self._points, self.curves, self.patches, self.owner)

    def check(self):
        """Runs the library's check_model() on the model as it is now: raises
        InputError naming the offending record."""
        _sdmesh.check_model(*self._parts())

    def write(self, path):
        """Writes the model as MPC 1 text (the format `sdmesh generate` writes; the
        only model format the library writes), atomically. Raises InputError for
        another extension or an invalid model, IoError when it cannot write."""
        path = os.fspath(path)
        if os.path.splitext(path)[1].lower() != ".mpc":
            problem = "models are written as .mpc (MPC 1) only"
            raise InputError(f"{path}: {problem}", file=path, problem=problem)
        _sdmesh.write_mpc(path, *self._parts())

    def __repr__(self):
        return f"sdmesh.Model({self.n_points} points, {len(self.curves)} curves, {len(self.patches)} patches)"


def read(path):
    """Reads a model from a .mpc (MPC 1), .poly (Triangle) or .msh (Gmsh 4.1, ASCII
    or binary) file, as `sdmesh mesh` does (check_model() and the patches'
    geometric checks included). The points come in an array that owns the
    library's own buffer (no copy). Raises InputError (``file``, ``line`` or
    ``byte_offset``, ``problem``) or IoError."""
    return Model._from_parts(_sdmesh.read_model(os.fspath(path)))
