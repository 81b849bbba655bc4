// Exact triangle-triangle tests behind a hashed uniform grid (check/self_intersection.h).
//
// Two closed triangles in space meet exactly when an edge of one meets the other
// (the ends of the segment they share on their planes' line lie on edges; in a
// common plane an overlap shows as a crossing of edges or a vertex inside). A
// segment meets a triangle when its ends are not strictly on one side of the
// triangle's plane and the line through it passes the triangle (three orient3d
// signs not of both strict signs), or, when segment and triangle are coplanar, in
// a projection to the plane of two coordinates in which the triangle keeps its
// area. Every decision is an exact orient3d or orient2d sign.
#include "check/self_intersection.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <memory>

#include "check/blocks.h"
#include "core/predicates.h"

namespace sdmesh::detail {
namespace {


/// p without coordinate `axis`, in cyclic order (so a projection keeps or flips
/// every orientation alike).
Vec2 project(const Vec3& p, int axis) {
  switch (axis) {
    case 0: return {p.y, p.z};
    case 1: return {p.z, p.x};
    default: return {p.x, p.y};
  }
}

/// An axis whose projection keeps a, b, c non-collinear (the normal's largest
/// component first), or -1 when they are collinear.
int projection_axis(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double m[3] = {std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)};
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&m](int i, int j) { return m[i] > m[j]; });
  for (int k : order)
    if (orient2d_inline(project(a, k), project(b, k), project(c, k)) != 0) return k;
  return -1;
}

/// p lies in the closed triangle a, b, c of orientation turn (+1 or -1).
bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c, int turn) {
  return orient2d_inline(a, b, p) * turn >= 0 && orient2d_inline(b, c, p) * turn >= 0 && orient2d_inline(c, a, p) * turn >= 0;
}

/// The closed segment pq meets the closed, non-degenerate triangle abc, all in one plane.
bool segment_meets_triangle_2d(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b, const Vec2& c) {
  const int turn = orient2d_inline(a, b, c);
  return in_triangle(p, a, b, c, turn) || in_triangle(q, a, b, c, turn) || segments_meet(p, q, a, b) ||
         segments_meet(p, q, b, c) || segments_meet(p, q, c, a);
}

/// The closed segment pq meets the closed, non-degenerate triangle abc.
bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c,
                            bool planar) {
  if (!planar) {
    const int sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
    if (sp * sq > 0) return false;
    if (sp != 0 || sq != 0) {
      // The segment crosses (or ends on) the plane in one point: inside the
      // triangle when the line through p, q passes no edge on the outside.
      const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
      return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
    }
  }
  const int k = planar ? 2 : projection_axis(a, b, c);
  return segment_meets_triangle_2d(project(p, k), project(q, k), project(a, k), project(b, k), project(c, k));
}

/// Whether d, e and f lie strictly on one side of the plane through a, b, c.
bool strictly_one_side(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e,
                       const Vec3& f) {
  const int s1 = orient3d(a, b, c, d);
  if (s1 == 0) return false;
  return orient3d(a, b, c, e) == s1 && orient3d(a, b, c, f) == s1;
}

float round_down(double v) {
  if (v > FLT_MAX) return FLT_MAX;
  if (v < -FLT_MAX) return -HUGE_VALF;
  const float f = static_cast<float>(v);
  return f > v ? std::nextafter(f, -HUGE_VALF) : f;
}
float round_up(double v) {
  if (v > FLT_MAX) return HUGE_VALF;
  if (v < -FLT_MAX) return -FLT_MAX;
  const float f = static_cast<float>(v);
  return f < v ? std::nextafter(f, HUGE_VALF) : f;
}

// Triangles per block of the parallel passes, entries per block of the sort and scan.
constexpr std::size_t kTriangleBlock = 1 << 14;
constexpr std::size_t kEntryBlock = 1 << 16;
constexpr int kRadixBits = 11;
constexpr double kScanFactor = 2;

}  // namespace

bool segments_meet(const Vec2& p, const Vec2& q, const Vec2& u, const Vec2& v) {
  // u lies in the box of p, q; for u collinear with p, q: u on the closed segment.
  const auto within = [](const Vec2& p, const Vec2& q, const Vec2& u) {
    return std::min(p.x, q.x) <= u.x && u.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= u.y &&
           u.y <= std::max(p.y, q.y);
  };
  const int d1 = orient2d_inline(p, q, u), d2 = orient2d_inline(p, q, v);
  const int d3 = orient2d_inline(u, v, p), d4 = orient2d_inline(u, v, q);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(p, q, u)) || (d2 == 0 && within(p, q, v)) || (d3 == 0 && within(u, v, p)) ||
         (d4 == 0 && within(u, v, q));
}


bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return projection_axis(a, b, c) < 0;
}

bool triangles_meet_improperly(const Vec3* P, const std::array<std::uint32_t, 3>& s,
                               const std::array<std::uint32_t, 3>& t, bool planar) {
  // Which corners the two share: in_t[i] says whether s[i] is a corner of t, in_s[j] the converse.
  bool in_t[3] = {false, false, false}, in_s[3] = {false, false, false};
  int n_shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s[i] == t[j]) {
        in_t[i] = in_s[j] = true;
        ++n_shared;
      }
  if (n_shared >= 3) return true;  // the same triangle twice
  if (n_shared == 2) {
    // They share edge uv: only two coplanar triangles on the same side of it overlap.
    int is = 0, it = 0;
    while (in_t[is]) ++is;
    while (in_s[it]) ++it;
    const Vec3 &u = P[s[(is + 1) % 3]], &v = P[s[(is + 2) % 3]], &c = P[s[is]], &d = P[t[it]];
    if (!planar && orient3d(u, v, c, d) != 0) return false;
    const int k = planar ? 2 : projection_axis(u, v, c);
    const Vec2 pu = project(u, k), pv = project(v, k);
    return orient2d_inline(pu, pv, project(c, k)) * orient2d_inline(pu, pv, project(d, k)) > 0;
  }
  if (n_shared == 1) {
    // They share a: they meet elsewhere exactly when the edge of one opposite a
    // meets the other (the piece of the planes' line both hold starts at a).
    int is = 0, it = 0;
    while (!in_t[is]) ++is;
    while (!in_s[it]) ++it;
    const Vec3 &b = P[s[(is + 1) % 3]], &c = P[s[(is + 2) % 3]];
    const Vec3 &d = P[t[(it + 1) % 3]], &e = P[t[(it + 2) % 3]];
    // d and e strictly on one side of s's plane: t meets that plane in a alone, so
    // neither test below can find anything (the usual case on a smooth surface).
    if (!planar) {
      const int sd = orient3d(P[s[0]], P[s[1]], P[s[2]], d);
      if (sd != 0 && orient3d(P[s[0]], P[s[1]], P[s[2]], e) == sd) return false;
    }
    return segment_meets_triangle(d, e, P[s[0]], P[s[1]], P[s[2]], planar) ||
           segment_meets_triangle(b, c, P[t[0]], P[t[1]], P[t[2]], planar);
  }
  const Vec3 &a = P[s[0]], &b = P[s[1]], &c = P[s[2]];
  const Vec3 &d = P[t[0]], &e = P[t[1]], &f = P[t[2]];
  if (!planar && (strictly_one_side(a, b, c, d, e, f) || strictly_one_side(d, e, f, a, b, c))) return false;
  return segment_meets_triangle(d, e, a, b, c, planar) || segment_meets_triangle(e, f, a, b, c, planar) ||
         segment_meets_triangle(f, d, a, b, c, planar) || segment_meets_triangle(a, b, d, e, f, planar) ||
         segment_meets_triangle(b, c, d, e, f, planar) || segment_meets_triangle(c, a, d, e, f, planar);
}

void RankedPairs::add(const PairRank& rank, std::uint32_t s, std::uint32_t t) {
  ++n_pairs_;
  if (first_.size() >= limit_ && !(rank < first_.back().first)) return;
  const std::pair<PairRank, std::array<std::uint32_t, 2>> item{rank, {std::min(s, t), std::max(s, t)}};
  first_.insert(std::upper_bound(first_.begin(), first_.end(), item,
                                 [](const auto& x, const auto& y) { return x.first < y.first; }),
                item);
  if (first_.size() > limit_) first_.pop_back();
}

void RankedPairs::merge(const RankedPairs& other) {
  const std::size_t n = n_pairs_ + other.n_pairs_;
  for (const auto& [rank, pair] : other.first_) add(rank, pair[0], pair[1]);
  n_pairs_ = n;
}

SelfIntersections RankedPairs::result() const {
  SelfIntersections out;
  out.n_pairs = n_pairs_;
  for (const auto& item : first_) out.examples.push_back(item.second);
  std::sort(out.examples.begin(), out.examples.end());
  return out;
}

