#include "parallel/orient.h"
#include "core/tolerances.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>

#include <tbb/parallel_for.h>

#include <sdmesh/error.h>

namespace sdmesh {
namespace {

// A seam constraint: patches p and q meet across edge lo-hi; `same` when both
// run the edge in the same direction, so exactly one of them must be flipped.
struct Seam {
  std::uint32_t p, q, lo, hi;
  bool same;
};

// Seam uses (p, a -> b) collected from loops or triangles; each later use of an edge
// by another patch is tied to its first use. An edge used once is a free edge of
// its patch. O(uses) expected.
class SeamFinder {
 public:
  explicit SeamFinder(std::size_t n_uses) { first_.reserve(2 * n_uses); }
  void use(std::uint32_t patch, std::uint32_t a, std::uint32_t b) {
    if (a == b) return;  // a degenerate curve (a pole, an apex) is no edge
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    const std::uint64_t key = (std::uint64_t{lo} << 32) | hi;
    const auto [it, inserted] = first_.try_emplace(key, FirstUse{patch, a < b, 0});
    ++it->second.uses;
    if (inserted || it->second.patch == patch) return;
    seams_.push_back({it->second.patch, patch, lo, hi, it->second.forward == (a < b)});
  }
  std::vector<Seam>& seams() { return seams_; }
  /// Per patch: whether it has an edge no other use shares.
  std::vector<char> free_edges(std::size_t n_patches) const {
    std::vector<char> free(n_patches, 0);
    for (const auto& entry : first_)
      if (entry.second.uses == 1) free[entry.second.patch] = 1;
    return free;
  }

 private:
  struct FirstUse {
    std::uint32_t patch;
    bool forward;  // runs lo -> hi
    std::uint32_t uses;
  };
  std::unordered_map<std::uint64_t, FirstUse> first_;
  std::vector<Seam> seams_;
};

// Both directions of every seam as adjacency in CSR form, sorted by (patch,
// neighbour, discovery order) with two stable counting sorts: O(S + P).
struct Adjacency {
  std::vector<std::size_t> start;  // per patch, into `to`
  std::vector<Seam> to;            // to[i].p = this patch, to[i].q = neighbour
};

Adjacency build_adjacency(const std::vector<Seam>& seams, std::size_t n_patches) {
  std::vector<Seam> both;
  both.reserve(seams.size() * 2);
  for (const auto& s : seams) {
    both.push_back(s);
    both.push_back({s.q, s.p, s.lo, s.hi, s.same});
  }
  auto counting_sort = [n_patches](const std::vector<Seam>& in, bool by_p,
                                   std::vector<std::size_t>* start_out) {
    std::vector<std::size_t> start(n_patches + 1, 0);
    for (const auto& s : in) ++start[(by_p ? s.p : s.q) + 1];
    for (std::size_t i = 0; i < n_patches; ++i) start[i + 1] += start[i];
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    std::vector<Seam> out(in.size());
    for (const auto& s : in) out[next[by_p ? s.p : s.q]++] = s;
    if (start_out) *start_out = std::move(start);
    return out;
  };
  Adjacency adj;
  adj.to = counting_sort(counting_sort(both, false, nullptr), true, &adj.start);
  return adj;
}

// Two colours per connected part of the patch graph (BFS, patches and neighbours
// in index order, so each part's root is its lowest patch, colour 0). A part is
// closed when it has triangles and none of its patches has a free edge.
detail::SeamColouring colour_patches(const Model& model, const std::vector<Seam>& seams,
                                     const std::vector<char>& free_edge,
                                     const std::vector<char>& has_triangles) {
  const std::size_t n_patches = model.patches.size();
  const Adjacency adj = build_adjacency(seams, n_patches);
  detail::SeamColouring c;
  c.colour.assign(n_patches, -1);
  c.part.assign(n_patches, 0);
  std::vector<std::uint32_t> component;
  for (std::uint32_t root = 0; root < n_patches; ++root) {
    if (c.colour[root] >= 0) continue;
    const auto part = static_cast<std::uint32_t>(c.closed.size());
    component.assign(1, root);
    c.colour[root] = 0;
    bool closed = true, any = false;
    // Invariant: component[0, head) have had every seam checked against colour.
    for (std::size_t head = 0; head < component.size(); ++head) {
      const std::uint32_t p = component[head];
      c.part[p] = part;
      closed = closed && !free_edge[p];
      any = any || has_triangles[p];
      for (std::size_t i = adj.start[p]; i < adj.start[p + 1]; ++i) {
        const Seam& s = adj.to[i];
        const signed char want = static_cast<signed char>(c.colour[p] ^ (s.same ? 1 : 0));
        if (c.colour[s.q] < 0) {
          c.colour[s.q] = want;
          component.push_back(s.q);
        } else if (c.colour[s.q] != want) {
          throw InputError(model.source.file, 0,
                           "the patches cannot be oriented consistently (a Moebius-like patch "
                           "graph): patches " +
                               std::to_string(p) + " and " + std::to_string(s.q) +
                               " across seam " + std::to_string(s.lo) + "-" +
                               std::to_string(s.hi));
        }
      }
    }
    c.closed.push_back(closed && any ? 1 : 0);
  }
  return c;
}

// Triangles per block of the area and volume sums: the blocks depend on the patch
// sizes only, never on the threads, and are added in order.
constexpr std::size_t kBlock = std::size_t{1} << 14;

// Two sides of a part whose areas differ by less than kAreaTie (core/tolerances.h)
// of their sum tie: the side of the part's lowest patch then keeps its loops' way,
// whatever the rounding.
using detail::kAreaTie;

struct Block {
  std::uint32_t patch;
  std::size_t first, last;
};

struct Box {
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
  void add(const Point3& q) {
    const double x[3] = {q.x, q.y, q.z};
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  }
  void add(const Box& b) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], b.lo[k]), hi[k] = std::max(hi[k], b.hi[k]);
  }
  Point3 centre() const {
    if (!(lo[0] <= hi[0])) return {0, 0, 0};  // empty
    return {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  }
};


}  // namespace

