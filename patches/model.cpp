#include <sdmesh/model.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <string>

#include <sdmesh/error.h>

namespace sdmesh {

namespace {
constexpr double kMaxCoordinate = 1e75;
}  // namespace

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

long line_at(const std::vector<long>& lines, std::size_t i) {
  return i < lines.size() ? lines[i] : 0;
}

std::uint32_t start_of(const Curve& c, bool reversed) {
  return reversed ? c.points.back() : c.points.front();
}

std::uint32_t end_of(const Curve& c, bool reversed) {
  return reversed ? c.points.front() : c.points.back();
}

// A curve reference as the MPC file writes it: signed and 1-based.
std::string ref_name(const CurveRef& r) {
  return (r.reversed ? "-" : "+") + std::to_string(std::size_t{r.curve} + 1);
}

std::string loop_name(std::size_t p, std::size_t l) {
  return "patch " + std::to_string(p) + ", loop " + std::to_string(l + 1);
}

}  // namespace

std::vector<std::vector<std::uint32_t>> patch_loops(const Model& model, std::size_t p) {
  std::vector<std::vector<std::uint32_t>> loops;
  const Patch& patch = model.patches.at(p);
  loops.reserve(patch.loops.size());
  for (const Loop& loop : patch.loops) {
    std::size_t n = 0;
    for (const CurveRef& r : loop.curves) n += model.curves[r.curve].points.size() - 1;
    std::vector<std::uint32_t> cycle;
    cycle.reserve(n);
    // Each curve contributes all its points but the last, which starts the next curve.
    for (const CurveRef& r : loop.curves) {
      const std::vector<std::uint32_t>& pts = model.curves[r.curve].points;
      if (r.reversed) {
        for (std::size_t i = pts.size() - 1; i > 0; --i) cycle.push_back(pts[i]);
      } else {
        cycle.insert(cycle.end(), pts.begin(), pts.end() - 1);
      }
    }
    loops.push_back(std::move(cycle));
  }
  return loops;
}

std::vector<std::array<std::uint32_t, 2>> embedded_segments(const Model& model, std::size_t p) {
  std::vector<std::array<std::uint32_t, 2>> out;
  for (std::uint32_t c : model.patches[p].embedded) {
    const auto& pts = model.curves[c].points;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) out.push_back({pts[i], pts[i + 1]});
  }
  return out;
}

std::vector<std::vector<std::uint32_t>> interior_points(const Model& model) {
  std::vector<std::vector<std::uint32_t>> result(model.patches.size());
  const std::size_t n = std::min(model.points.size(), model.owner.size());
  for (std::size_t i = 0; i < n; ++i) {
    const int o = model.owner[i];
    if (o >= 0 && static_cast<std::size_t>(o) < result.size()) {
      result[static_cast<std::size_t>(o)].push_back(static_cast<std::uint32_t>(i));
    }
  }
  return result;
}

bool is_plane(const Model& model) {
  for (const Point3& q : model.points) {
    if (q.z != 0) return false;
  }
  return true;
}