namespace {

/// A triangle's bounding box.
struct Box {
  double lo[3], hi[3];
};

Box box_of(const Vec3& a, const Vec3& b, const Vec3& c) {
  Box x;
  const double ca[3] = {a.x, a.y, a.z}, cb[3] = {b.x, b.y, b.z}, cc[3] = {c.x, c.y, c.z};
  for (int k = 0; k < 3; ++k) {
    x.lo[k] = std::min({ca[k], cb[k], cc[k]});
    x.hi[k] = std::max({ca[k], cb[k], cc[k]});
  }
  return x;
}

/// What the pair scan reads of a triangle, at random: its box in floats, rounded
/// outwards (a filter only: boxes that do not overlap hold triangles that do not
/// meet, and the exact test decides every pair that passes), its corners, and the
/// scan cell of its box's low corner.
struct ScanBox {
  float lo[3], hi[3];
  std::uint32_t corner[3];
  std::uint32_t low_cell;
};

/// One triangle in one scan cell.
struct CellEntry {
  std::uint32_t cell;
  std::uint32_t tri;
};

/// A uniform grid from glo: cells `size` wide, n per axis.
struct Cells {
  double glo[3] = {0, 0, 0};
  double size = 1;
  std::uint32_t n[3] = {1, 1, 1};

  void fit(const double* hi) {
    for (int k = 0; k < 3; ++k)
      n[k] = static_cast<std::uint32_t>(std::min(std::floor((hi[k] - glo[k]) / size) + 1.0, 0x1p21 - 1));
  }
  std::uint32_t index(double v, int k) const {
    const double i = std::floor((v - glo[k]) / size);
    return static_cast<std::uint32_t>(std::min<double>(std::max(i, 0.0), n[k] - 1.0));
  }
  /// Cells a box covers.
  std::size_t count(const Box& x) const {
    std::size_t c = 1;
    for (int k = 0; k < 3; ++k) c *= index(x.hi[k], k) - index(x.lo[k], k) + 1;
    return c;
  }
};

bool share_a_corner(const std::uint32_t* s, const std::uint32_t* t) {
  for (int i = 0; i < 3; ++i)
    if (s[i] == t[0] || s[i] == t[1] || s[i] == t[2]) return true;
  return false;
}

int bit_width(std::uint64_t n) {
  int b = 0;
  while (n >> b) ++b;
  return b;
}

}  // namespace

struct TriangleGrid::Impl {
  const Vec3* P;
  const std::vector<std::array<std::uint32_t, 3>>& tris;
  // The grid that ranks the pairs (what one thread scanning hashed buckets of
  // these cells would meet first): cells about 1.5 mean box extents wide.
  Cells rank_cells;
  int bits = 1;  // of the hashed buckets
  // The grid the scan runs on: kScanFactor times coarser (fewer entries, more
  // pairs a cell; only the pairs sharing no corner are tested exactly), coarser
  // still until a cell's key fits 32 bits.
  Cells scan_cells;
  int shift_i = 0, shift_j = 0;  // scan key: i << shift_i | j << shift_j | k
  std::uint32_t mask_i = 0, mask_j = 0, mask_k = 0;
  std::vector<ScanBox> scan_box;
  std::vector<CellEntry> entries;  // by cell, then triangle

  Impl(const Vec3* points, const std::vector<std::array<std::uint32_t, 3>>& triangles)
      : P(points), tris(triangles) {}

  Box box(std::uint32_t t) const { return box_of(P[tris[t][0]], P[tris[t][1]], P[tris[t][2]]); }
  std::uint32_t key(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return (i << shift_i) | (j << shift_j) | k;
  }
  /// The scan key whose fields are the larger of a's and b's, field by field.
  std::uint32_t max_fields(std::uint32_t a, std::uint32_t b) const {
    return std::max(a & mask_i, b & mask_i) | std::max(a & mask_j, b & mask_j) | std::max(a & mask_k, b & mask_k);
  }
  template <class Visit>
  void for_each_cell(const Box& x, Visit&& visit) const {
    const Cells& c = scan_cells;
    const std::uint32_t i0 = c.index(x.lo[0], 0), i1 = c.index(x.hi[0], 0);
    const std::uint32_t j0 = c.index(x.lo[1], 1), j1 = c.index(x.hi[1], 1);
    const std::uint32_t k0 = c.index(x.lo[2], 2), k1 = c.index(x.hi[2], 2);
    for (std::uint32_t i = i0; i <= i1; ++i)
      for (std::uint32_t j = j0; j <= j1; ++j)
        for (std::uint32_t k = k0; k <= k1; ++k) visit(key(i, j, k));
  }

