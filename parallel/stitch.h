#pragma once
/// The two halves of stitch(), for mesh() to call on its own result.
#include <cstdint>
#include <memory>
#include <vector>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

namespace sdmesh::detail {

/// Reverses the triangles of the patches that must flip so that every seam is run
/// once each way; returns those patches, ascending. Throws InputError for a
/// Moebius-like patch graph. O(T + P) expected.
std::vector<std::uint32_t> orient_patches(const Model& model, MeshResult& result);

/// The half-edge mesh of result (already oriented): vertex i = point i, face f =
/// triangle f. Throws MeshError naming the patch and face OpenMesh would refuse.
std::shared_ptr<TriMesh> build_trimesh(const Model& model, const MeshResult& result);

/// The two ways build_trimesh() takes: the half-edge structure written directly
/// (null when the faces are no oriented 2-manifold), and face by face through
/// OpenMesh's add_face (throws MeshError naming the face it refuses).
std::shared_ptr<TriMesh> build_in_bulk(const Model& model, const MeshResult& result);
std::shared_ptr<TriMesh> build_by_add_face(const Model& model, const MeshResult& result);

}  // namespace sdmesh::detail
