#pragma once
/// One rank's part of a partitioned mesh (sdmesh-mpi mesh --partitioned) as Gmsh
/// MSH 4.1 ASCII: the file write_mesh() writes for the whole result, restricted to
/// some patches. Tags are the whole mesh's (node i+1 = point i, surface p+1 = patch
/// p, curve c+1 = curve c, element tags as the whole file numbers them), so Gmsh
/// merging the parts gets the whole mesh's entities, nodes and elements; as in
/// Gmsh's own split partition files, a node on a seam between parts is in each part
/// that uses it (same tag, same coordinates).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <sdmesh/model.h>

namespace sdmesh::distributed {

struct MshPart {
  /// The patches of this part, ascending, and their triangles as they are output
  /// (flipped ones already reversed), in model point indices.
  std::vector<std::uint32_t> patches;
  std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles;
  /// Per patch of the model: reversed against its loops (MeshResult::flipped_patches).
  std::vector<char> flipped;
  /// Per patch of the model: its first triangle's index in the whole mesh.
  std::vector<std::uint64_t> first_triangle;
  std::uint64_t n_triangles = 0;  ///< in the whole mesh
  /// Per model curve: this part writes its segments (each curve is written by one
  /// part: the first that uses it; curves no patch uses by the first part).
  std::vector<char> writes_curve;
};

/// Writes part to path atomically. Throws IoError.
void write_msh_part(const std::string& path, const Model& model, const MshPart& part);

}  // namespace sdmesh::distributed