  void build(const char* degenerate, WorkTicker* ticker);
  void sort_entries();
};

void TriangleGrid::Impl::build(const char* degenerate, WorkTicker* ticker) {
  const std::size_t n_tris = tris.size();
  // The live triangles, the bounding box of all and the mean extent: in triangle
  // order, one thread (the sum decides the rank cells). Boxes are made again from
  // the corners where they are needed (cheaper on a large mesh than the memory to
  // keep them).
  std::vector<std::uint32_t> live;
  live.reserve(n_tris);
  double ghi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double* glo = rank_cells.glo;
  for (int k = 0; k < 3; ++k) glo[k] = HUGE_VAL;
  double extent_sum = 0;
  for (std::uint32_t t = 0; t < n_tris; ++t) {
    if (degenerate[t]) continue;
    const Box x = box(t);
    double extent = 0;
    for (int k = 0; k < 3; ++k) {
      glo[k] = std::min(glo[k], x.lo[k]);
      ghi[k] = std::max(ghi[k], x.hi[k]);
      extent = std::max(extent, x.hi[k] - x.lo[k]);
    }
    extent_sum += extent;
    live.push_back(t);
  }
  if (ticker) ticker->add(n_tris);
  if (live.size() < 2) return;

  // Cells per triangle, summed per block of live triangles, each sum stopped just
  // past `bound` (no overflow); the total, likewise.
  std::vector<std::size_t> block_entries(n_blocks(live.size(), kTriangleBlock), 0);
  const auto count_entries = [&](const Cells& cells, std::size_t bound) {
    for_blocks(live.size(), kTriangleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
      std::size_t sum = 0;
      for (std::size_t l = begin; l < end && sum <= bound; ++l) sum += std::min(cells.count(box(live[l])), bound + 1);
      block_entries[blk] = std::min(sum, bound + 1);
    });
    std::size_t total = 0;
    for (std::size_t sum : block_entries) total = std::min(total + sum, bound + 1);
    return total;
  };

  // Rank cells about 1.5 mean box extents wide, at most 2^20 per axis (21-bit
  // keys), and coarser while the triangles would need more than 8 cell entries
  // each on average (which bounds memory by O(T) on graded meshes).
  const double span = std::max({ghi[0] - glo[0], ghi[1] - glo[1], ghi[2] - glo[2]});
  rank_cells.size = std::max(1.5 * extent_sum / static_cast<double>(live.size()), span * 0x1p-20);
  if (!(rank_cells.size > 0)) rank_cells.size = 1;
  const std::size_t max_entries = 8 * live.size();
  std::size_t n_rank_entries = 0;
  for (;;) {
    rank_cells.fit(ghi);
    n_rank_entries = count_entries(rank_cells, max_entries);
    if (n_rank_entries <= max_entries) break;
    rank_cells.size *= 2;
  }
  while ((std::size_t{1} << bits) < n_rank_entries) ++bits;

  // The scan cells.
  std::copy(glo, glo + 3, scan_cells.glo);
  scan_cells.size = rank_cells.size * kScanFactor;
  int bits_i = 0, bits_j = 0, bits_k = 0;
  for (;;) {
    scan_cells.fit(ghi);
    bits_i = bit_width(scan_cells.n[0] - 1);
    bits_j = bit_width(scan_cells.n[1] - 1);
    bits_k = bit_width(scan_cells.n[2] - 1);
    if (bits_i + bits_j + bits_k <= 32) break;
    scan_cells.size *= 2;
  }
  shift_j = bits_k;
  shift_i = bits_k + bits_j;
  mask_k = static_cast<std::uint32_t>((std::uint64_t{1} << shift_j) - 1);
  mask_j = static_cast<std::uint32_t>((std::uint64_t{1} << shift_i) - 1) & ~mask_k;
  mask_i = ~(mask_j | mask_k);
  const std::size_t n_entries = count_entries(scan_cells, max_entries);

  // The entries in (triangle, cell) order, each block of triangles from its offset.
  std::vector<std::size_t> offset(block_entries.size() + 1, 0);
  for (std::size_t b = 0; b < block_entries.size(); ++b) offset[b + 1] = offset[b] + block_entries[b];
  entries.resize(n_entries);
  scan_box.resize(n_tris);
  for_blocks(live.size(), kTriangleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    std::size_t at = offset[blk];
    for (std::size_t l = begin; l < end; ++l) {
      const std::uint32_t t = live[l];
      const Box x = box(t);
      for_each_cell(x, [&](std::uint32_t k) { entries[at++] = {k, t}; });
      ScanBox& f = scan_box[t];
      for (int k = 0; k < 3; ++k) {
        f.lo[k] = round_down(x.lo[k]);
        f.hi[k] = round_up(x.hi[k]);
        f.corner[k] = tris[t][k];
      }
      f.low_cell = key(scan_cells.index(x.lo[0], 0), scan_cells.index(x.lo[1], 1), scan_cells.index(x.lo[2], 2));
    }
    if (ticker) ticker->add(end - begin);
  });
  sort_entries();
}