namespace detail {

SeamColouring colour_from_loops(const PreparedModel& prepared, const std::vector<char>& skip) {
  const Model& model = *prepared.model;
  const auto& loops = prepared.loops;
  std::size_t n_uses = 0;
  for (std::size_t p = 0; p < loops.size(); ++p)
    if (!skip[p])
      for (const auto& loop : loops[p]) n_uses += loop.size();
  SeamFinder finder(n_uses);
  for (std::uint32_t p = 0; p < loops.size(); ++p)
    if (!skip[p])
      for (const auto& loop : loops[p])
        for (std::size_t i = 0; i < loop.size(); ++i)
          finder.use(p, loop[i], loop[(i + 1) % loop.size()]);
  std::vector<char> has_triangles(model.patches.size());
  for (std::size_t p = 0; p < has_triangles.size(); ++p) has_triangles[p] = !skip[p];
  return colour_patches(model, finder.seams(), finder.free_edges(model.patches.size()), has_triangles);
}

// A seam or a free edge is a loop segment, so only edges between two curve points
// (owner -1) can be one: only those are hashed.
SeamColouring colour_from_triangles(const Model& model, const MeshResult& result) {
  std::size_t n_curve_points = 0;
  for (int o : model.owner) n_curve_points += o == -1 ? 1 : 0;
  auto on_curve = [&](std::uint32_t v) { return v < model.owner.size() && model.owner[v] == -1; };
  SeamFinder finder(n_curve_points);
  std::vector<char> has_triangles(model.patches.size(), 0);
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    const auto& tri = result.triangles[t];
    has_triangles[result.triangle_patch[t]] = 1;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      if (on_curve(a) && on_curve(b)) finder.use(result.triangle_patch[t], a, b);
    }
  }
  return colour_patches(model, finder.seams(), finder.free_edges(model.patches.size()), has_triangles);
}

namespace {

// The blocks of each patch's triangles, in patch order, each patch's from its first
// triangle: a patch's sums depend on its own triangles only.
std::vector<Block> blocks_of(const std::vector<TriangleSpan>& triangles) {
  std::vector<Block> blocks;
  for (std::uint32_t p = 0; p < triangles.size(); ++p)
    for (std::size_t first = 0; first < triangles[p].size; first += kBlock)
      blocks.push_back({p, first, std::min(triangles[p].size, first + kBlock)});
  return blocks;
}

template <class Body>
void for_blocks(const std::vector<Block>& blocks, const Body& body) {
  tbb::parallel_for(std::size_t{0}, blocks.size(), [&](std::size_t b) { body(blocks[b], b); });
}

// The corners of each triangle of block k, in order.
template <class Body>
void for_corners(const std::vector<Point3>& points, const std::vector<TriangleSpan>& triangles, const Block& k,
                 const Body& body) {
  for (std::size_t i = k.first; i < k.last; ++i) {
    const auto& t = triangles[k.patch].data[i];
    body(points[t[0]], points[t[1]], points[t[2]]);
  }
}

}  // namespace

