// `sdmesh-mpi mesh --partitioned`: every rank meshes and writes its own patches;
// rank 0 gathers only what orientation and numbering need (distributed/commands.h).
// Every rank runs the same steps in lockstep (run_part); each step ends with a
// broadcast from rank 0 that says whether to go on, so a failure anywhere stops
// every rank at the same step.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <system_error>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "distributed/comm.h"
#include "distributed/commands.h"
#include "distributed/patch_codec.h"
#include "distributed/write_msh_part.h"
#include "parallel/arena.h"
#include "parallel/mesh_patch.h"
#include "parallel/orient.h"
#include "patches/prepared_model.h"

namespace sdmesh::distributed {
namespace {

namespace fs = std::filesystem;
using Triangles = std::vector<std::array<std::uint32_t, 3>>;

/// What every rank knows of the run.
struct Run {
  std::string input, output;
  Options options;
  std::vector<std::int32_t> assignment;
  std::uint64_t n_points = 0;
};

void put_run(ByteWriter& out, const Run& run) {
  out.put(run.input);
  out.put(run.output);
  out.put<std::int32_t>(run.options.threads);
  out.put(run.options.orientation);
  out.put(run.n_points);
  out.put(run.assignment);
}

Run get_run(ByteReader& in) {
  Run run;
  run.input = in.get_string();
  run.output = in.get_string();
  run.options.threads = in.get<std::int32_t>();
  run.options.orientation = in.get<Orientation>();
  run.n_points = in.get<std::uint64_t>();
  run.assignment = in.get_vector<std::int32_t>();
  run.options.validate = false;
  run.options.stitch = false;  // no OpenMesh mesh: nobody holds the whole result
  return run;
}

/// Ends a step: rank 0's verdict (error, or null and the next step's data written
/// by fill) to every rank, read back by every rank from `message`.
template <class Fill>
void verdict(const std::exception_ptr& error, Bytes& message, const Fill& fill) {
  message.clear();
  if (rank() == 0) {
    ByteWriter out;
    put_error(out, error);
    if (!error) fill(out);
    message = std::move(out.bytes());
  }
  broadcast(message);
}

/// The first error of the gathered replies (each starts with put_error()).
std::exception_ptr first_error(const std::vector<Bytes>& replies, std::vector<ByteReader>& readers) {
  std::exception_ptr first;
  for (const Bytes& b : replies) {
    readers.emplace_back(b);
    std::exception_ptr e = get_error(readers.back());
    if (e && !first) first = e;
  }
  return first;
}

/// The steps every rank runs; on rank 0 returns the part files or throws.
std::vector<std::string> run_part(const Run& run, const Model* given) {
  const int me = rank(), K = n_ranks();
  const std::uint32_t P = static_cast<std::uint32_t>(run.assignment.size());
  const std::vector<std::uint32_t> mine = patches_of(run.assignment, me);
  detail::Arena arena(run.options.threads);

  // 1. Read (ranks other than 0) and mesh this rank's patches; rank 0 learns each
  // patch's triangle count or failure.
  Model read;
  std::unique_ptr<detail::PreparedModel> prepared;
  std::vector<detail::PatchMesh> slots;
  ByteWriter reply;
  try {
    if (!given) {
      read = read_model(run.input);
      if (read.n_points() != run.n_points || read.patches.size() != P)
        throw std::runtime_error(run.input + ": read as " + std::to_string(read.n_points()) + " points and " +
                                 std::to_string(read.patches.size()) + " patches, rank 0 read " +
                                 std::to_string(run.n_points) + " and " + std::to_string(P));
    }
    prepared = std::make_unique<detail::PreparedModel>(detail::prepare_model(given ? *given : read));
    arena.run([&] { slots = detail::mesh_patches(*prepared, mine, run.options); });
    put_error(reply, nullptr);
    for (const std::uint32_t p : mine) {
      reply.put<std::uint64_t>(slots[p].triangles.size());
      put_error(reply, slots[p].error);
    }
  } catch (const std::exception& e) {
    reply = ByteWriter();
    put_error(reply, std::make_exception_ptr(
                         std::runtime_error("rank " + std::to_string(me) + " (" + host_name() + "): " + e.what())));
  }
  const Model& model = given ? *given : read;
  std::vector<std::uint64_t> n_triangles(P, 0);
  detail::SeamColouring colouring;
  std::exception_ptr error;
  Bytes message;
  const std::vector<Bytes> counts = gather(reply.bytes());
  if (me == 0) {
    std::vector<ByteReader> in;
    error = first_error(counts, in);
    std::vector<std::exception_ptr> patch_error(P);
    for (int r = 0; r < K && !error; ++r)
      for (const std::uint32_t p : patches_of(run.assignment, r)) {
        n_triangles[p] = in[static_cast<std::size_t>(r)].get<std::uint64_t>();
        patch_error[p] = get_error(in[static_cast<std::size_t>(r)]);
      }
    for (std::uint32_t p = 0; p < P && !error; ++p) error = patch_error[p];  // mesh()'s: the first in patch order
    if (!error) {
      try {
        std::vector<char> skip(P);
        for (std::uint32_t p = 0; p < P; ++p) skip[p] = n_triangles[p] == 0;
        colouring = detail::colour_from_loops(*prepared, skip);
      } catch (...) {
        error = std::current_exception();  // a Moebius-like patch graph
      }
    }
  }
  verdict(error, message, [&](ByteWriter& out) {
    out.put(n_triangles);
    out.put(colouring.part);
    out.put(colouring.colour);
    out.put(colouring.closed);
  });
  ByteReader step1(message);
  if (std::exception_ptr e = get_error(step1)) {
    if (me == 0) std::rethrow_exception(e);
    return {};
  }
  n_triangles = step1.get_vector<std::uint64_t>();
  colouring.part = step1.get_vector<std::uint32_t>();
  colouring.colour = step1.get_vector<signed char>();
  colouring.closed = step1.get_vector<char>();

  // 2. Areas and boxes of this rank's patches; rank 0 gives each part its centre.
  std::vector<detail::TriangleSpan> spans(P);
  for (const std::uint32_t p : mine) spans[p] = {slots[p].triangles.data(), slots[p].triangles.size()};
  std::vector<detail::PatchSums> sums;
  arena.run([&] { sums = detail::patch_areas(model.points, colouring, spans); });
  ByteWriter areas;
  for (const std::uint32_t p : mine) {
    areas.put(sums[p].area2);
    areas.put(sums[p].box);
  }
  const std::vector<Bytes> all_areas = gather(areas.bytes());
  std::vector<detail::PatchSums> all(P);
  if (me == 0)
    for (int r = 0; r < K; ++r) {
      ByteReader in(all_areas[static_cast<std::size_t>(r)]);
      for (const std::uint32_t p : patches_of(run.assignment, r)) {
        all[p].area2 = in.get<double>();
        all[p].box = in.get<std::array<double, 6>>();
      }
    }
  verdict(nullptr, message, [&](ByteWriter& out) {
    const std::vector<Point3> centres = detail::part_centres(colouring, all);
    out.put(centres);
  });
  ByteReader step2(message);
  get_error(step2);
  const std::vector<Point3> centres = step2.get_vector<Point3>();

  // 3. Volumes; rank 0 decides the flips (mesh()'s rules) and the numbering.
  arena.run([&] { detail::patch_volumes(model.points, colouring, spans, centres, sums); });
  ByteWriter volumes;
  for (const std::uint32_t p : mine) volumes.put(sums[p].volume6);
  const std::vector<Bytes> all_volumes = gather(volumes.bytes());
  verdict(nullptr, message, [&](ByteWriter& out) {
    for (int r = 0; r < K; ++r) {
      ByteReader in(all_volumes[static_cast<std::size_t>(r)]);
      for (const std::uint32_t p : patches_of(run.assignment, r)) all[p].volume6 = in.get<double>();
    }
    std::vector<OrientedPart> parts;
    out.put(detail::decide_flips(colouring, all, run.options.orientation, parts));
    // Each curve's segments are written by the lowest rank whose patches use it.
    std::vector<std::int32_t> writer(model.curves.size(), K);
    for (std::uint32_t p = 0; p < P; ++p)
      for (const Loop& loop : model.patches[p].loops)
        for (const CurveRef& c : loop.curves) writer[c.curve] = std::min(writer[c.curve], run.assignment[p]);
    for (auto& w : writer) w = w == K ? 0 : w;
    out.put(writer);
  });
  ByteReader step3(message);
  get_error(step3);
  const std::vector<char> flip = step3.get_vector<char>();
  const std::vector<std::int32_t> writer = step3.get_vector<std::int32_t>();

  // 4. Every rank writes its part; any failure takes every part back.
  MshPart part;
  part.patches = mine;
  part.flipped = flip;
  part.first_triangle.assign(P, 0);
  for (std::uint32_t p = 0; p + 1 < P; ++p) part.first_triangle[p + 1] = part.first_triangle[p] + n_triangles[p];
  part.n_triangles = P ? part.first_triangle[P - 1] + n_triangles[P - 1] : 0;
  part.writes_curve.resize(writer.size());
  for (std::size_t c = 0; c < writer.size(); ++c) part.writes_curve[c] = writer[c] == me;
  for (const std::uint32_t p : mine) {
    Triangles t = std::move(slots[p].triangles);
    if (flip[p])
      for (auto& tri : t) std::swap(tri[1], tri[2]);
    part.triangles.push_back(std::move(t));
  }
  const std::string path = part_path(run.output, me);
  ByteWriter written;
  try {
    write_msh_part(path, model, part);
    put_error(written, nullptr);
  } catch (...) {
    put_error(written, std::current_exception());
  }
  const std::vector<Bytes> all_written = gather(written.bytes());
  if (me == 0) {
    std::vector<ByteReader> in;
    error = first_error(all_written, in);
  }
  verdict(error, message, [](ByteWriter&) {});
  ByteReader step4(message);
  if (std::exception_ptr e = get_error(step4)) {
    std::error_code ec;
    fs::remove(path, ec);
    if (me == 0) std::rethrow_exception(e);
    return {};
  }
  std::vector<std::string> paths;
  for (int r = 0; r < K; ++r) paths.push_back(part_path(run.output, r));
  return paths;
}

}  // namespace

std::string part_path(const std::string& output, int r) {
  const fs::path path(output);
  return (path.parent_path() / (path.stem().string() + "_" + std::to_string(r + 1) + path.extension().string()))
      .string();
}

std::vector<std::string> mesh_partitioned(const Model& model, const Options& options, const std::string& input,
                                          const std::string& output) {
  check_model(model);
  if (options.threads < 0) throw InputError("", 0, "thread count must be >= 0");
  Run run;
  run.input = input;
  run.output = output;
  run.options = options;
  run.options.validate = false;
  run.options.stitch = false;
  run.n_points = model.n_points();
  {
    const detail::PreparedModel prepared = detail::prepare_model(model);
    std::vector<std::size_t> sizes(prepared.n_patches());
    for (std::size_t p = 0; p < sizes.size(); ++p) sizes[p] = prepared.size(p);
    run.assignment = assign_patches(sizes, n_ranks());
  }
  ByteWriter command;
  command.put(Command::kMeshPartitioned);
  put_run(command, run);
  broadcast(command.bytes());
  return run_part(run, &model);
}

void serve_mesh_partitioned(ByteReader& message) { run_part(get_run(message), nullptr); }

}  // namespace sdmesh::distributed
