// mesh_surface(): Algorithm 3's front on a patch, and where it fails or leaves
// Definition 4 d) broken, the attempts that follow (docs/algorithm3.md, Recovery):
// the whole patch in its best-fit plane, unfolded around a fold, or as two layers.
#include <string>
#include <utility>

#include "core/surface_checks.h"
#include "core/surface_front.h"
#include "core/surface_mesher.h"
#include "core/unfold.h"

namespace sdmesh::detail {
namespace {

constexpr std::uint32_t kNoPoint = ~std::uint32_t{0};

// The whole patch by projection (run_projected(), core/surface_front.h), or through the
// unfolding where one is given, kept only when it is sound and passes Definition
// 4 d) after the repair pass; else why says why.
std::vector<std::array<std::uint32_t, 3>> projected_patch(const SurfaceProblem& problem, SurfaceStats& stats,
                                                          const std::atomic<bool>* cancel, std::string& why,
                                                          const std::vector<Vec2>* unfolded = nullptr) {
  std::vector<std::array<std::uint32_t, 3>> triangles = run_projected(problem, stats, cancel, why, unfolded);
  if (why.empty()) why = unsound(problem, triangles);
  const std::size_t bad = why.empty() ? count_d_violations(problem, triangles) : 0;
  if (bad > 0) why = "in the projection, Definition 4 d) fails at " + std::to_string(bad) + " edges after repair";
  return triangles;
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> mesh_surface(const SurfaceProblem& problem,
                                                       SurfaceStats* stats,
                                                       const std::atomic<bool>* cancel,
                                                       std::atomic<std::size_t>* placed,
                                                       std::vector<std::uint32_t>* twins) {
  // The front's twins hold for its own triangles only: cleared by any other return.
  std::vector<std::uint32_t> front_twins;
  struct Clear {
    std::vector<std::uint32_t>* twins;
    ~Clear() {
      if (twins) twins->clear();
    }
  } clear_on_other_returns{twins};
  SurfaceStats local;
  SurfaceStats& out = stats ? *stats : local;
  // A rerun's triangles and stats, with the first run's deferrals and growths.
  auto take = [&out](SurfaceStats& rerun, std::vector<std::array<std::uint32_t, 3>> tris) {
    rerun.n_deferred += out.n_deferred;
    rerun.n_reach_growths += out.n_reach_growths;
    out = rerun;
    return tris;
  };
  std::string failure;
  FrontError first(0, 0, "");
  try {
    std::vector<std::array<std::uint32_t, 3>> triangles =
        run_front(problem, out, cancel, nullptr, placed, twins ? &front_twins : nullptr);
    // A front that closed over a point it never reached, or closed into more than
    // one fan at a point, failed like a stalled one.
    // A run that never departed from the paper (no deferral, no repair, no
    // recovery) keeps the front's invariants throughout; the O(T) check is for the
    // others.
    // Embedded curves: the check also sees that each is an edge.
    const bool departed = out.n_deferred > 0 || out.n_suspects > 0 || out.n_reach_growths > 0 ||
                          out.n_recovered_regions > 0 || out.n_rejected > 0 || !problem.constraints.empty();
    std::array<std::uint32_t, 2> where{kNoPoint, kNoPoint};
    std::string wrong = departed ? unsound(problem, triangles, &where) : std::string();
    // Where the recovery filled a region, its triangles must also pass Definition 4
    // d) after the repair pass (a cloud far from any surface may not).
    std::size_t bad = 0;
    if (wrong.empty() && out.n_suspects > 0) bad = count_d_violations(problem, triangles);
    if (wrong.empty() && bad > 0 && out.n_recovered_regions > 0)
      wrong = "breaks Definition 4 d) at " + std::to_string(bad) + " edges after the recovery";
    auto front_result = [&] {
      if (twins) twins->swap(front_twins);
      clear_on_other_returns.twins = nullptr;
      return std::move(triangles);
    };
    if (wrong.empty() && bad == 0) return front_result();
    if (wrong.empty()) {
      // The front closed soundly but the repair pass left edges breaking d): the
      // whole patch by projection where that does better, else the front's mesh
      // (the certificate then reports the edges).
      SurfaceStats again;
      std::string why;
      std::vector<std::array<std::uint32_t, 3>> other = projected_patch(problem, again, cancel, why);
      if (why.empty()) return take(again, std::move(other));
      return front_result();
    }
    std::uint32_t v = problem.loops.empty() || problem.loops[0].size() < 2 ? 0 : problem.loops[0][0];
    std::uint32_t w = problem.loops.empty() ? v : problem.loops[0][1];
    if (where[0] != kNoPoint) v = where[0], w = where[1];  // the embedded segment that is no edge
    first = FrontError(v, w, "the closed front " + wrong);
  } catch (const FrontError& e) {
    first = e;
  }
  // The front failed: the whole patch by projection, where it lies flat enough.
  SurfaceStats again;
  again.n_steps = out.n_steps;
  std::string why;
  std::vector<std::array<std::uint32_t, 3>> triangles = projected_patch(problem, again, cancel, why);
  if (!why.empty()) {
    // A fold: the patch unfolded around it, where its single loop crosses the
    // layers' mid-plane twice; else the front run on the two layers.
    std::vector<Vec2> unfolded;
    std::string unfold_why;
    if (unfold(problem, unfolded, unfold_why)) {
      SurfaceStats flat;
      flat.n_steps = out.n_steps;
      std::vector<std::array<std::uint32_t, 3>> tris = projected_patch(problem, flat, cancel, unfold_why, &unfolded);
      if (unfold_why.empty()) return take(flat, std::move(tris));
    }
    Layers layers;
    std::string fold_why;
    if (find_layers(problem, layers, fold_why)) {
      SurfaceStats folded;
      try {
        std::vector<std::array<std::uint32_t, 3>> tris = run_front(problem, folded, cancel, &layers, placed);
        fold_why = unsound(problem, tris);
        if (fold_why.empty() && count_d_violations(problem, tris) > 0) fold_why = "Definition 4 d) fails";
        if (fold_why.empty()) {
          folded.n_recovered_regions += 1;
          folded.n_recovered_points += problem.points.size();
          out = folded;
          return tris;
        }
      } catch (const FrontError& e) {
        fold_why = e.what();
      }
    }
    throw FrontError(first.a, first.b,
                     std::string(first.what()) + "; nor does the patch project one-to-one onto a plane (" +
                         why + "), nor unfold (" + unfold_why + "), nor mesh as two layers (" + fold_why + ")",
                     first.front);
  }
  return take(again, std::move(triangles));
}

}  // namespace sdmesh::detail
