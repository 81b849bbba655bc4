// `sdmesh-mpi mesh`: the patches of one model over the ranks, assembled on rank 0
// (distributed/commands.h).
#include <algorithm>
#include <chrono>
#include <exception>
#include <stdexcept>
#include <utility>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "apps/cli.h"
#include "distributed/comm.h"
#include "distributed/commands.h"
#include "distributed/patch_codec.h"
#include "parallel/arena.h"
#include "parallel/mesh_patch.h"
#include "patches/prepared_model.h"

namespace sdmesh::distributed {
namespace {

using Clock = std::chrono::steady_clock;

std::vector<detail::PatchMesh> mesh_mine(const detail::PreparedModel& prepared, const std::vector<std::uint32_t>& mine,
                                         const Options& options) {
  detail::Arena arena(options.threads);
  std::vector<detail::PatchMesh> slots;
  arena.run([&] { slots = detail::mesh_patches(prepared, mine, options); });
  return slots;
}

}  // namespace

std::vector<std::uint32_t> patches_of(const std::vector<std::int32_t>& assignment, int r) {
  std::vector<std::uint32_t> mine;
  for (std::uint32_t p = 0; p < assignment.size(); ++p)
    if (assignment[p] == r) mine.push_back(p);
  return mine;
}

std::vector<std::int32_t> assign_patches(const std::vector<std::size_t>& sizes, int n_ranks) {
  const std::vector<std::size_t> bin =
      cli::balance(std::vector<std::uintmax_t>(sizes.begin(), sizes.end()), static_cast<std::size_t>(n_ranks));
  return std::vector<std::int32_t>(bin.begin(), bin.end());
}

MeshResult mesh_on_ranks(const Model& model, const Options& options, const std::string& input) {
  const auto t0 = Clock::now();
  check_model(model);
  if (options.threads < 0) throw InputError("", 0, "thread count must be >= 0");
  const detail::PreparedModel prepared = detail::prepare_model(model);
  std::vector<std::size_t> sizes(prepared.n_patches());
  for (std::size_t p = 0; p < sizes.size(); ++p) sizes[p] = prepared.size(p);
  const int K = n_ranks();
  const std::vector<std::int32_t> assignment = assign_patches(sizes, K);

  ByteWriter command;
  command.put(Command::kMesh);
  command.put(input);
  command.put<std::int32_t>(options.threads);
  command.put<std::uint8_t>(options.validate);
  command.put<std::uint8_t>(options.stitch);
  command.put<std::uint64_t>(model.n_points());
  command.put(assignment);
  broadcast(command.bytes());

  std::vector<detail::PatchMesh> slots = mesh_mine(prepared, patches_of(assignment, 0), options);
  // Every other rank's slots, in rank order; a rank that could not take part is
  // reported once all have answered, so that none is left waiting.
  std::exception_ptr failed;
  for (int r = 1; r < K; ++r) {
    int from = r;
    const Bytes bytes = receive(from, kTagPatches);
    ByteReader in(bytes);
    if (in.get<std::uint8_t>() == 0) {
      get_patches(in, slots);
    } else if (!failed) {
      failed = get_error(in);
    }
  }
  if (failed) std::rethrow_exception(failed);
  const auto t1 = Clock::now();
  MeshResult result;
  detail::Arena arena(options.threads);
  arena.run([&] { result = detail::assemble_patches(prepared, std::move(slots), options); });
  result.seconds_mesh = std::chrono::duration<double>(t1 - t0).count();
  result.seconds_stitch = std::chrono::duration<double>(Clock::now() - t1).count();
  // mesh_checked()'s rule: a patch that failed under keep_going is a MeshError.
  for (std::size_t p = 0; p < result.patches.size(); ++p)
    if (!result.patches[p].error.empty()) throw MeshError(static_cast<int>(p), result.patches[p].error);
  return result;
}

void serve_mesh(ByteReader& message) {
  const std::string input = message.get_string();
  Options options;
  options.threads = message.get<std::int32_t>();
  options.validate = message.get<std::uint8_t>() != 0;
  options.stitch = message.get<std::uint8_t>() != 0;
  const auto n_points = message.get<std::uint64_t>();
  const std::vector<std::int32_t> assignment = message.get_vector<std::int32_t>();
  const int me = rank();
  ByteWriter out;
  try {
    const Model model = read_model(input);
    if (model.n_points() != n_points || model.patches.size() != assignment.size())
      throw std::runtime_error(input + ": read as " + std::to_string(model.n_points()) + " points and " +
                               std::to_string(model.patches.size()) + " patches, rank 0 read " +
                               std::to_string(n_points) + " and " + std::to_string(assignment.size()));
    const detail::PreparedModel prepared = detail::prepare_model(model);
    const std::vector<std::uint32_t> mine = patches_of(assignment, me);
    std::vector<detail::PatchMesh> slots = mesh_mine(prepared, mine, options);
    out.put<std::uint8_t>(0);
    put_patches(out, mine, slots);
  } catch (const std::exception& e) {
    out = ByteWriter();
    out.put<std::uint8_t>(1);
    put_error(out, std::make_exception_ptr(
                       std::runtime_error("rank " + std::to_string(me) + " (" + host_name() + "): " + e.what())));
  }
  send(0, kTagPatches, out.bytes());
}

}  // namespace sdmesh::distributed
