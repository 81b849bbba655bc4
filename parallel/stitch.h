#pragma once
/// The OpenMesh mesh of a finished result: in bulk from the patches' half-edges
/// (parallel/half_edges.h) when the faces are an oriented 2-manifold, else face by
/// face through OpenMesh's add_face, which names the face it refuses.
#include <memory>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include "parallel/half_edges.h"

namespace sdmesh::detail {

/// The half-edge mesh of result (already oriented): vertex i = point i, face f =
/// triangle f. Throws MeshError naming the patch and face OpenMesh would refuse.
std::shared_ptr<TriMesh> build_trimesh(const Model& model, const MeshResult& result);

/// The two ways build_trimesh() takes: the half-edge structure written directly
/// (patch_topology per patch, then assemble; null when the faces are no oriented
/// 2-manifold), and face by face through OpenMesh's add_face (throws MeshError
/// naming the face it refuses).
std::shared_ptr<TriMesh> build_in_bulk(const Model& model, const MeshResult& result);
std::shared_ptr<TriMesh> build_by_add_face(const Model& model, const MeshResult& result);

}  // namespace sdmesh::detail
