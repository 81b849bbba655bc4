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

enum class Command : std::uint8_t { kStop, kMesh, kBatch };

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

/// `batch` on every rank (rank 0's part): the jobs handed out one at a time to the
/// rank that asks next, largest input first; rank 0 meshes too, on a thread of its
/// own. Each job is mesh_files() of that one job on its rank (options.threads
/// threads), so it is read, meshed, validated and written (atomically) as on one
/// node and its result is the same. Without keep_going no job starts after a
/// failure. where[i] names the rank that ran job i.
cli::BatchRun batch_on_ranks(const std::vector<FileJob>& jobs, const FilesOptions& options);
/// The other ranks' part of batch_on_ranks().
void serve_batch(ByteReader& message);

/// The patches of each rank: patch sizes (PreparedModel::size) longest first, ties
/// by index, each to the rank with the least total so far (ties: the lowest rank).
std::vector<std::int32_t> assign_patches(const std::vector<std::size_t>& sizes, int n_ranks);

}  // namespace sdmesh::distributed
