#pragma once
/// One big plane patch in parallel (issue 16, item 4): the domain is cut along the
/// triangles of its constrained Delaunay triangulation that a line crosses (a
/// corridor, found by walk_triangles()); the two pieces left and right of it are
/// plane domains of their own whose boundaries are edges of that triangulation, so
/// Algorithm 2 on each (on its own thread) and the corridor make one constrained
/// Delaunay triangulation of the whole domain: every edge is locally Delaunay
/// (Lee-Lin), the corridor's triangles having circles empty of every visible point.
/// The cut depends on the points only, never on the thread count, so the output is
/// the same at any number of threads; where co-circular points make several
/// triangulations Delaunay, the cut may choose another of them than the whole
/// front would.
#include <array>
#include <cstdint>
#include <vector>

#include "core/plane_mesher.h"

namespace sdmesh::detail {

struct PlaneSplit {
  std::vector<std::array<std::uint32_t, 3>> corridor;  ///< counter-clockwise, problem indices
  std::array<PlaneProblem, 2> pieces;                  ///< the domain on each side
  std::array<std::vector<std::uint32_t>, 2> global;    ///< per piece: its index -> problem index
};

/// Cuts the domain (no constraints; they are not split) at a line across its longer
/// side through the median point (else the 40, 60, 30 or 70 percent point) that
/// meets the outer loop twice and no hole, where the corridor's sides are simple
/// loops. False (out unspecified) where no such cut is found. O(n log n), serial.
/// Throws FrontError as mesh_plane() does.
bool split_plane(const PlaneProblem& problem, PlaneSplit& out);

}  // namespace sdmesh::detail
