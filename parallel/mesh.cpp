#include <sdmesh/mesh.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <sdmesh/error.h>

#include "core/huge_pages.h"
#include "core/plane_mesher.h"
#include "parallel/orient.h"
#include "parallel/stitch.h"
#include "patches/plane_domain.h"
#include "check/quality.h"
#include "patches/surface_domain.h"

namespace sdmesh {
namespace {

// The result of one patch, written into its own slot so that assembly in patch
// order does not depend on which task ends first.
struct PatchSlot {
  std::vector<std::array<std::uint32_t, 3>> triangles;  // global indices
  detail::PatchTopology topology;                       // when stitching
  PatchReport report;
  std::exception_ptr error;
};

MeshError front_error(std::size_t p, const detail::FrontError& e, const std::vector<std::uint32_t>& global,
                      double x, double y, double z) {
  std::vector<std::array<std::uint32_t, 2>> front;
  front.reserve(e.front.size());
  for (const auto& s : e.front) front.push_back({global[s[0]], global[s[1]]});
  const std::size_t n_left = front.size();
  return MeshError(static_cast<int>(p),
                   "front could not close at segment " + std::to_string(global[e.a]) + "-" +
                       std::to_string(global[e.b]) + " near (" + std::to_string(x) + ", " +
                       std::to_string(y) + ", " + std::to_string(z) + "): " + e.what() + " (" +
                       std::to_string(n_left) + " front segments left)",
                   std::move(front));
}

// Stores a patch's triangles in model indices, and its counts and time.
void store(PatchSlot& slot, const std::vector<std::uint32_t>& global,
           const std::vector<std::array<std::uint32_t, 3>>& local,
           std::chrono::steady_clock::time_point t0) {
  slot.report.n_points = global.size();
  slot.triangles.reserve(local.size());
  for (const auto& t : local) slot.triangles.push_back({global[t[0]], global[t[1]], global[t[2]]});
  slot.report.n_triangles = slot.triangles.size();
  slot.report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The patch's half-edges for the OpenMesh mesh, built by its own task, timed.
void prepare_stitch(const Model& model, PatchSlot& slot, const std::vector<std::array<std::uint32_t, 3>>& local,
                    std::vector<std::uint32_t> global) {
  const auto t0 = std::chrono::steady_clock::now();
  slot.topology = detail::patch_topology(local, std::move(global), model.points);
  slot.report.seconds_stitch =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Algorithm 3 on one patch of a surface model.
void mesh_surface_patch(const detail::PreparedModel& prepared, std::size_t p, const Options& options,
                        PatchSlot& slot) {
  const Model& model = *prepared.model;
  const auto t0 = std::chrono::steady_clock::now();
  detail::SurfacePatch patch = detail::make_surface_patch(prepared, p);
  std::vector<std::array<std::uint32_t, 3>> local;
  detail::SurfaceStats stats;
  try {
    local = detail::mesh_surface(patch.problem, &stats, options.cancel);
  } catch (const detail::FrontError& e) {
    const auto& A = patch.problem.points[e.a];
    throw front_error(p, e, patch.global, A.x, A.y, A.z);
  }
  std::vector<char> used(patch.global.size(), 0);
  for (const auto& t : local)
    for (auto v : t) used[v] = 1;
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i])
      throw MeshError(static_cast<int>(p), "point " + std::to_string(patch.global[i]) +
                                               " was not reached by the front");
  }
  slot.report.n_repair_flips = stats.n_flips;
  slot.report.n_deferred = stats.n_deferred;
  slot.report.n_reach_growths = stats.n_reach_growths;
  slot.report.n_recovered_regions = stats.n_recovered_regions;
  slot.report.n_recovered_points = stats.n_recovered_points;
  store(slot, patch.global, local, t0);
  if (options.stitch) prepare_stitch(model, slot, local, std::move(patch.global));
}

void mesh_patch(const detail::PreparedModel& prepared, std::size_t p, const Options& options, PatchSlot& slot) {
  if (!prepared.plane) return mesh_surface_patch(prepared, p, options, slot);
  const Model& model = *prepared.model;
  const auto t0 = std::chrono::steady_clock::now();
  detail::PlanePatch patch = detail::make_plane_patch(prepared, p);
  std::vector<std::array<std::uint32_t, 3>> local;
  try {
    local = detail::mesh_plane(patch.problem, nullptr, options.cancel);
  } catch (const detail::FrontError& e) {
    const auto& A = patch.problem.points[e.a];
    throw front_error(p, e, patch.global, A.x, A.y, 0.0);
  }
  if (options.validate) {
    slot.report.min_angle_deg = detail::min_angle_deg(patch.problem.points, local);
    slot.report.n_delaunay_violations =
        detail::count_delaunay_violations(patch.problem.points, local);
  }
  if (patch.reversed)  // loops clockwise: the patch normal is -z
    for (auto& t : local) std::swap(t[1], t[2]);
  store(slot, patch.global, local, t0);
  if (options.stitch) prepare_stitch(model, slot, local, std::move(patch.global));
}

}  // namespace