// Stable LSD radix sort of the entries by cell, kRadixBits a pass, in parallel:
// per block a count of each digit, the places digit by digit and block by block,
// then each block scatters its entries in order.
void TriangleGrid::Impl::sort_entries() {
  const int key_bits = shift_i + bit_width(scan_cells.n[0] - 1);
  const std::size_t n = entries.size();
  const std::size_t n_digit = std::size_t{1} << kRadixBits;
  const std::size_t nb = n_blocks(n, kEntryBlock);
  std::vector<CellEntry> other(n);
  std::vector<std::size_t> place(nb * n_digit);
  for (int shift = 0; shift < key_bits; shift += kRadixBits) {
    std::fill(place.begin(), place.end(), 0);
    const auto digit = [shift, n_digit](const CellEntry& e) { return (e.cell >> shift) & (n_digit - 1); };
    for_blocks(n, kEntryBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
      std::size_t* count = place.data() + blk * n_digit;
      for (std::size_t i = begin; i < end; ++i) ++count[digit(entries[i])];
    });
    std::size_t at = 0;
    for (std::size_t d = 0; d < n_digit; ++d)
      for (std::size_t blk = 0; blk < nb; ++blk) {
        const std::size_t c = place[blk * n_digit + d];
        place[blk * n_digit + d] = at;
        at += c;
      }
    for_blocks(n, kEntryBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
      std::size_t* next = place.data() + blk * n_digit;
      for (std::size_t i = begin; i < end; ++i) other[next[digit(entries[i])]++] = entries[i];
    });
    entries.swap(other);
  }
}

TriangleGrid::TriangleGrid(const Vec3* points, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                           const char* degenerate, WorkTicker* ticker)
    : impl_(new Impl(points, triangles)) {
  impl_->build(degenerate, ticker);
}

TriangleGrid::~TriangleGrid() { delete impl_; }

PairRank TriangleGrid::rank(std::uint32_t s, std::uint32_t t) const {
  const Impl& g = *impl_;
  const Box bs = box_of(g.P[g.tris[s][0]], g.P[g.tris[s][1]], g.P[g.tris[s][2]]);
  const Box bt = box_of(g.P[g.tris[t][0]], g.P[g.tris[t][1]], g.P[g.tris[t][2]]);
  std::uint64_t key = 0;
  for (int k = 0; k < 3; ++k) key = (key << 21) | g.rank_cells.index(std::max(bs.lo[k], bt.lo[k]), k);
  const auto bucket = (key * 0x9e3779b97f4a7c15ULL) >> (64 - g.bits);
  return {bucket, std::min(s, t), key, std::max(s, t)};
}

