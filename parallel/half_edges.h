#pragma once
/// The OpenMesh half-edge mesh of a result, written directly, in two halves: each
/// patch's own half-edges (PatchTopology, built by the patch's task right after
/// meshing, so that this work runs in parallel with the other patches), then one
/// assembly that numbers the seams, sizes OpenMesh's arrays once and writes every
/// patch's part in parallel. The orientation is chosen before (parallel/orient.h);
/// face-by-face construction through add_face, the authority on what OpenMesh
/// refuses, is parallel/stitch.h.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

namespace sdmesh::detail {

/// One patch's faces as half-edges of their own: slots s = 3 f + k (face f's edge
/// t[k] -> t[k+1] as the patch's triangles run, before any flip) are paired with
/// their twins inside the patch; the pairs are the patch's edges, numbered in slot
/// order; slots without a twin are the patch's boundary (seams and free edges),
/// paired across patches by the assembly.
struct PatchTopology {
  static constexpr std::uint32_t kBoundary = std::uint32_t{1} << 31;
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  /// Local vertex -> model point (distinct).
  std::vector<std::uint32_t> global;
  /// Per slot: 2 e + side for the patch's edge e, or kBoundary | i for boundary[i].
  std::vector<std::uint32_t> slot;
  /// The slots without a twin, ascending.
  std::vector<std::uint32_t> boundary;
  /// Per local vertex: the lowest slot leaving it (kNone: in no face), and its faces.
  std::vector<std::uint32_t> first_slot, degree;
  /// Local vertices whose faces do not close around them inside the patch.
  std::vector<std::uint32_t> open;
  std::uint32_t n_edges = 0;  ///< edges with both sides in the patch
  /// Where the faces are in the result: face_ids[lf] when given, else offset + lf.
  std::uint32_t face_offset = 0;
  std::vector<std::uint32_t> face_ids;
  /// False when the faces are no oriented manifold inside the patch (a repeated
  /// vertex, an edge used twice one way or more than twice, two fans at a vertex).
  bool ok = true;

  std::size_t n_faces() const { return slot.size() / 3; }
};

/// Whether a patch of patch_points points is alone on the critical path of meshing
/// (or stitching) a model of model_points points, all patches at once: it holds at
/// least half of them, so the others are done long before it.
inline bool alone_on_critical_path(std::size_t patch_points, std::size_t model_points) {
  return 2 * patch_points >= model_points;
}

/// The topology of faces `local` over local vertices 0 .. global.size() - 1 (model
/// points `points[global[v]]`, for the normals). O(F * degree) time, O(F + V) memory.
/// twins (used when it has 3 F entries, else the twins are searched for): per
/// slot, its twin as the front knew it (mesh_plane()), or kNone where it did not
/// (then paired by its ends), completed in place. Checked, not trusted: a pair must
/// run one edge both ways, and every vertex's out-edges must end at distinct
/// vertices; the search then never runs. alone: whether the patch is alone on the
/// critical path (alone_on_critical_path()), so that its passes run in parallel
/// when it is big; beside other patches' tasks they run serially (the other
/// threads are busy, and there the parallel passes took 3.7x the CPU of the serial
/// ones: docs/performance.md, session 12). The result is the same either way.
PatchTopology patch_topology(const std::vector<std::array<std::uint32_t, 3>>& local,
                             std::vector<std::uint32_t> global, const std::vector<Point3>& points,
                             std::vector<std::uint32_t> twins = {}, bool alone = true);

/// The half-edge mesh from each patch's topology: `result` holds the final
/// triangles (patch p's already reversed when flip[p]), topology[p] was built from
/// patch p's triangles as they were before the flip. Null when the faces are no
/// oriented 2-manifold (the caller then asks add_face, which names the face).
std::shared_ptr<TriMesh> assemble(const Model& model, const MeshResult& result,
                                  const std::vector<PatchTopology>& topology,
                                  const std::vector<char>& flip);

}  // namespace sdmesh::detail
