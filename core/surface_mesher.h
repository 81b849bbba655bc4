#pragma once
/// Algorithm 3 of the paper (section 5): the semi-Delaunay advancing front on
/// points scattered on a surface, one patch at a time.
#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "core/plane_mesher.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// A patch (core/patch_problem.h): loops run with the patch on their left, seen
/// from the side the surface normal points to.
using SurfaceProblem = PatchProblem<Vec3>;

/// Counters of one run: the front's, and how far it departed from the paper.
struct SurfaceStats : FrontStats {
  std::size_t n_deferred = 0;        ///< segments put aside to retry later
  std::size_t n_flips = 0;           ///< edges flipped to repair Definition 4 d)
  std::size_t n_reach_growths = 0;   ///< passes over the deferred segments that widened the reach
  std::size_t n_recovered_regions = 0;  ///< regions of a stalled front filled by the recovery
  std::size_t n_recovered_points = 0;   ///< points of those regions
  std::size_t n_suspects = 0;           ///< interior edges that broke Definition 4 d) when closed

  /// Adds another run's counters (the pieces of a cut patch).
  SurfaceStats& operator+=(const SurfaceStats& s) {
    n_steps += s.n_steps, n_singular += s.n_singular, n_rejected += s.n_rejected;
    n_radius_growths += s.n_radius_growths, n_deferred += s.n_deferred, n_flips += s.n_flips;
    n_reach_growths += s.n_reach_growths, n_recovered_regions += s.n_recovered_regions;
    n_recovered_points += s.n_recovered_points, n_suspects += s.n_suspects;
    return *this;
  }
};

/// Meshes the patch; returns triangles in local indices, counter-clockwise seen from
/// the surface normal. Throws FrontError (with the stuck segment) when the front
/// cannot close. The work is bounded: R grows to at most the patch's diameter, and
/// deferred segments are retried only while a pass makes progress or R can grow.
/// placed (may be null) grows, relaxed, every 256 front steps by the points the
/// front met since (progress for another thread; an attempt after a failed front
/// adds its own, so the sum may pass n: callers clamp).
/// twins (may be null): the front's adjacency as mesh_plane() gives it, where the
/// triangles returned are the front's own (no later attempt, refill or flip); else
/// empty.
std::vector<std::array<std::uint32_t, 3>> mesh_surface(const SurfaceProblem& problem,
                                                       SurfaceStats* stats = nullptr,
    const std::atomic<bool>* cancel = nullptr, std::atomic<std::size_t>* placed = nullptr,
    std::vector<std::uint32_t>* twins = nullptr);

}  // namespace sdmesh::detail
