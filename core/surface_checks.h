#pragma once
/// What the surface mesher checks of a patch's triangles before they leave it
/// (docs/algorithm3.md): soundness and Definition 4 d), O(T) each; and the repair
/// pass that mends d) by flips.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/edge_map.h"
#include "core/surface_mesher.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// Empty when the triangles are what a closed front must give: every point a
/// vertex, each directed edge once, each edge run both ways or a loop segment run
/// its loop's way, every loop segment used, every embedded segment an edge run
/// both ways, and one fan of triangles around each point; else what is wrong.
/// When an embedded segment is not such an edge, *segment (if given) is set to it.
std::string unsound(const SurfaceProblem& problem, const std::vector<std::array<std::uint32_t, 3>>& tris,
                    std::array<std::uint32_t, 2>* segment = nullptr);

/// The edges no flip may take and Definition 4 d) does not test: the patch's loop
/// and embedded segments, keyed edge_key(min, max).
EdgeMap fixed_edges(const SurfaceProblem& problem);

/// The interior edges (not loop or embedded segments) whose two triangles break
/// Definition 4 d): each one's sphere, centred in its own plane, holds the other's far corner.
std::size_t count_d_violations(const SurfaceProblem& problem,
                               const std::vector<std::array<std::uint32_t, 3>>& tris);

/// The repair pass: flips each interior edge among suspects (edge_key(min, max))
/// that breaks Definition 4 d) where the flip mends it, keeps both triangles
/// turned the same way without a fold against their neighbours, and makes no
/// duplicate edge; the edges around a flip are checked again. Loop segments
/// (constraints, edge_key(min, max)) never flip; an edge's ends are ordered by
/// rank (the queue's order). At most 4T flips; returns them.
std::size_t repair_by_flips(const std::vector<Vec3>& pts, const EdgeMap& constraints,
                            const std::vector<std::uint32_t>& rank, std::vector<std::uint64_t> suspects,
                            std::vector<std::array<std::uint32_t, 3>>& triangles);

}  // namespace sdmesh::detail
