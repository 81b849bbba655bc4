#pragma once
/// The OpenMesh half-edge mesh type that sdmesh stitches into; the one header that
/// names it.
#include <OpenMesh/Core/Mesh/Traits.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace sdmesh {

/// Double-precision points and normals: vertex i holds model point i exactly.
struct TriMeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};

/// The half-edge triangle mesh of a stitched result: OpenMesh's array-kernel
/// triangle mesh (a class of its own so that sdmesh/mesh.h can name it without
/// including OpenMesh). Properties: face "patch_tag" (int), vertex "curve_point"
/// (bool); face normals are requested and filled.
class TriMesh : public OpenMesh::TriMesh_ArrayKernelT<TriMeshTraits> {
 public:
  using OpenMesh::TriMesh_ArrayKernelT<TriMeshTraits>::TriMesh_ArrayKernelT;
};

}  // namespace sdmesh
