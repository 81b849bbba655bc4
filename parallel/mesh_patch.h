#pragma once
/// One patch of a prepared model meshed on its own: the stage of mesh() that runs
/// in parallel (one task a patch), and what a front-end that meshes some patches
/// only (the MPI ranks) runs for each of its patches before assemble_patches().
#include <array>
#include <atomic>
#include <cstdint>
#include <exception>
#include <vector>

#include <sdmesh/mesh.h>

#include "parallel/half_edges.h"
#include "patches/prepared_model.h"

namespace sdmesh::detail {

/// The result of one patch, in model indices; each patch writes its own, so that
/// assembly in patch order does not depend on which task ends first.
struct PatchMesh {
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< as the patch's loops run
  PatchTopology topology;                               ///< with Options::stitch
  PatchReport report;
  std::exception_ptr error;                             ///< what the patch threw
};

/// Meshes patch p (Algorithm 2 when the model is plane, else Algorithm 3), checks
/// that every point of the patch is a vertex, fills slot's triangles, report (and
/// the plane figures with Options::validate) and, with Options::stitch, its
/// half-edges. placed (may be null): the points the fronts place are added to it
/// (parallel/mesh_progress.h). Throws MeshError (the patch named) or Cancelled.
void mesh_patch(const PreparedModel& prepared, std::size_t p, const Options& options, PatchMesh& slot,
                std::atomic<std::size_t>* placed = nullptr);

/// Meshes the patches `which` (any subset, any order) on the caller's arena, largest
/// first (points, then index), one task a patch; a patch's exception is kept in its
/// slot. Returns one slot per patch of the model (those not in `which` empty).
/// Options::progress is called after each patch and while they run (points placed;
/// parallel/mesh_progress.h), one call at a time.
std::vector<PatchMesh> mesh_patches(const PreparedModel& prepared, const std::vector<std::uint32_t>& which,
                                    const Options& options);

/// The rest of mesh(), on the caller's arena: the first failing patch rethrown
/// (keep_going: its error kept in its report), the orientation chosen across seams
/// and volumes, the triangles in patch order, the OpenMesh mesh from the patches'
/// half-edges. Consumes slots (one per patch).
MeshResult assemble_patches(const PreparedModel& prepared, std::vector<PatchMesh>&& slots, const Options& options);

}  // namespace sdmesh::detail
