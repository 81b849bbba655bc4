#pragma once
/// A model read once for meshing: what mesh(), the plane and surface domains, the
/// orientation and the binary-MSH checks each used to recompute from the model
/// (every patch's loops as point cycles, every patch's interior points), built in
/// one pass, O(points + loop segments). A patch's domain then costs O(its own
/// points), not O(the model's), and a front-end that meshes some patches only
/// (the MPI ranks) needs only theirs.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <sdmesh/model.h>

namespace sdmesh::detail {

struct PreparedModel {
  const Model* model = nullptr;
  /// Per patch: its loops as point cycles, each run the patch's way (patch_loops()).
  std::vector<std::vector<std::vector<std::uint32_t>>> loops;
  /// Per patch: the points it owns, in input order (interior_points()).
  std::vector<std::vector<std::uint32_t>> interior;
  /// Per patch: the segments of its embedded curves (embedded_segments()).
  std::vector<std::vector<std::array<std::uint32_t, 2>>> embedded;
  bool plane = false;       ///< every z is 0 (is_plane())
  std::size_t n_owned = 0;  ///< points owned by a patch

  std::size_t n_patches() const { return loops.size(); }
  /// Loop points (a seam run twice counted twice) plus interior points of patch p:
  /// the size the scheduler orders patches by.
  std::size_t size(std::size_t p) const;
};

/// Precondition: check_model(model) passed. Keeps a pointer to model.
PreparedModel prepare_model(const Model& model);

}  // namespace sdmesh::detail
