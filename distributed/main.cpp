// sdmesh-mpi: `mesh` and `batch` over MPI ranks. Rank 0 runs the CLI's own commands
// (apps/cli.h: the same parsing, tables, messages and exit codes) with the meshing
// of distributed/commands.h; every other rank serves rank 0 until it is done.
#include <cstdio>
#include <iostream>

#include "apps/cli.h"
#include "distributed/comm.h"
#include "distributed/commands.h"

namespace {

using namespace sdmesh;

constexpr const char* kMeshUsage =
    "  mpirun -np K sdmesh-mpi mesh INPUT -o OUTPUT [--threads-per-rank T]\n"
    "              [--orientation MODE] [--report FILE.json] [--debug-front FILE.obj]\n"
    "              [--partitioned]\n"
    "      'sdmesh mesh' over K ranks: the patches handed out by size (longest first,\n"
    "      each to the least loaded rank), every rank reading INPUT and meshing its\n"
    "      patches on T threads (0 = its cores), rank 0 orienting, stitching,\n"
    "      validating and writing OUTPUT: the same file as 'sdmesh mesh', byte for\n"
    "      byte, for every K. Options, output and exit codes as 'sdmesh mesh'.\n"
    "      --partitioned         (OUTPUT ends in .msh) write one part a rank,\n"
    "                            OUTPUT_1.msh .. OUTPUT_K.msh: rank r its patches,\n"
    "                            their seam curves and nodes; rank 0 never holds all\n"
    "                            triangles. Gmsh merging the parts reads the mesh\n"
    "                            'sdmesh mesh' writes as .msh (no validation, no\n"
    "                            --report or --debug-front)\n";

constexpr const char* kBatchUsage =
    "  mpirun -np K sdmesh-mpi batch LIST -o DIR [--threads-per-rank T] [--keep-going]\n"
    "              [--format EXT] [--orientation MODE] [--shard I/N] [--resume]\n"
    "      'sdmesh batch' over K ranks: rank 0 hands the inputs out one at a time to\n"
    "      the rank that asks next, largest first (rank 0 meshes too); each rank\n"
    "      reads, meshes, validates and writes its inputs (atomically) on T threads\n"
    "      (0 = its cores). The same table, statuses and exit codes as 'sdmesh\n"
    "      batch'; failures on stderr name the input and the rank.\n"
    "      --resume              skip inputs whose output exists (complete: outputs are\n"
    "                            renamed into place), so a killed job restarts where\n"
    "                            it stopped\n"
    "      --keep-going, --format, --orientation, --shard as for 'sdmesh batch'.\n";

}  // namespace

int main(int argc, char** argv) {
  distributed::Session session(argc, argv);
  if (distributed::rank() != 0) {
    distributed::serve();
    return cli::kExitOk;
  }
  cli::Program program;
  program.name = "sdmesh-mpi";
  program.summary = " - sdmesh's mesh and batch over MPI ranks (mpirun -np K sdmesh-mpi ...)\n";
  cli::MeshFrontEnd mesh;
  mesh.threads_flag = "--threads-per-rank";
  mesh.usage = kMeshUsage;
  mesh.mesh = distributed::mesh_on_ranks;
  mesh.partitioned = distributed::mesh_partitioned;
  cli::BatchFrontEnd batch;
  batch.threads_flag = "--threads-per-rank";
  batch.usage = kBatchUsage;
  batch.run = distributed::batch_on_ranks;
  program.commands = {[mesh](CLI::App& app) { return cli::add_mesh(app, mesh); },
                      [batch](CLI::App& app) { return cli::add_batch(app, batch); }};
  int code = cli::kExitFailure;
  try {
    code = cli::run(program, argc, argv, std::cout, std::cerr);
  } catch (...) {
    std::fputs("sdmesh: error: unexpected failure\n", stderr);
  }
  distributed::stop_serving();
  return code;
}