void TriangleGrid::find_disjoint_pairs(bool planar, RankedPairs& out, WorkTicker* ticker) const {
  const Impl& g = *impl_;
  const std::vector<CellEntry>& e = g.entries;
  const std::size_t n = e.size();
  // Block k takes the cells whose first entry lies in it. Each overlapping pair is
  // tested once: in the cell holding the low corner of the overlap of the two
  // boxes (a cell both cover), whose key is the larger of the boxes' low cells,
  // field by field (a coordinate's cell index never decreases with it).
  std::vector<RankedPairs> found(n_blocks(n, kEntryBlock), RankedPairs(out.limit()));
  const double units = n > 0 ? static_cast<double>(g.tris.size()) / static_cast<double>(n) : 0;
  for_blocks(n, kEntryBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    RankedPairs& f = found[blk];
    std::size_t a = begin;
    while (a < end && a > 0 && e[a].cell == e[a - 1].cell) ++a;  // a cell begun in the block before
    while (a < end) {
      std::size_t b = a + 1;
      while (b < n && e[b].cell == e[a].cell) ++b;
      for (std::size_t x = a; x < b; ++x) {
        const ScanBox& bx = g.scan_box[e[x].tri];
        for (std::size_t y = x + 1; y < b; ++y) {
          const ScanBox& by = g.scan_box[e[y].tri];
          bool overlap = true;
          for (int k = 0; k < 3 && overlap; ++k) overlap = bx.lo[k] <= by.hi[k] && by.lo[k] <= bx.hi[k];
          if (!overlap || g.max_fields(bx.low_cell, by.low_cell) != e[a].cell) continue;
          if (share_a_corner(bx.corner, by.corner)) continue;  // find_adjacent_pairs()
          if (!triangles_meet_improperly(g.P, g.tris[e[x].tri], g.tris[e[y].tri], planar)) continue;
          f.add(rank(e[x].tri, e[y].tri), e[x].tri, e[y].tri);
        }
      }
      a = b;
    }
    if (ticker) ticker->add(static_cast<std::size_t>(units * static_cast<double>(end - begin)));
  });
  for (const RankedPairs& f : found) out.merge(f);
}

void find_adjacent_pairs(std::uint32_t v, const std::uint32_t* around, std::size_t n, const Vec3* P,
                         const std::vector<std::array<std::uint32_t, 3>>& tris, const char* degenerate,
                         bool planar, const TriangleGrid& grid, RankedPairs& out) {
  for (std::size_t i = 0; i < n; ++i) {
    // A live triangle has three distinct corners: it is listed once.
    const std::uint32_t s = around[i];
    if (degenerate[s]) continue;
    for (std::size_t j = i + 1; j < n; ++j) {
      const std::uint32_t t = around[j];
      if (degenerate[t]) continue;
      // v must be the least corner the two share.
      bool lower = false;
      for (std::uint32_t c : tris[s])
        if (c < v && (c == tris[t][0] || c == tris[t][1] || c == tris[t][2])) lower = true;
      if (lower || !triangles_meet_improperly(P, tris[s], tris[t], planar)) continue;
      out.add(grid.rank(s, t), s, t);
    }
  }
}

void find_all_adjacent_pairs(const std::uint32_t* first, const std::uint32_t* around, std::size_t n_points,
                             const Vec3* P, const std::vector<std::array<std::uint32_t, 3>>& tris,
                             const char* degenerate, bool planar, const TriangleGrid& grid, RankedPairs& out) {
  std::vector<RankedPairs> found(n_blocks(n_points, kTriangleBlock), RankedPairs(out.limit()));
  for_blocks(n_points, kTriangleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
      find_adjacent_pairs(static_cast<std::uint32_t>(v), around + first[v], first[v + 1] - first[v], P, tris,
                          degenerate, planar, grid, found[blk]);
  });
  for (const RankedPairs& f : found) out.merge(f);
}

SelfIntersections find_self_intersections(const std::vector<Vec3>& P,
                                          const std::vector<std::array<std::uint32_t, 3>>& tris, bool planar,
                                          std::size_t max_examples) {
  const std::size_t n_tris = tris.size();
  std::vector<char> degenerate(n_tris, 0);
  for_blocks(n_tris, kTriangleBlock, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t)
      degenerate[t] = is_degenerate_triangle(P[tris[t][0]], P[tris[t][1]], P[tris[t][2]]) ? 1 : 0;
  });
  const TriangleGrid grid(P.data(), tris, degenerate.data());
  // The triangles around each vertex.
  std::vector<std::uint32_t> first(P.size() + 1, 0), around(3 * n_tris);
  for (const auto& t : tris)
    for (std::uint32_t v : t) ++first[v + 1];
  for (std::size_t v = 1; v < first.size(); ++v) first[v] += first[v - 1];
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::uint32_t t = 0; t < n_tris; ++t)
      for (std::uint32_t v : tris[t]) around[fill[v]++] = t;
  }
  RankedPairs out(max_examples);
  find_all_adjacent_pairs(first.data(), around.data(), P.size(), P.data(), tris, degenerate.data(), planar, grid, out);
  grid.find_disjoint_pairs(planar, out);
  return out.result();
}

}  // namespace sdmesh::detail
