#pragma once
/// What the surface mesher checks of a patch's triangles before they leave it
/// (docs/algorithm3.md): soundness and Definition 4 d). O(T) each.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/surface_mesher.h"

namespace sdmesh::detail {

/// Empty when the triangles are what a closed front must give: every point a
/// vertex, each directed edge once, each edge run both ways or a loop segment run
/// its loop's way, every loop segment used, and one fan of triangles around each
/// point; else what is wrong, in words.
std::string unsound(const SurfaceProblem& problem, const std::vector<std::array<std::uint32_t, 3>>& tris);

/// The interior edges (not loop segments) whose two triangles break Definition 4
/// d): each one's sphere, centred in its own plane, holds the other's far corner.
std::size_t count_d_violations(const SurfaceProblem& problem,
                               const std::vector<std::array<std::uint32_t, 3>>& tris);

}  // namespace sdmesh::detail
