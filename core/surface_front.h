#pragma once
/// The surface mesher's two runs over one patch (core/surface_mesher.cpp), for the
/// attempts of mesh_surface() (core/surface_attempts.cpp).
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/surface_mesher.h"
#include "core/unfold.h"

namespace sdmesh::detail {

/// Algorithm 3's front over the patch, then the refill of lost points and the
/// repair pass; layers (may be null) keeps a folded patch's two layers apart.
/// placed (may be null) grows by the points the front meets, as mesh_plane()'s.
/// Throws FrontError where the front cannot close and the recovery cannot fill it.
/// twins (may be null): the front's adjacency, as mesh_plane() gives it; empty
/// where the triangles changed after the front made them (a refill, a flip).
std::vector<std::array<std::uint32_t, 3>> run_front(const SurfaceProblem& problem, SurfaceStats& stats,
                                                    const std::atomic<bool>* cancel, const Layers* layers = nullptr,
                                                    std::atomic<std::size_t>* placed = nullptr,
                                                    std::vector<std::uint32_t>* twins = nullptr);

/// The whole patch by Algorithm 2 in its projection onto its best-fit plane (or in
/// `unfolded`, the patch's points mapped into a plane by unfold()), every point
/// used and the loops kept, then the repair pass. why: empty on success.
std::vector<std::array<std::uint32_t, 3>> run_projected(const SurfaceProblem& problem, SurfaceStats& stats,
                                                        const std::atomic<bool>* cancel, std::string& why,
                                                        const std::vector<Vec2>* unfolded = nullptr);

/// walk_triangles() (core/plane_mesher.h) on a surface: from loop segment `from`,
/// the triangle Algorithm 3 builds on each edge (every point available, the loops
/// as the front, each edge with the normal of the triangle before it) through the
/// cut side(v) until a loop segment (`to`). Empty (to = ~0) where a step would
/// have to wait or the walk does not end. The first edge's normal is AB x AQ for
/// Q the nearest point on no loop. extent (may be null) as for walk_triangles().
std::vector<std::array<std::uint32_t, 3>> walk_surface_triangles(const SurfaceProblem& problem,
                                                                 std::array<std::uint32_t, 2> from,
                                                                 const std::function<int(std::uint32_t)>& side,
                                                                 std::array<std::uint32_t, 2>& to,
                                                                 QueryExtent* extent = nullptr);

}  // namespace sdmesh::detail
