#pragma once
/// Turns one patch of a surface model into the surface mesher's SurfaceProblem.
#include <cstdint>
#include <vector>

#include <sdmesh/model.h>

#include "core/surface_mesher.h"
#include "patches/prepared_model.h"

namespace sdmesh::detail {

/// A surface patch in the mesher's local indexing.
struct SurfacePatch {
  SurfaceProblem problem;
  std::vector<std::uint32_t> global;  ///< local index -> model point index
};

/// Builds patch p: loop points (a seam run twice keeps one index), then the points
/// of its embedded curves (their segments become problem.constraints), then interior
/// points. Throws InputError (file, line) when two points of the patch coincide.
/// O(the patch's points log them).
SurfacePatch make_surface_patch(const PreparedModel& prepared, std::size_t p);

}  // namespace sdmesh::detail