std::vector<PatchSums> patch_areas(const std::vector<Point3>& points, const SeamColouring& colouring,
                                   const std::vector<TriangleSpan>& triangles) {
  const std::vector<Block> blocks = blocks_of(triangles);
  // Areas (translation-invariant) and the boxes of closed parts (min and max are
  // exact, so the merge order does not matter); an open part needs no volume, so
  // open models take one pass.
  std::vector<Box> box(blocks.size());
  std::vector<double> block_area2(blocks.size(), 0);
  for_blocks(blocks, [&](const Block& k, std::size_t b) {
    const bool closed = colouring.closed[colouring.part[k.patch]] != 0;
    double area2 = 0;
    for_corners(points, triangles, k, [&](const Point3& A, const Point3& B, const Point3& C) {
      const double u[3] = {B.x - A.x, B.y - A.y, B.z - A.z};
      const double w[3] = {C.x - A.x, C.y - A.y, C.z - A.z};
      const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                           u[0] * w[1] - u[1] * w[0]};
      area2 += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (closed) box[b].add(A), box[b].add(B), box[b].add(C);
    });
    block_area2[b] = area2;
  });
  // Per patch, the blocks in order.
  std::vector<PatchSums> sums(triangles.size());
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    PatchSums& s = sums[blocks[b].patch];
    s.area2 += block_area2[b];
    Box patch_box;
    for (int k = 0; k < 3; ++k) patch_box.lo[k] = s.box[k], patch_box.hi[k] = s.box[3 + k];
    patch_box.add(box[b]);
    for (int k = 0; k < 3; ++k) s.box[k] = patch_box.lo[k], s.box[3 + k] = patch_box.hi[k];
  }
  return sums;
}

std::vector<Point3> part_centres(const SeamColouring& colouring, const std::vector<PatchSums>& sums) {
  std::vector<Box> part_box(colouring.n_parts());
  for (std::size_t p = 0; p < sums.size(); ++p) {
    Box b;
    for (int k = 0; k < 3; ++k) b.lo[k] = sums[p].box[k], b.hi[k] = sums[p].box[3 + k];
    part_box[colouring.part[p]].add(b);
  }
  std::vector<Point3> centre(part_box.size());
  for (std::size_t k = 0; k < part_box.size(); ++k) centre[k] = part_box[k].centre();
  return centre;
}

void patch_volumes(const std::vector<Point3>& points, const SeamColouring& colouring,
                   const std::vector<TriangleSpan>& triangles, const std::vector<Point3>& centre,
                   std::vector<PatchSums>& sums) {
  const std::vector<Block> blocks = blocks_of(triangles);
  std::vector<double> block_volume6(blocks.size(), 0);
  // Closed parts only: volumes about the centre.
  for_blocks(blocks, [&](const Block& k, std::size_t b) {
    const std::uint32_t part = colouring.part[k.patch];
    if (!colouring.closed[part]) return;
    const Point3& r = centre[part];
    double volume6 = 0;
    for_corners(points, triangles, k, [&](const Point3& A, const Point3& B, const Point3& C) {
      const double a[3] = {A.x - r.x, A.y - r.y, A.z - r.z};
      const double u[3] = {B.x - r.x, B.y - r.y, B.z - r.z};
      const double w[3] = {C.x - r.x, C.y - r.y, C.z - r.z};
      volume6 += a[0] * (u[1] * w[2] - u[2] * w[1]) + a[1] * (u[2] * w[0] - u[0] * w[2]) +
                 a[2] * (u[0] * w[1] - u[1] * w[0]);
    });
    block_volume6[b] = volume6;
  });
  for (std::size_t b = 0; b < blocks.size(); ++b) sums[blocks[b].patch].volume6 += block_volume6[b];
}

std::vector<char> choose_flips(const std::vector<Point3>& points, const SeamColouring& colouring,
                               const std::vector<TriangleSpan>& triangles, Orientation orientation,
                               std::vector<OrientedPart>& parts) {
  std::vector<PatchSums> sums = patch_areas(points, colouring, triangles);
  patch_volumes(points, colouring, triangles, part_centres(colouring, sums), sums);
  return decide_flips(colouring, sums, orientation, parts);
}

