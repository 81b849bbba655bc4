#pragma once
/// Algorithm 2 of the paper (section 3): the advancing-front constrained Delaunay
/// triangulation of a plane domain with holes and interior points.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/patch_problem.h"
#include "core/predicates.h"

namespace sdmesh::detail {

/// A plane domain (core/patch_problem.h): the outer loop counter-clockwise, holes
/// clockwise.
using PlaneProblem = PatchProblem<Vec2>;

/// Counters of one run (conditions 12-13 refuse candidates; r is doubled).
using PlaneStats = FrontStats;

/// Thrown when the front cannot close (only for inputs that break the
/// preconditions checked by patches/plane_domain). Carries the stuck segment.
class FrontError : public std::runtime_error {
 public:
  FrontError(std::uint32_t a, std::uint32_t b, const std::string& what,
             std::vector<std::array<std::uint32_t, 2>> front = {})
      : std::runtime_error(what), a(a), b(b), front(std::move(front)) {}
  std::uint32_t a, b;  ///< local indices of the stuck front segment
  std::vector<std::array<std::uint32_t, 2>> front;  ///< what is left of the front (local)
};

/// Thrown when the caller's cancel flag is seen raised (polled every 256 front steps).
class CancelledError : public std::runtime_error {
 public:
  CancelledError() : std::runtime_error("cancelled") {}
};

/// Meshes the domain; returns counter-clockwise triangles in local indices.
/// Preconditions (checked by the caller): distinct points, loops that neither
/// cross nor touch, holes inside the outer loop, interior points inside the domain.
/// Cost O(log n) per triangle for well-spread points. placed (may be null) grows,
/// relaxed, every 256 front steps and at the end by the points the front met since
/// (n in all: the loops' points at the first report): progress for another thread.
/// twins (may be null) gets the adjacency the front knows, at no search: per
/// half-edge 3 f + k (triangle f's corner k to corner k + 1) the half-edge the
/// other way in the triangle across it, or kNoTwin where the edge is a loop or
/// constraint segment; empty where the front's invariants broke (never, where the
/// preconditions hold). patch_topology() takes it and checks it.
std::vector<std::array<std::uint32_t, 3>> mesh_plane(const PlaneProblem& problem,
                                                     PlaneStats* stats = nullptr,
    const std::atomic<bool>* cancel = nullptr, std::atomic<std::size_t>* placed = nullptr,
    std::vector<std::uint32_t>* twins = nullptr);

/// The triangles of the domain's constrained Delaunay triangulation that a line
/// crosses, found by walking: from loop segment `from` (a -> b, problem indices,
/// its ends on different sides of the line: side(v) is 0 or 1), the triangle
/// Algorithm 2 builds on the current edge (every point available, the loops and
/// constraints as the front), then on through the triangle's other edge whose ends
/// are on different sides, until that edge is a loop segment (`to`, run as the
/// loop runs). Triangles counter-clockwise, in walk order; empty (to = ~0) if the
/// walk does not end within n steps. Throws FrontError as mesh_plane() does.
/// extent (may be null) records how far its ball queries reach along extent->axis.
std::vector<std::array<std::uint32_t, 3>> walk_triangles(const PlaneProblem& problem,
                                                         std::array<std::uint32_t, 2> from,
                                                         const std::function<int(std::uint32_t)>& side,
                                                         std::array<std::uint32_t, 2>& to,
                                                         QueryExtent* extent = nullptr);

}  // namespace sdmesh::detail