MeshResult mesh(const Model& model, const Options& options) {
  const auto t0 = std::chrono::steady_clock::now();
  check_model(model);
  if (options.threads < 0) throw InputError("", 0, "thread count must be >= 0");
  const detail::PreparedModel prepared = detail::prepare_model(model);
  std::vector<PatchSlot> slots(model.patches.size());
  auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
  // Progress: the share of the model's points in finished patches, one call at a time.
  const std::size_t n_owned = prepared.n_owned;
  std::mutex progress_mutex;
  std::size_t done = 0, points_done = 0;
  auto report_progress = [&](std::size_t p) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    points_done += prepared.interior[p].size();
    Progress pr;
    pr.patches_done = done;
    pr.n_patches = slots.size();
    pr.fraction = n_owned ? static_cast<double>(points_done) / n_owned
                          : static_cast<double>(done) / slots.size();
    options.progress(pr);
  };
  // Largest patch first (points, then index: deterministic), handed out one at a
  // time from a shared counter, so that the last patch to start is a small one
  // (longest-processing-time-first list scheduling). Each patch writes its own
  // slot, so the order of completion never shows in the result.
  std::vector<std::uint32_t> order(slots.size());
  for (std::uint32_t p = 0; p < order.size(); ++p) order[p] = p;
  std::vector<std::size_t> patch_size(slots.size(), 0);
  for (std::size_t p = 0; p < slots.size(); ++p) patch_size[p] = prepared.size(p);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return patch_size[a] > patch_size[b];
  });
  std::atomic<std::size_t> next{0};
  auto run_all = [&] {
    const std::size_t n_workers =
        std::min<std::size_t>(slots.size(), static_cast<std::size_t>(
                                                tbb::this_task_arena::max_concurrency()));
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n_workers, 1),
        [&](const tbb::blocked_range<std::size_t>&) {
          for (std::size_t k; (k = next.fetch_add(1)) < order.size();) {
            const std::uint32_t p = order[k];
            try {
              if (cancelled()) return;
              mesh_patch(prepared, p, options, slots[p]);
              report_progress(p);
            } catch (...) {
              // Never let an exception escape a task: it becomes the patch's result.
              slots[p].error = std::current_exception();
            }
          }
        },
        tbb::simple_partitioner());
  };
  // An arena wider than the machine needs the process-wide limit raised for the
  // duration of the call (otherwise TBB caps it and prints a warning).
  std::unique_ptr<tbb::global_control> limit;
  std::unique_ptr<tbb::task_arena> arena;
  if (options.threads > 0) {
    if (static_cast<std::size_t>(options.threads) >
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)) {
      limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(options.threads));
    }
    arena = std::make_unique<tbb::task_arena>(options.threads);
  }
  // Meshing and stitching both run on the arena's threads only.
  auto in_arena = [&arena](const auto& work) {
    if (arena) arena->execute(work);
    else work();
  };
  in_arena(run_all);

  MeshResult result;
  if (cancelled()) throw Cancelled();
  for (std::size_t p = 0; p < slots.size(); ++p) {
    if (!slots[p].error) continue;
    if (!options.keep_going) std::rethrow_exception(slots[p].error);  // first failing patch
    try {
      std::rethrow_exception(slots[p].error);
    } catch (const Cancelled&) {
      throw;
    } catch (const InputError&) {
      throw;  // bad input is the caller's to fix, not a patch failure
    } catch (const std::exception& e) {  // MeshError and anything else a patch threw
      slots[p].report.error = e.what();
    }
    slots[p].triangles.clear();
    slots[p].topology = {};
    slots[p].report.n_triangles = 0;
  }
  const auto t1 = std::chrono::steady_clock::now();
  result.seconds_mesh = std::chrono::duration<double>(t1 - t0).count();
  // Orientation from the loops (a patch's triangles run its loops' way) and each
  // closed part's volume (Options::orientation), then the triangles in patch order with the flipped patches reversed, then the OpenMesh
  // mesh from each patch's half-edges (each patch's task built them).
  in_arena([&] {
    const std::size_t P = slots.size();
    std::vector<std::size_t> n_tris(P), offset(P + 1, 0);
    std::vector<char> skip(P);
    std::vector<detail::TriangleSpan> spans(P);
    for (std::size_t p = 0; p < P; ++p) {
      n_tris[p] = slots[p].triangles.size();
      skip[p] = n_tris[p] == 0;
      offset[p + 1] = offset[p] + n_tris[p];
      spans[p] = {slots[p].triangles.data(), n_tris[p]};
    }
    const std::vector<char> flip =
        detail::choose_flips(model.points, detail::colour_from_loops(prepared, skip), spans,
                             options.orientation, result.parts);
    detail::assign_huge(result.triangles, offset[P], {});
    detail::assign_huge(result.triangle_patch, offset[P], std::uint32_t{0});
    tbb::parallel_for(std::size_t{0}, P, [&](std::size_t p) {
      auto out = result.triangles.begin() + static_cast<std::ptrdiff_t>(offset[p]);
      if (flip[p]) {
        for (const auto& t : slots[p].triangles) *out++ = {t[0], t[2], t[1]};
      } else {
        std::copy(slots[p].triangles.begin(), slots[p].triangles.end(), out);
      }
      std::fill_n(result.triangle_patch.begin() + static_cast<std::ptrdiff_t>(offset[p]), n_tris[p],
                  static_cast<std::uint32_t>(p));
      slots[p].triangles = {};
      slots[p].topology.face_offset = static_cast<std::uint32_t>(offset[p]);
    });
    for (std::uint32_t p = 0; p < P; ++p)
      if (flip[p]) result.flipped_patches.push_back(p);
    std::vector<detail::PatchTopology> topology;
    topology.reserve(P);
    for (auto& s : slots) {
      result.patches.push_back(std::move(s.report));
      topology.push_back(std::move(s.topology));
    }
    slots.clear();
    if (!options.stitch) return;
    result.mesh = detail::assemble(model, result, topology, flip);
    topology.clear();
    if (!result.mesh) result.mesh = detail::build_by_add_face(model, result);  // names the face
  });
  result.seconds_stitch =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  return result;
}

}  // namespace sdmesh
