#pragma once
/// What rank 0 tells the other ranks to do (broadcast, first byte of the message),
/// and what those ranks run for it. Rank 0 runs the command line (the CLI's own
/// commands, apps/cli.h, with the meshing below) and every other rank serve():
/// it waits for a command, takes its part, and waits again until kStop.
#include <cstdint>
#include <string>
#include <vector>

#include <sdmesh/batch.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include "apps/cli.h"
#include "distributed/bytes.h"

namespace sdmesh::distributed {

enum class Command : std::uint8_t { kStop, kMesh, kBatch, kMeshPartitioned };

/// The other ranks' loop: runs each command rank 0 broadcasts until kStop.
void serve();
/// Rank 0: tells the other ranks to leave serve().
void stop_serving();

/// `mesh` on every rank (rank 0's part): the patches handed out over the ranks by
/// size (longest first, each to the least loaded rank), each rank meshing its own
/// on an arena of options.threads threads (reading `input` itself), then the slots
/// gathered on rank 0 and assembled in patch order: the MeshResult mesh() gives,
/// whatever the number of ranks. Throws what mesh_checked() throws; a rank that
/// cannot take part (cannot read input, or reads another model) is a
/// std::runtime_error naming the rank.
MeshResult mesh_on_ranks(const Model& model, const Options& options, const std::string& input);
/// The other ranks' part of mesh_on_ranks().
void serve_mesh(ByteReader& message);

/// `mesh --partitioned` on every rank (rank 0's part): the patches meshed where
/// mesh_on_ranks() puts them, but never gathered: rank 0 collects per patch only
/// its triangle count, area, box and volume (orientation, parallel/orient.h, in
/// the same arithmetic as mesh()), decides the flips and the numbering, and every
/// rank r writes part r + 1, `OUTPUT_STEM_<r+1>.msh` beside output (its patches,
/// their seam curves and nodes; distributed/write_msh_part.h). Gmsh merging the
/// parts reads the mesh `sdmesh mesh` writes as .msh. A failure anywhere leaves
/// no part. Returns the part files; throws what mesh_on_ranks() throws, or
/// IoError when a part cannot be written.
std::vector<std::string> mesh_partitioned(const Model& model, const Options& options, const std::string& input,
                                          const std::string& output);
/// The other ranks' part of mesh_partitioned().
void serve_mesh_partitioned(ByteReader& message);
/// Part r (0-based) of K for output "DIR/NAME.msh": "DIR/NAME_<r+1>.msh".
std::string part_path(const std::string& output, int r);

/// `batch` on every rank (rank 0's part): the jobs handed out one at a time to the
/// rank that asks next, largest input first; rank 0 meshes too, on a thread of its
/// own. Each job is mesh_files() of that one job on its rank (options.threads
/// threads), so it is read, meshed, validated and written (atomically) as on one
/// node and its result is the same. Without keep_going no job starts after a
/// failure. where[i] names the rank that ran job i.
cli::BatchRun batch_on_ranks(const std::vector<FileJob>& jobs, const FilesOptions& options);
/// The other ranks' part of batch_on_ranks().
void serve_batch(ByteReader& message);

/// The patches assigned to rank r, ascending.
std::vector<std::uint32_t> patches_of(const std::vector<std::int32_t>& assignment, int r);

/// The patches of each rank: patch sizes (PreparedModel::size) longest first, ties
/// by index, each to the rank with the least total so far (ties: the lowest rank).
std::vector<std::int32_t> assign_patches(const std::vector<std::size_t>& sizes, int n_ranks);

}  // namespace sdmesh::distributed
