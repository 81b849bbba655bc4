"""Meshing a model, the result, and the independent check (include/sdmesh/mesh.h,
validate.h, io.h)."""

import os

import numpy as np

from . import _sdmesh
from ._model import Model

__all__ = ["Result", "mesh", "check", "read_mesh", "Progress"]

Progress = _sdmesh.Progress


class Result:
    """The mesh of a model: what mesh() returns (or read_mesh() reads).

    ``triangles``: an (M, 3) int32 array of point indices, counter-clockwise seen
    from the patch normal and consistently oriented across seams; triangles of
    patch p come before those of p + 1. ``triangle_patch``: (M,) int32, each
    triangle's 0-based patch. ``flipped_patches``: the patches whose triangles run
    against their loops (see ``parts`` for why). ``patches``: one dict per patch
    (``tag``, ``points``, ``triangles``, ``seconds``, ``seconds_stitch``,
    ``min_angle_deg``, ``delaunay_violations``, ``repair_flips``, ``deferred``,
    ``reach_growths``, ``recovered_regions``, ``recovered_points``, ``error``: empty
    unless the patch failed under keep_going). ``parts``: one dict per connected
    part (``patches``, ``flipped``, ``closed``, ``area``, ``volume_before``,
    ``volume_after``, ``reason``). ``model``: the model it meshes.
    ``seconds_mesh``: wall time of meshing the patches; ``seconds_stitch``: of
    orienting and stitching them after that (0 for a mesh read from a file)."""

    __slots__ = ("model", "triangles", "triangle_patch", "flipped_patches", "patches", "parts",
                 "seconds_mesh", "seconds_stitch")

    def __init__(self, model, triangles, triangle_patch, flipped_patches=(), patches=(), parts=(),
                 seconds_mesh=0.0, seconds_stitch=0.0):
        """A Result of the arrays given (mesh() and read_mesh() make them)."""
        self.model = model
        self.triangles = triangles
        self.triangle_patch = triangle_patch
        self.flipped_patches = list(flipped_patches)
        self.patches = list(patches)
        self.parts = list(parts)
        self.seconds_mesh = seconds_mesh
        self.seconds_stitch = seconds_stitch

    @property
    def n_triangles(self):
        """The number of triangles."""
        return len(self.triangles)

    def triangle_tags(self):
        """Each triangle's patch tag (the model's ``tag``), an (M,) int array."""
        tags = np.array([p["tag"] for p in self.model.patches], dtype=np.int64)
        return tags[self.triangle_patch] if len(tags) else np.zeros(0, dtype=np.int64)

    def write(self, path):
        """Writes the mesh as .obj, .off, .ply, .stl, .msh or .vtk by the extension
        (vertex i = point i, except STL), atomically, exactly as `sdmesh mesh -o`
        writes it. Raises InputError (unknown extension) or IoError."""
        _sdmesh.write_mesh(os.fspath(path), *self.model._parts(), self.triangles, self.triangle_patch,
                           self.flipped_patches)

    def to_meshio(self):
        """The mesh as a meshio.Mesh: the model's points, one "triangle" cell block,
        the patch tag of each triangle as cell data "patch_tag" (as the .vtk
        output names it)."""
        import meshio

        return meshio.Mesh(self.model.points, [("triangle", np.asarray(self.triangles))],
                           cell_data={"patch_tag": [self.triangle_tags()]})

    def check(self):
        """check(self.model, self): the certificate of this mesh."""
        return check(self.model, self)

    def __repr__(self):
        return f"sdmesh.Result({self.n_triangles} triangles, {len(self.patches)} patches)"


_ORIENTATIONS = ("outward", "inward", "loops")


def mesh(model, threads=0, orientation="outward", keep_going=False, progress=None):
    """Meshes every patch of the model (the library's mesh(), through its Eigen
    overload: the points go to C++ without a copy) and returns a Result.

    ``threads``: worker threads, 0 = every core. ``orientation``: "outward" (closed
    parts' normals point out), "inward" or "loops" (seams agree, no volume rule).
    ``keep_going``: a failing patch keeps its error in its report and contributes
    no triangles instead of raising MeshError. ``progress``: called as
    ``progress(p)`` (p: a Progress: ``fraction``, ``patches_done``, ``n_patches``,
    ``points_placed``, ``n_points``; fraction = points_placed / n_points, never
    going back) after each patch and every 0.1 s while patches are meshed (the
    points their fronts have placed, so one big patch moves too), from a thread
    other than the caller's with the GIL held, one call at a time; returning False
    stops the mesh (Cancelled); an exception it raises stops the mesh and is raised
    here.

    The GIL is released while meshing, so other Python threads run meanwhile;
    Ctrl-C (KeyboardInterrupt) stops the mesh within a fraction of a second.
    Raises InputError, MeshError, Cancelled; ValueError for a bad option."""
    if not isinstance(model, Model):
        raise TypeError(f"model must be an sdmesh.Model, got {type(model).__name__}")
    if orientation not in _ORIENTATIONS:
        raise ValueError(f"orientation must be 'outward', 'inward' or 'loops', got {orientation!r}")
    r = _sdmesh.mesh(*model._parts(), int(threads), orientation, bool(keep_going), progress)
    return Result(model, r["triangles"], r["triangle_patch"], r["flipped_patches"], r["patches"], r["parts"],
                  r["seconds_mesh"], r["seconds_stitch"])


def check(model, triangles, triangle_patch=None, flipped_patches=None):
    """Validates a mesh against its model (the library's validate(), what `sdmesh
    check` prints) and returns the certificate as a dict: ``ok`` and the counts
    ``lost_points``, ``bad_orientation``, ``missing_boundary``, ``missing_constraints``,
    ``nonmanifold_edges``, ``open_interior_edges``, ``delaunay_violations``,
    ``degenerate``, ``folds``, ``nonmanifold_vertices``, ``intersections``,
    ``foreign_triangles``, ``bad_euler``, ``patches_with_genus``, ``sharp_edges``,
    ``free_edges``, ``euler_characteristic``, then ``area_mesh``, ``area_domain``,
    ``area_matches``, ``min_angle_deg``, ``angle_p01_deg``, ``messages``,
    ``failures`` (describe_failures(), empty when ok), the per-patch lists
    ``patch_min_angle_deg``, ``patch_delaunay_violations``,
    ``patch_euler_characteristic``, ``patch_genus`` and the ``flipped_patches``
    checked against.

    ``triangles``: a Result (its triangle_patch and flipped_patches are used) or an
    (M, 3) array of point indices. For an array, each triangle's patch is
    ``triangle_patch`` when given, else found as `sdmesh check` finds it for a
    mesh file; ``flipped_patches`` when given, else inferred as `sdmesh check`
    does."""
    if isinstance(triangles, Result):
        if triangle_patch is None:
            triangle_patch = triangles.triangle_patch
        if flipped_patches is None:
            flipped_patches = triangles.flipped_patches
        triangles = triangles.triangles
    return _sdmesh.validate(*model._parts(), np.asarray(triangles), triangle_patch, flipped_patches)


def read_mesh(path, model):
    """Reads a triangle mesh of the model from .obj or .off (vertex i exactly at
    point i, as Result.write() writes it) as `sdmesh check` does: a Result with the
    triangles in file order, each triangle's patch and the flipped patches inferred
    from the triangles (no reports).
    Raises InputError (``file``, ``line``) or IoError."""
    r = _sdmesh.read_mesh(os.fspath(path), *model._parts())
    return Result(model, r["triangles"], r["triangle_patch"], r["flipped_patches"])
