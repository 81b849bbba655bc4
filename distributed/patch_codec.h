#pragma once
/// One rank's meshed patches as bytes for rank 0, and back: each PatchMesh whole
/// (triangles, half-edges, report) and what a failing patch threw, rebuilt as the
/// same exception type with the same message, so that rank 0's assemble_patches()
/// gives what mesh() gives on one node, failures included.
#include <cstdint>
#include <exception>
#include <vector>

#include "distributed/bytes.h"
#include "parallel/mesh_patch.h"

namespace sdmesh::distributed {

/// Appends error (null: none) to out: InputError, IoError, MeshError (with its
/// front), Cancelled, std::bad_alloc keep their type and data; any other exception
/// becomes a std::runtime_error with its what().
void put_error(ByteWriter& out, const std::exception_ptr& error);
/// What put_error() wrote, as an exception of the same type (null for none).
std::exception_ptr get_error(ByteReader& in);

/// Appends the slots of the patches `which` to out.
void put_patches(ByteWriter& out, const std::vector<std::uint32_t>& which, std::vector<detail::PatchMesh>& slots);
/// Moves what put_patches() wrote into those patches' slots; returns their indices.
std::vector<std::uint32_t> get_patches(ByteReader& in, std::vector<detail::PatchMesh>& slots);

}  // namespace sdmesh::distributed