std::vector<char> decide_flips(const SeamColouring& colouring, const std::vector<PatchSums>& patch_sums,
                               Orientation orientation, std::vector<OrientedPart>& parts) {
  const std::size_t P = patch_sums.size(), n_parts = colouring.n_parts();
  // The seam rule: per part, the colour with the smaller area is flipped (tie, up to
  // kAreaTie: colour 1, so the part's lowest patch keeps its loops' way). Sums in
  // patch order.
  parts.assign(n_parts, OrientedPart{});
  std::vector<double> colour_area(2 * n_parts, 0);
  for (std::uint32_t p = 0; p < P; ++p) {
    const std::uint32_t k = colouring.part[p];
    parts[k].patches.push_back(p);
    parts[k].area += patch_sums[p].area2 / 2;
    colour_area[2 * k + static_cast<std::size_t>(colouring.colour[p])] += patch_sums[p].area2 / 2;
  }
  std::vector<char> flip(P, 0);
  std::vector<double> volume6(n_parts, 0);
  for (std::uint32_t p = 0; p < P; ++p) {
    const std::uint32_t k = colouring.part[p];
    const double a0 = colour_area[2 * k], a1 = colour_area[2 * k + 1];
    const int flipped_colour = a1 - a0 > kAreaTie * (a0 + a1) ? 0 : 1;
    flip[p] = colouring.colour[p] == flipped_colour;
    volume6[k] += flip[p] ? -patch_sums[p].volume6 : patch_sums[p].volume6;
  }
  // The volume rule: a closed part facing the wrong way is turned whole.
  std::vector<char> turn(n_parts, 0);
  for (std::size_t k = 0; k < n_parts; ++k) {
    OrientedPart& part = parts[k];
    part.closed = colouring.closed[k] != 0;
    if (!part.closed) continue;
    part.volume_before = volume6[k] / 6;
    if (orientation == Orientation::outward && part.volume_before < 0) {
      turn[k] = 1;
      part.reason = FlipReason::outward;
    } else if (orientation == Orientation::inward && part.volume_before > 0) {
      turn[k] = 1;
      part.reason = FlipReason::inward;
    }
    part.volume_after = turn[k] ? -part.volume_before : part.volume_before;
  }
  for (std::uint32_t p = 0; p < P; ++p) {
    const std::uint32_t k = colouring.part[p];
    if (turn[k]) flip[p] = !flip[p];
    if (!flip[p]) continue;
    parts[k].flipped.push_back(p);
    if (parts[k].reason == FlipReason::none) parts[k].reason = FlipReason::seams;
  }
  return flip;
}

std::vector<std::uint32_t> orient_patches(const Model& model, MeshResult& result,
                                          Orientation orientation) {
  const SeamColouring colouring = colour_from_triangles(model, result);
  const std::size_t P = model.patches.size(), T = result.triangles.size();
  // Each patch's triangles as one span: in place when the result holds them in
  // patch order (as mesh() makes it), else gathered per patch.
  std::vector<TriangleSpan> spans(P);
  std::vector<std::vector<std::array<std::uint32_t, 3>>> gathered;
  if (std::is_sorted(result.triangle_patch.begin(), result.triangle_patch.end())) {
    for (std::size_t t = 0; t < T; ++t) {
      TriangleSpan& s = spans[result.triangle_patch[t]];
      if (s.size++ == 0) s.data = &result.triangles[t];
    }
  } else {
    gathered.resize(P);
    for (std::size_t t = 0; t < T; ++t) gathered[result.triangle_patch[t]].push_back(result.triangles[t]);
    for (std::size_t p = 0; p < P; ++p) spans[p] = {gathered[p].data(), gathered[p].size()};
  }
  std::vector<OrientedPart> parts;
  const std::vector<char> flip = choose_flips(model.points, colouring, spans, orientation, parts);
  gathered.clear();
  for (std::size_t t = 0; t < T; ++t) {
    if (flip[result.triangle_patch[t]]) std::swap(result.triangles[t][1], result.triangles[t][2]);
  }
  std::vector<std::uint32_t> flipped;
  for (std::uint32_t p = 0; p < flip.size(); ++p) {
    if (flip[p]) flipped.push_back(p);
  }
  // Patches flipped before (by mesh()) and now again are back to their loops' way.
  std::vector<std::uint32_t> before = result.flipped_patches, net;
  std::sort(before.begin(), before.end());
  std::set_symmetric_difference(before.begin(), before.end(), flipped.begin(), flipped.end(),
                                std::back_inserter(net));
  result.flipped_patches = std::move(net);
  result.parts = std::move(parts);
  return flipped;
}

}  // namespace detail
}  // namespace sdmesh
