"""The built-in models (include/sdmesh/generate.h), as `sdmesh generate` makes them:
deterministic for a given seed, the same parameters and defaults. Each returns a
Model; a parameter out of range raises InputError."""

from . import _sdmesh
from ._model import Model

__all__ = ["plane_holes", "square_lattice", "hex_lattice", "torus", "cylinder_sphere", "cylinder_cuboid",
           "sphere_cap", "sphere_cap_rho_for_triangles", "SPHERE_CAP_TRIANGLES"]

#: The triangle count of the paper's Fig. 13, sphere_cap()'s default.
SPHERE_CAP_TRIANGLES = _sdmesh.SPHERE_CAP_TRIANGLES


def plane_holes(rho=0.01, seed=1):
    """A plane domain: a non-convex 7-gon in [0,1]x[0,1.2] with three holes,
    boundary points at spacing about rho, interior points on a jittered grid
    (about 0.985 / rho^2 points). One patch, tag 1."""
    return Model._from_parts(_sdmesh.generate_plane_holes(float(rho), int(seed)))


def square_lattice(n=50, h=1.0):
    """The (n+1)^2 points of an n x n square grid of spacing h (co-circular
    quadruples everywhere). One patch, tag 1."""
    return Model._from_parts(_sdmesh.generate_square_lattice(int(n), float(h)))


def hex_lattice(n=50, h=1.0):
    """A triangle lattice of spacing h clipped to a hexagon of side n*h,
    3n(n+1)+1 points (co-circular sextuples). One patch, tag 1."""
    return Model._from_parts(_sdmesh.generate_hex_lattice(int(n), float(h)))


def torus(rho=0.35):
    """A closed torus (major radius 2, minor radius 1) in 8 patches, points at
    spacing about rho (paper Fig. 9: 0.35, 684 points); rho in (0, 1]."""
    return Model._from_parts(_sdmesh.generate_torus(float(rho)))


def cylinder_sphere(rho=0.09):
    """A cylinder of radius 1 and height 2, open at the bottom, capped by a part of
    a sphere of radius 1.25 (paper Fig. 11: 0.09, 2190 points); 4 patches; rho in
    (0, 0.5]."""
    return Model._from_parts(_sdmesh.generate_cylinder_sphere(float(rho)))


def cylinder_cuboid(rho=0.15):
    """A box with a cylinder on its top face closed by a lid, a closed solid in 10
    patches (paper Fig. 12: 0.15, 1058 points); rho in (0, 0.25]."""
    return Model._from_parts(_sdmesh.generate_cylinder_cuboid(float(rho)))


def sphere_cap(rho=None, triangles=None):
    """The unit sphere up to 60 degrees from the pole in 3 sectors, rim free (paper
    Fig. 13). Give rho (at most 0.5) or triangles (the rho that meshes to about
    that many triangles, 33 to 4e7; default SPHERE_CAP_TRIANGLES, 5248 points),
    not both."""
    if rho is not None and triangles is not None:
        raise ValueError("sphere_cap takes rho or triangles, not both")
    if rho is None:
        rho = sphere_cap_rho_for_triangles(SPHERE_CAP_TRIANGLES if triangles is None else triangles)
    return Model._from_parts(_sdmesh.generate_sphere_cap(float(rho)))


def sphere_cap_rho_for_triangles(n_triangles):
    """The rho for which sphere_cap() gives about n_triangles triangles."""
    return _sdmesh.sphere_cap_rho_for_triangles(float(n_triangles))
