// One patch meshed on its own (mesh_patch), and the patches of a model on the
// caller's arena (mesh_patches); see parallel/mesh_patch.h.
#include "parallel/mesh_patch.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include <sdmesh/error.h>

#include "check/quality.h"
#include "core/huge_pages.h"
#include "core/plane_mesher.h"
#include "core/patch_split.h"
#include "core/surface_mesher.h"
#include "parallel/mesh_progress.h"
#include "patches/plane_domain.h"
#include "patches/surface_domain.h"

namespace sdmesh::detail {
namespace {

// Triangles from which a patch maps its triangles to model indices in parallel.
constexpr std::size_t kParallelMap = std::size_t{1} << 16;

using Clock = std::chrono::steady_clock;
using Triangles = std::vector<std::array<std::uint32_t, 3>>;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The error of a front that could not close, in model indices.
MeshError front_error(std::size_t p, const FrontError& e, const std::vector<std::uint32_t>& global, double x,
                      double y, double z) {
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

// A piece's FrontError in the piece's indices, turned into the problem's.
FrontError in_problem(const FrontError& e, const std::vector<std::uint32_t>& g) {
  std::vector<std::array<std::uint32_t, 2>> front;
  for (const auto& f : e.front) front.push_back({g[f[0]], g[f[1]]});
  return FrontError(g[e.a], g[e.b], e.what(), std::move(front));
}

// A patch cut recursively (core/patch_split.h), as a tree: a cut's corridor and
// its two sides, or an uncut piece's triangles and their twins (the front's
// adjacency, over its own triangles). The plane's are in the patch's indices; a
// surface level's in its own problem's until its parent renumbers them.
struct Part {
  Triangles triangles;
  std::vector<std::uint32_t> twins;
  std::array<std::unique_ptr<Part>, 2> side;  // set where the piece was cut
};

// The parts of a tree in the order that joining each cut level by level gives: a
// cut's corridor, then its side 0's parts, then its side 1's.
std::vector<Part*> preorder(Part& root) {
  std::vector<Part*> order;
  std::vector<Part*> todo{&root};
  while (!todo.empty()) {  // depth first, side 0 before side 1
    Part* p = todo.back();
    todo.pop_back();
    order.push_back(p);
    if (p->side[0]) todo.push_back(p->side[1].get()), todo.push_back(p->side[0].get());
  }
  return order;
}

// Algorithm 2 on a plane domain (problem; to_patch: its index -> the patch's, null
// where it is the patch), cut into pieces meshed in parallel where it has at least
// split_points points (Options::split_points): 10^6 points make four pieces by
// default. Each level maps its indices to the patch's straight away (the maps are
// composed, one pass over a piece's points), so that the triangles are copied once,
// by flatten(), not once per level. A FrontError leaves in the patch's indices.
std::unique_ptr<Part> mesh_plane_part(const PlaneProblem& problem, const std::vector<std::uint32_t>* to_patch,
                                      std::size_t split_points, const std::atomic<bool>* cancel,
                                      std::atomic<std::size_t>* placed, bool twins) {
  auto part = std::make_unique<Part>();
  auto to_patch_indices = [&](Triangles& triangles) {
    if (to_patch) renumber(triangles, *to_patch);
  };
  PlaneSplit split;
  try {
    if (split_points == 0 || problem.points.size() < split_points || !split_plane(problem, split)) {
      part->triangles = mesh_plane(problem, nullptr, cancel, placed, twins ? &part->twins : nullptr);
      to_patch_indices(part->triangles);
      return part;
    }
  } catch (const FrontError& e) {
    if (to_patch) throw in_problem(e, *to_patch);
    throw;
  }
  part->triangles = std::move(split.corridor);
  to_patch_indices(part->triangles);
  // Each side on its own task, with its index -> the patch's.
  std::array<std::vector<std::uint32_t>, 2> maps;
  auto side = [&](int k) {
    if (!to_patch) {
      maps[k] = std::move(split.global[k]);
    } else {
      maps[k].resize(split.global[k].size());
      for (std::size_t i = 0; i < maps[k].size(); ++i) maps[k][i] = (*to_patch)[split.global[k][i]];
    }
    part->side[k] = mesh_plane_part(split.pieces[k], &maps[k], split_points, cancel, placed, twins);
  };
  tbb::parallel_invoke([&] { side(0); }, [&] { side(1); });
  return part;
}

// The parts of a cut plane domain as one list, in the order that joining each cut
// level by level gives (a cut's corridor, then its side 0's list, then its side
// 1's), and the twins over it: the corridors' faces have none (kNoTwin: the sides
// of a cut, which patch_topology() pairs by their ends), each uncut piece's are
// shifted to where its faces land. Twins empty where a piece's front gave none.
Triangles flatten(Part& root, std::vector<std::uint32_t>* twins) {
  if (!root.side[0]) {
    if (twins) *twins = std::move(root.twins);
    return std::move(root.triangles);
  }
  const std::vector<Part*> order = preorder(root);
  std::size_t total = 0;
  bool all_twins = twins != nullptr;
  for (const Part* p : order) {
    total += p->triangles.size();
    if (!p->side[0] && p->twins.size() != 3 * p->triangles.size()) all_twins = false;
  }
  Triangles joined;
  auto join_triangles = [&] {
    joined.reserve(total);
    advise_huge_pages(joined.data(), total * sizeof(joined[0]));
    for (const Part* p : order) joined.insert(joined.end(), p->triangles.begin(), p->triangles.end());
  };
  auto shift_twins = [&] {
    if (!twins) return;
    twins->clear();
    if (!all_twins) return;
    assign_huge(*twins, 3 * total, kNoTwin);
    std::uint32_t* out = twins->data();
    for (Part* p : order) {
      if (p->side[0]) {  // a corridor: no twins
        out += 3 * p->triangles.size();
        continue;
      }
      const std::uint32_t shift = static_cast<std::uint32_t>(out - twins->data());
      for (std::uint32_t t : p->twins) *out++ = t == kNoTwin ? t : t + shift;
      std::vector<std::uint32_t>().swap(p->twins);
    }
  };
  tbb::parallel_invoke(join_triangles, shift_twins);
  return joined;
}

// Algorithm 2 on a plane domain, cut into pieces meshed in parallel where it has at
// least split_points points (mesh_plane_part(), flatten()).
// twins (null: not wanted): the front's adjacency (mesh_plane()), in the joined
// list's half-edges; the corridor's and the pieces' sides of the cut have none
// (kNoTwin), which patch_topology() pairs by their ends. Empty where a piece's
// front gave none.
Triangles mesh_plane_pieces(const PlaneProblem& problem, std::size_t split_points, const std::atomic<bool>* cancel,
                            std::atomic<std::size_t>* placed, std::vector<std::uint32_t>* twins) {
  std::unique_ptr<Part> root = mesh_plane_part(problem, nullptr, split_points, cancel, placed, twins != nullptr);
  return flatten(*root, twins);
}

// Algorithm 3 on a surface patch (problem), cut into pieces meshed in parallel
// where it has at least split_points points (core/patch_split.h), as a tree in the
// problem's indices: each side is renumbered into them on its own task, then the
// faces near the corridor are mended in place (repair_joined()), so that the
// triangles are copied once, by flatten(). The corridor's edges are loop segments
// of the pieces, so Definition 4 d) across them is mended by the repair pass;
// where a piece fails, or the mended whole still breaks d), the problem is meshed
// whole (a choice that depends on the points only, not on the threads). The faces
// the repair pass may have changed lose their twins (patch_topology() pairs them
// by their ends).
std::unique_ptr<Part> mesh_surface_part(const SurfaceProblem& problem, std::size_t split_points, SurfaceStats& stats,
                                        const std::atomic<bool>* cancel, std::atomic<std::size_t>* placed,
                                        bool twins) {
  auto whole = [&] {
    auto part = std::make_unique<Part>();
    part->triangles = mesh_surface(problem, &stats, cancel, placed, twins ? &part->twins : nullptr);
    return part;
  };
  SurfaceSplit split;
  if (split_points == 0 || problem.points.size() < split_points || !split_surface(problem, split)) return whole();
  std::array<std::unique_ptr<Part>, 2> side;
  std::array<SurfaceStats, 2> piece_stats;
  std::array<bool, 2> failed{false, false};
  auto piece = [&](int k) {
    try {
      side[k] = mesh_surface_part(split.pieces[k], split_points, piece_stats[k], cancel, placed, twins);
    } catch (const FrontError&) {
      failed[k] = true;
      return;
    }
    for (Part* p : preorder(*side[k])) renumber(p->triangles, split.global[k]);
  };
  tbb::parallel_invoke([&] { piece(0); }, [&] { piece(1); });
  if (failed[0] || failed[1]) return whole();
  auto part = std::make_unique<Part>();
  part->triangles = std::move(split.corridor);
  part->side = std::move(side);
  const std::vector<Part*> order = preorder(*part);
  std::vector<Triangles*> lists;
  for (Part* p : order) lists.push_back(&p->triangles);
  std::size_t flips = 0;
  std::vector<FaceAt> near;
  if (!repair_joined(problem, part->triangles, lists, flips, &near)) return whole();
  stats = piece_stats[0];
  stats += piece_stats[1];
  stats.n_flips += flips;
  for (const FaceAt& at : near) {
    std::vector<std::uint32_t>& t = order[at.list]->twins;  // a corridor's are empty
    if (t.size() != 3 * order[at.list]->triangles.size()) continue;
    for (std::uint32_t k = 0; k < 3; ++k) {
      std::uint32_t& mine = t[3 * at.index + k];
      if (mine != kNoTwin) t[mine] = kNoTwin;
      mine = kNoTwin;
    }
  }
  return part;
}

// mesh_surface_part() joined into one list (flatten()), with the twins over it
// (null: not wanted; empty where a piece's front gave none).
Triangles mesh_surface_pieces(const SurfaceProblem& problem, std::size_t split_points, SurfaceStats& stats,
                              const std::atomic<bool>* cancel, std::atomic<std::size_t>* placed,
                              std::vector<std::uint32_t>* twins) {
  std::unique_ptr<Part> root = mesh_surface_part(problem, split_points, stats, cancel, placed, twins != nullptr);
  return flatten(*root, twins);
}

// What the two algorithms differ in, each returning the patch's triangles over its
// local points, as its loops run, and the local -> model map.
// twins (null: not wanted): the front's adjacency, for patch_topology() (see
// mesh_plane_pieces()).
Triangles run_plane(const PreparedModel& prepared, std::size_t p, const Options& options, PatchReport& report,
                    std::vector<std::uint32_t>& global, std::atomic<std::size_t>* placed,
                    std::vector<std::uint32_t>* twins) {
  PlanePatch patch = make_plane_patch(prepared, p);
  Triangles local;
  try {
    local = mesh_plane_pieces(patch.problem, options.split_points, options.cancel, placed, twins);
  } catch (const FrontError& e) {
    const auto& A = patch.problem.points[e.a];
    throw front_error(p, e, patch.global, A.x, A.y, 0.0);
  }
  if (options.validate) {  // the plane figures: the surface ones are validate()'s
    report.min_angle_deg = min_angle_deg(patch.problem.points, local);
    report.n_delaunay_violations = count_delaunay_violations(patch.problem.points, local);
  }
  if (patch.reversed) {  // loops clockwise: the patch normal is -z
    for (auto& t : local) std::swap(t[1], t[2]);
    // Half-edge k of (t0 t1 t2) is half-edge 2 - k of (t0 t2 t1), run backwards.
    auto flipped = [](std::uint32_t h) { return h == kNoTwin ? h : h - h % 3 + 2 - h % 3; };
    if (twins)
      for (std::size_t f = 0; 3 * f < twins->size(); ++f) {
        std::uint32_t* t = twins->data() + 3 * f;
        const std::uint32_t t0 = t[0];
        t[0] = flipped(t[2]);
        t[1] = flipped(t[1]);
        t[2] = flipped(t0);
      }
  }
  global = std::move(patch.global);
  return local;
}

Triangles run_surface(const PreparedModel& prepared, std::size_t p, const Options& options, PatchReport& report,
                      std::vector<std::uint32_t>& global, std::atomic<std::size_t>* placed,
                      std::vector<std::uint32_t>* twins) {
  SurfacePatch patch = make_surface_patch(prepared, p);
  Triangles local;
  SurfaceStats stats;
  try {
    local = mesh_surface_pieces(patch.problem, options.split_points, stats, options.cancel, placed, twins);
  } catch (const FrontError& e) {
    const auto& A = patch.problem.points[e.a];
    throw front_error(p, e, patch.global, A.x, A.y, A.z);
  }
  report.n_repair_flips = stats.n_flips;
  report.n_deferred = stats.n_deferred;
  report.n_reach_growths = stats.n_reach_growths;
  report.n_recovered_regions = stats.n_recovered_regions;
  report.n_recovered_points = stats.n_recovered_points;
  global = std::move(patch.global);
  return local;
}

}  // namespace

void mesh_patch(const PreparedModel& prepared, std::size_t p, const Options& options, PatchMesh& slot,
                std::atomic<std::size_t>* placed) {
  const auto t0 = Clock::now();
  // The front's twins only where the half-edges are built.
  std::vector<std::uint32_t> global, twins;
  std::vector<std::uint32_t>* wanted = options.stitch ? &twins : nullptr;
  Triangles local = prepared.plane ? run_plane(prepared, p, options, slot.report, global, placed, wanted)
                                   : run_surface(prepared, p, options, slot.report, global, placed, wanted);
  // Nothing lost: every point of the patch is a vertex of its triangles. In
  // parallel for a big patch that holds most of the model's points (the one of a
  // one-patch model is alone by then); beside other patches, serially.
  const std::size_t F = local.size();
  const bool alone = alone_on_critical_path(prepared.size(p), prepared.model->n_points());
  const bool in_parallel = alone && F >= kParallelMap;
  auto for_faces = [&](const auto& body) {
    if (in_parallel)
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, F, kParallelMap / 4),
                        [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    else
      body(std::size_t{0}, F);
  };
  {
    std::unique_ptr<std::atomic<char>[]> used(new std::atomic<char>[global.size()]());
    for_faces([&](std::size_t first, std::size_t last) {
      for (std::size_t f = first; f < last; ++f)
        for (auto v : local[f]) used[v].store(1, std::memory_order_relaxed);
    });
    for (std::size_t i = 0; i < global.size(); ++i)
      if (!used[i].load(std::memory_order_relaxed))
        throw MeshError(static_cast<int>(p), "point " + std::to_string(global[i]) + " was not reached by the front");
  }
  // The triangles in model indices, renumbered in place once the half-edges (over
  // the patch's own indices) are built: no second list of them.
  auto to_model = [&](const std::vector<std::uint32_t>& g) {
    for_faces([&](std::size_t first, std::size_t last) { renumber(local.data() + first, local.data() + last, g); });
  };
  slot.report.n_points = global.size();
  slot.report.n_triangles = F;
  if (!options.stitch) {
    to_model(global);
    slot.triangles = std::move(local);
    slot.report.seconds = seconds_since(t0);
    return;
  }
  slot.report.seconds = seconds_since(t0);
  // The patch's half-edges for the OpenMesh mesh, built by its own task, timed.
  const auto t1 = Clock::now();
  slot.topology = patch_topology(local, std::move(global), prepared.model->points, std::move(twins), alone);
  slot.report.seconds_stitch = seconds_since(t1);
  // The renumbering counts with the meshing.
  const auto t2 = Clock::now();
  to_model(slot.topology.global);
  slot.triangles = std::move(local);
  slot.report.seconds += seconds_since(t2);
}

std::vector<PatchMesh> mesh_patches(const PreparedModel& prepared, const std::vector<std::uint32_t>& which,
                                    const Options& options) {
  std::vector<PatchMesh> slots(prepared.n_patches());
  const auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
  // Progress: points placed, after each patch and polled while they run.
  std::vector<std::size_t> points(prepared.n_patches(), 0);
  for (std::uint32_t p : which) points[p] = prepared.size(p);
  MeshProgress progress(options, std::move(points), which.size());
  // Largest patch first (points, then index: deterministic), handed out one at a
  // time from a shared counter, so that the last patch to start is a small one
  // (longest-processing-time-first list scheduling). Each patch writes its own
  // slot, so the order of completion never shows in the result.
  std::vector<std::uint32_t> order = which;
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> patch_size(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) patch_size[k] = prepared.size(order[k]);
  std::vector<std::size_t> rank(order.size());
  for (std::size_t k = 0; k < rank.size(); ++k) rank[k] = k;
  std::stable_sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t b) { return patch_size[a] > patch_size[b]; });
  std::atomic<std::size_t> next{0};
  const std::size_t n_workers =
      std::min<std::size_t>(order.size(), static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()));
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n_workers, 1),
      [&](const tbb::blocked_range<std::size_t>&) {
        for (std::size_t k; (k = next.fetch_add(1)) < rank.size();) {
          const std::uint32_t p = order[rank[k]];
          try {
            if (cancelled()) return;
            mesh_patch(prepared, p, options, slots[p], progress.placed(p));
            progress.finished(p);
          } catch (...) {
            // Never let an exception escape a task: it becomes the patch's result.
            slots[p].error = std::current_exception();
          }
        }
      },
      tbb::simple_partitioner());
  progress.stop();
  return slots;
}

}  // namespace sdmesh::detail
