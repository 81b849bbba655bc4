#pragma once
/// Which patches to flip: first every seam run once each way (two colours per
/// connected part of the patch graph, the larger-area colour keeping its loops'
/// way), then each closed part turned as Options::orientation asks, by the sign of
/// the volume it encloses. docs/architecture.md, "Orientation and stitching".
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include "patches/prepared_model.h"

namespace sdmesh::detail {

/// The connected parts of the patch graph (patches joined by seams), each
/// two-coloured so that flipping one colour makes every seam run once each way.
struct SeamColouring {
  std::vector<std::uint32_t> part;  ///< per patch: its part, parts numbered by their lowest patch
  std::vector<signed char> colour;  ///< per patch: 0 = runs seams as the part's lowest patch, 1 = against it
  std::vector<char> closed;         ///< per part: it has triangles and no free edge

  std::size_t n_parts() const { return closed.size(); }
};

/// The colouring from the loops as each patch runs them (a patch's triangles run
/// its loops' way by construction), skipping patches with `skip[p]` set (failed, no
/// triangles); a loop segment used once is a free edge. Throws InputError for a
/// Moebius-like patch graph. O(loop edges + P) expected.
SeamColouring colour_from_loops(const PreparedModel& prepared, const std::vector<char>& skip);

/// The same for a result whose triangles are given (stitch()): seams and free
/// edges from the triangles' edges between two curve points. O(T + P) expected.
SeamColouring colour_from_triangles(const Model& model, const MeshResult& result);

/// One patch's triangles, as they run before any flip.
struct TriangleSpan {
  const std::array<std::uint32_t, 3>* data = nullptr;
  std::size_t size = 0;
};

/// Per patch whether to flip it, and per part what was decided (MeshResult::parts,
/// with `flipped` relative to the spans' orientation). The seam rule keeps the
/// colour with the larger area (tie, within kAreaTie of their sum: colour 0, the
/// part's lowest patch); then a
/// closed part whose volume has the wrong sign for `orientation` is turned whole.
/// Volumes are summed about each part's bounding-box centre (translation-invariant),
/// areas and volumes in fixed blocks of each patch's triangles (in parallel), the
/// blocks and patches added in order: the result does not depend on the threads.
/// O(T) work: one pass over the triangles, two for those of closed parts.
std::vector<char> choose_flips(const std::vector<Point3>& points, const SeamColouring& colouring,
                               const std::vector<TriangleSpan>& triangles, Orientation orientation,
                               std::vector<OrientedPart>& parts);

/// What choose_flips() needs of one patch's triangles. choose_flips() in its
/// steps, for front-ends whose patches are meshed on several machines (sdmesh-mpi
/// --partitioned): patch_areas() and patch_volumes() where the triangles are, then
/// part_centres() and decide_flips() where the sums are gathered; the same
/// arithmetic, so the same flips.
struct PatchSums {
  double area2 = 0;    ///< twice the area
  double volume6 = 0;  ///< six times the signed volume about its part's centre (closed parts)
  /// The bounding box of its triangles (closed parts only): lo x, y, z, hi x, y, z.
  std::array<double, 6> box = {kEmptyLo, kEmptyLo, kEmptyLo, -kEmptyLo, -kEmptyLo, -kEmptyLo};
  static constexpr double kEmptyLo = std::numeric_limits<double>::infinity();
};
/// area2 and box of each patch (patches without triangles: zero, empty box).
std::vector<PatchSums> patch_areas(const std::vector<Point3>& points, const SeamColouring& colouring,
                                   const std::vector<TriangleSpan>& triangles);
/// Each part's reference point for volumes: the centre of its patches' boxes.
std::vector<Point3> part_centres(const SeamColouring& colouring, const std::vector<PatchSums>& sums);
/// Adds each patch's volume6 about its part's centre (closed parts only).
void patch_volumes(const std::vector<Point3>& points, const SeamColouring& colouring,
                   const std::vector<TriangleSpan>& triangles, const std::vector<Point3>& centre,
                   std::vector<PatchSums>& sums);
/// The seam rule and the volume rule from the sums (choose_flips()'s decision).
std::vector<char> decide_flips(const SeamColouring& colouring, const std::vector<PatchSums>& sums,
                               Orientation orientation, std::vector<OrientedPart>& parts);

/// Flips the triangles of `result` as choose_flips() says for its own triangles
/// (colour_from_triangles) and records it: flipped_patches becomes the patches now
/// running against their loops (those flipped before and not again, or now and
/// not before), parts what was decided here. Returns the patches flipped now,
/// ascending.
std::vector<std::uint32_t> orient_patches(const Model& model, MeshResult& result,
                                          Orientation orientation);

}  // namespace sdmesh::detail
