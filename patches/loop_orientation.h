#pragma once
/// Loops made to agree with each other where a reader cannot trust their signs
/// (Gmsh's OpenCASCADE faces, io/read_msh.cpp): by nesting in a plane model, by
/// the seams' ties on a surface. Geometry, so it lives with the model, not with
/// the reader.
#include <sdmesh/model.h>

namespace sdmesh::detail {

/// Reverses the loops of model that disagree: in a plane model (every z == 0)
/// each loop but the one enclosing the largest area must turn the other way; on
/// a surface a seam used by two loops ties them (a consistent surface runs it
/// once each way), a breadth-first search over the loops gives each the reversal
/// that agrees with its part's first loop, and a face's two closed rims between
/// its seam's two uses must have opposite vector areas. Loops tied to nothing,
/// or in a part whose ties contradict each other, stay as written. O(loop
/// segments).
void orient_loops(Model& model);

}  // namespace sdmesh::detail