void check_model(const Model& model) {
  const SourceMap& src = model.source;
  const std::string& file = src.file;
  const std::size_t n_points = model.points.size();
  const std::size_t n_curves = model.curves.size();
  const std::size_t n_patches = model.patches.size();

  if (model.owner.size() != n_points) {
    throw InputError(file, 0, "the model has " + std::to_string(n_points) + " points but " +
                                  std::to_string(model.owner.size()) + " owners");
  }
  if (n_points >= kNone) {
    throw InputError(file, 0, "too many points (" + std::to_string(n_points) +
                                  "); point indices are 32-bit");
  }
  if (n_curves >= kNone || n_patches > static_cast<std::size_t>(INT_MAX)) {
    throw InputError(file, 0, "too many curves or patches");
  }

  for (std::size_t i = 0; i < n_points; ++i) {
    const Point3& q = model.points[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
      throw InputError(file, line_at(src.point_line, i),
                       "point " + std::to_string(i) + " has a coordinate that is not finite");
    }
    // The meshers multiply up to three coordinate differences in floating point
    // (a circumsphere): beyond 1e75 those products could overflow.
    if (std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)}) > kMaxCoordinate) {
      throw InputError(file, line_at(src.point_line, i),
                       "point " + std::to_string(i) +
                           " has a coordinate beyond 1e75 in magnitude; sdmesh supports |x|, |y|, "
                           "|z| <= 1e75 (scale the model)");
    }
    const int o = model.owner[i];
    if (o < -1 || o >= static_cast<long long>(n_patches)) {
      throw InputError(file, line_at(src.point_line, i),
                       "point " + std::to_string(i) + " has owner " + std::to_string(o) +
                           ", not in [-1, " + std::to_string(n_patches) + ")");
    }
  }

  // First curve through each point, to tie owners to curves below.
  std::vector<std::uint32_t> first_curve(n_points, kNone);
  for (std::size_t c = 0; c < n_curves; ++c) {
    const std::vector<std::uint32_t>& pts = model.curves[c].points;
    const long line = line_at(src.curve_line, c);
    const std::string name = "curve " + std::to_string(c + 1);
    if (pts.size() < 2) {
      throw InputError(file, line, name + " has " + std::to_string(pts.size()) +
                                       " point(s); a curve needs at least 2");
    }
    for (std::size_t j = 0; j < pts.size(); ++j) {
      const std::uint32_t v = pts[j];
      if (v >= n_points) {
        throw InputError(file, line, name + " refers to point " + std::to_string(v) +
                                         ", out of range (" + std::to_string(n_points) +
                                         " points)");
      }
      if (j > 0 && pts[j - 1] == v) {
        throw InputError(file, line, name + " repeats point " + std::to_string(v) +
                                         " (a zero-length segment)");
      }
      if (first_curve[v] == kNone) first_curve[v] = static_cast<std::uint32_t>(c);
    }
  }

  std::vector<std::uint8_t> n_uses(n_curves, 0);
  std::vector<std::uint8_t> first_reversed(n_curves, 0);
  std::vector<int> first_patch(n_curves, -1);
  for (std::size_t p = 0; p < n_patches; ++p) {
    const Patch& patch = model.patches[p];
    const long line = line_at(src.patch_line, p);
    if (patch.loops.empty()) {
      throw InputError(file, line, "patch " + std::to_string(p) +
                                       " has no loops (L = 0 is reserved for a later version)");
    }
    for (std::size_t l = 0; l < patch.loops.size(); ++l) {
      const std::vector<CurveRef>& refs = patch.loops[l].curves;
      if (refs.empty()) throw InputError(file, line, loop_name(p, l) + " has no curves");
      std::size_t n_loop_points = 0;
      for (std::size_t j = 0; j < refs.size(); ++j) {
        const CurveRef& r = refs[j];
        if (r.curve >= n_curves) {
          throw InputError(file, line, loop_name(p, l) + " refers to curve " +
                                           std::to_string(std::size_t{r.curve} + 1) +
                                           ", out of range (" + std::to_string(n_curves) +
                                           " curves)");
        }
        const Curve& curve = model.curves[r.curve];
        n_loop_points += curve.points.size() - 1;
        if (j > 0) {
          const CurveRef& prev = refs[j - 1];
          const std::uint32_t end = end_of(model.curves[prev.curve], prev.reversed);
          const std::uint32_t start = start_of(curve, r.reversed);
          if (start != end) {
            throw InputError(file, line, loop_name(p, l) + ": curve " + ref_name(r) +
                                             " starts at point " + std::to_string(start) +
                                             " but curve " + ref_name(prev) + " ends at point " +
                                             std::to_string(end) +
                                             "; the curves of a loop must chain end to start");
          }
        }
        // A curve bounds at most two patch sides. Two patches may run their seam the
        // same way (stitch() then flips the smaller side), but one patch running a
        // curve twice must run it once each way: the same way twice would put both
        // sides of the patch on the left of one curve.
        const std::uint8_t uses = ++n_uses[r.curve];
        if (uses == 1) {
          first_reversed[r.curve] = r.reversed;
          first_patch[r.curve] = static_cast<int>(p);
        } else if (uses == 2 && first_reversed[r.curve] == r.reversed &&
                   first_patch[r.curve] == static_cast<int>(p)) {
          throw InputError(file, line, "curve " + std::to_string(std::size_t{r.curve} + 1) +
                                           " is used twice in the same direction by patch " +
                                           std::to_string(p) +
                                           "; a patch that runs a curve twice must run it "
                                           "once each way");
        } else if (uses > 2) {
          throw InputError(file, line, "curve " + std::to_string(std::size_t{r.curve} + 1) +
                                           " is used a third time (by patch " +
                                           std::to_string(p) +
                                           "); a curve may be used at most twice");
        }
      }
      const std::uint32_t last_end = end_of(model.curves[refs.back().curve], refs.back().reversed);
      const std::uint32_t first_start =
          start_of(model.curves[refs.front().curve], refs.front().reversed);
      if (last_end != first_start) {
        throw InputError(file, line, loop_name(p, l) + " does not close: it starts at point " +
                                         std::to_string(first_start) + " but ends at point " +
                                         std::to_string(last_end));
      }
      if (n_loop_points < 3) {
        throw InputError(file, line, loop_name(p, l) + " has only " +
                                         std::to_string(n_loop_points) +
                                         " point(s); a loop needs at least 3");
      }
    }
  }

  // Embedded curves: in range, bounding no patch, embedded once.
  std::vector<int> embedded_in(n_curves, -1);
  for (std::size_t p = 0; p < n_patches; ++p) {
    const long line = line_at(src.patch_line, p);
    for (std::uint32_t c : model.patches[p].embedded) {
      const std::string name = "curve " + std::to_string(std::size_t{c} + 1);
      if (c >= n_curves) {
        throw InputError(file, line, "patch " + std::to_string(p) + " embeds " + name + ", out of range (" +
                                         std::to_string(n_curves) + " curves)");
      }
      if (n_uses[c] > 0) {
        throw InputError(file, line, "patch " + std::to_string(p) + " embeds " + name +
                                         ", which bounds a patch; an embedded curve lies inside one "
                                         "patch and bounds none");
      }
      if (embedded_in[c] >= 0) {
        throw InputError(file, line, name + " is embedded twice (in patch " + std::to_string(embedded_in[c]) +
                                         " and patch " + std::to_string(p) + "); a curve lies inside one patch");
      }
      embedded_in[c] = static_cast<int>(p);
    }
  }

  for (std::size_t i = 0; i < n_points; ++i) {
    const int o = model.owner[i];
    if (first_curve[i] != kNone && o != -1) {
      throw InputError(file, line_at(src.point_line, i),
                       "point " + std::to_string(i) + " lies on curve " +
                           std::to_string(std::size_t{first_curve[i]} + 1) + " but has owner " +
                           std::to_string(o) + "; curve points must have owner -1");
    }
    if (first_curve[i] == kNone && o == -1) {
      throw InputError(file, line_at(src.point_line, i),
                       "point " + std::to_string(i) +
                           " has owner -1 but lies on no curve; give it the patch that holds it");
    }
  }
}

}  // namespace sdmesh
