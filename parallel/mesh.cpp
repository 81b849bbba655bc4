// mesh(): the model checked and prepared once, its patches meshed in parallel
// (parallel/mesh_patch.cpp), then oriented and assembled (assemble_patches), all on
// one arena of Options::threads threads.
#include <sdmesh/mesh.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <utility>

#include <tbb/parallel_for.h>

#include <sdmesh/error.h>

#include "core/huge_pages.h"
#include "parallel/arena.h"
#include "parallel/mesh_patch.h"
#include "parallel/orient.h"
#include "parallel/stitch.h"

namespace sdmesh {
namespace detail {
namespace {

// The first failing patch rethrown; with keep_going, a patch's failure is kept in
// its report instead and it contributes no triangles (bad input and a cancel are
// the caller's, never a patch's failure).
void settle_errors(std::vector<PatchMesh>& slots, const Options& options) {
  for (PatchMesh& slot : slots) {
    if (!slot.error) continue;
    if (!options.keep_going) std::rethrow_exception(slot.error);
    try {
      std::rethrow_exception(slot.error);
    } catch (const Cancelled&) {
      throw;
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {  // MeshError and anything else a patch threw
      slot.report.error = e.what();
    }
    slot.triangles.clear();
    slot.topology = {};
    slot.report.n_triangles = 0;
  }
}

}  // namespace

// Orientation from the loops (a patch's triangles run its loops' way) and each
// closed part's volume (Options::orientation), then the triangles in patch order
// with the flipped patches reversed, then the OpenMesh mesh from each patch's
// half-edges (each patch's task built them).
MeshResult assemble_patches(const PreparedModel& prepared, std::vector<PatchMesh>&& slots, const Options& options) {
  const Model& model = *prepared.model;
  settle_errors(slots, options);
  MeshResult result;
  const std::size_t P = slots.size();
  std::vector<std::size_t> offset(P + 1, 0);
  std::vector<char> skip(P);
  std::vector<TriangleSpan> spans(P);
  for (std::size_t p = 0; p < P; ++p) {
    const std::size_t n = slots[p].triangles.size();
    skip[p] = n == 0;
    offset[p + 1] = offset[p] + n;
    spans[p] = {slots[p].triangles.data(), n};
  }
  const std::vector<char> flip =
      choose_flips(model.points, colour_from_loops(prepared, skip), spans, options.orientation, result.parts);
  assign_huge(result.triangles, offset[P], {});
  assign_huge(result.triangle_patch, offset[P], std::uint32_t{0});
  tbb::parallel_for(std::size_t{0}, P, [&](std::size_t p) {
    auto out = result.triangles.begin() + static_cast<std::ptrdiff_t>(offset[p]);
    if (flip[p]) {
      for (const auto& t : slots[p].triangles) *out++ = {t[0], t[2], t[1]};
    } else {
      std::copy(slots[p].triangles.begin(), slots[p].triangles.end(), out);
    }
    std::fill_n(result.triangle_patch.begin() + static_cast<std::ptrdiff_t>(offset[p]), offset[p + 1] - offset[p],
                static_cast<std::uint32_t>(p));
    slots[p].triangles = {};
    slots[p].topology.face_offset = static_cast<std::uint32_t>(offset[p]);
  });
  for (std::uint32_t p = 0; p < P; ++p)
    if (flip[p]) result.flipped_patches.push_back(p);
  std::vector<PatchTopology> topology;
  topology.reserve(P);
  for (auto& s : slots) {
    result.patches.push_back(std::move(s.report));
    topology.push_back(std::move(s.topology));
  }
  slots.clear();
  if (!options.stitch) return result;
  result.mesh = assemble(model, result, topology, flip);
  topology.clear();
  if (!result.mesh) result.mesh = build_by_add_face(model, result);  // names the face
  return result;
}

}  // namespace detail

MeshResult mesh(const Model& model, const Options& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
  // The checks and the preparation are O(points) passes that do not poll; a
  // cancel raised meanwhile is seen between them.
  if (cancelled()) throw Cancelled();
  check_model(model);
  if (options.threads < 0) throw InputError("", 0, "thread count must be >= 0");
  if (cancelled()) throw Cancelled();
  const detail::PreparedModel prepared = detail::prepare_model(model);
  if (cancelled()) throw Cancelled();
  std::vector<std::uint32_t> all(model.patches.size());
  for (std::uint32_t p = 0; p < all.size(); ++p) all[p] = p;
  // Meshing and stitching both run on the arena's threads only.
  detail::Arena arena(options.threads);
  std::vector<detail::PatchMesh> slots;
  arena.run([&] { slots = detail::mesh_patches(prepared, all, options); });
  if (cancelled()) throw Cancelled();
  const auto t1 = Clock::now();
  MeshResult result;
  arena.run([&] { result = detail::assemble_patches(prepared, std::move(slots), options); });
  result.seconds_mesh = std::chrono::duration<double>(t1 - t0).count();
  result.seconds_stitch = std::chrono::duration<double>(Clock::now() - t1).count();
  return result;
}

}  // namespace sdmesh
