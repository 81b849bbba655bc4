"""sdmesh: triangulate points on plane domains and multipatch surfaces with the
semi-Delaunay advancing front; every input point becomes a vertex.

    import sdmesh
    model = sdmesh.generate.torus(rho=0.35)
    result = sdmesh.mesh(model)
    assert sdmesh.check(model, result)["ok"]
    result.write("torus.obj")

The C++ library does the work (sdmesh._sdmesh); arrays are numpy arrays."""

from . import generate
from ._errors import Cancelled, Error, InputError, IoError, MeshError
from ._mesh import Progress, Result, check, mesh, read_mesh
from ._model import Model, read
from ._sdmesh import version as __version__

__all__ = ["Model", "Result", "Progress", "read", "read_mesh", "mesh", "check", "generate", "Error",
           "InputError", "IoError", "MeshError", "Cancelled", "__version__"]
