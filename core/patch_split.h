#pragma once
/// One big patch in parallel (issue 16, item 4): a patch is cut along the triangles
/// that cross a plane through its median point (a line in the plane), a corridor
/// found by walking from one loop segment the plane crosses to the other (each step
/// the triangle Algorithm 2 or 3 builds on the current edge with every point
/// available and the loops as the front); the two pieces on either side are patches
/// of their own whose boundaries are edges of that corridor, meshed on tasks of
/// their own (parallel/mesh_patch.cpp). The walk runs on a band of the points near
/// the cut, widened until none of its ball queries reaches past the band, so it
/// costs O(band), not O(n), and gives what it would on the whole patch.
///
/// In the plane the corridor's triangles have circles empty of every visible point,
/// so with Algorithm 2 on each piece every edge is locally Delaunay (Lee-Lin): the
/// whole is the constrained Delaunay triangulation, in general position exactly
/// the whole front's triangles. On a surface the corridor's edges are loop segments
/// of the pieces, so Definition 4 d) across them is not built in: the repair pass
/// mends it and the caller checks it, meshing the patch whole where that fails.
/// The cut depends on the points only, never on the thread count, so the output is
/// the same at any number of threads; where co-circular points make several
/// triangulations Delaunay, the cut may pick another of them than the whole front.
#include <array>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/plane_mesher.h"
#include "core/surface_mesher.h"
#include "core/vec3.h"

namespace sdmesh::detail {

template <class Point>
struct PatchSplit {
  std::vector<std::array<std::uint32_t, 3>> corridor;  ///< counter-clockwise, problem indices
  std::array<PatchProblem<Point>, 2> pieces;           ///< the domain on each side
  std::array<std::vector<std::uint32_t>, 2> global;    ///< per piece: its index -> problem index
};
using PlaneSplit = PatchSplit<Vec2>;
using SurfaceSplit = PatchSplit<Vec3>;

/// The side of a cut per problem point: 0 where its coordinate along the cut's
/// axis (values[v]) is below c, else 1.
struct CutSide {
  const std::vector<double>* values;
  double c;
  int operator()(std::uint32_t v) const { return (*values)[v] < c ? 0 : 1; }
};

/// The two pieces of a patch on either side of a corridor (out.corridor, found by a
/// walk from loop segment `from` to loop segment `to`; side(v) 0 or 1 per problem
/// point): each bounded by its side's loop segments and the corridor's boundary run
/// the other way. False where a side's segments do not chain into simple loops (the
/// corridor touches a loop or itself) or a point would be left out. O(n).
template <class Point>
bool cut_along_corridor(const PatchProblem<Point>& problem, const CutSide& side,
                        const std::array<std::uint32_t, 2>& from, const std::array<std::uint32_t, 2>& to,
                        PatchSplit<Point>& out);

/// The loop segments that the cut `side` crosses, when exactly one loop is crossed,
/// exactly twice (else empty).
template <class Point>
std::vector<std::array<std::uint32_t, 2>> cut_crossings(const PatchProblem<Point>& problem, const CutSide& side);

/// The k-th smallest of values (kth_smallest(k), k < values.size(), finite
/// values): the value std::nth_element would put at position k, in O(n) without
/// copying them all (the cut's median point, of up to millions of coordinates).
/// The values are counted once for every rank asked (kept by reference).
class Ranks {
 public:
  explicit Ranks(const std::vector<double>& values);
  double kth_smallest(std::size_t k) const;

 private:
  static constexpr std::size_t kBuckets = 4096;
  std::size_t bucket(double value) const;
  const std::vector<double>* values_;
  std::vector<std::size_t> count_;  // per bucket, its values
  double lo_ = 0, scale_ = 0;
  bool spread_ = false;  // false: one bucket holds every value
};

/// Cuts the domain (no constraints; they are not split) at a line across its longer
/// side through the median point (else the 40, 60, 30 or 70 percent point) that
/// meets the outer loop twice and no hole, where the corridor's sides are simple
/// loops. False (out unspecified) where no such cut is found. O(n log n), serial.
/// Throws FrontError as mesh_plane() does.
bool split_plane(const PlaneProblem& problem, PlaneSplit& out);

/// The same cut of a surface patch (a plane across its longest box side), the
/// corridor walked by Algorithm 3 (walk_surface_triangles()). The pieces are surface
/// patches; the corridor's boundary edges are their loop segments, so Definition 4
/// d) across them is not built in: the caller mends it (repair_by_flips()) and
/// checks it. Throws nothing the walk does not.
bool split_surface(const SurfaceProblem& problem, SurfaceSplit& out);

/// Triangles first .. last - 1 renumbered in place through g (index -> g[index]).
inline void renumber(std::array<std::uint32_t, 3>* first, std::array<std::uint32_t, 3>* last,
                     const std::vector<std::uint32_t>& g) {
  for (; first != last; ++first) *first = {g[(*first)[0]], g[(*first)[1]], g[(*first)[2]]};
}
inline void renumber(std::vector<std::array<std::uint32_t, 3>>& triangles, const std::vector<std::uint32_t>& g) {
  renumber(triangles.data(), triangles.data() + triangles.size(), g);
}

/// One level of a cut joined (the meshers join a whole tree of cuts at once, in
/// parallel/mesh_patch.cpp): the corridor and the pieces' triangles (pieces[k] in
/// piece k's indices) as one list in problem indices, the corridor first, then
/// piece 0's, then piece 1's.
template <class Point>
std::vector<std::array<std::uint32_t, 3>> join_pieces(const PatchSplit<Point>& split,
                                                      std::array<std::vector<std::array<std::uint32_t, 3>>, 2> pieces) {
  std::vector<std::array<std::uint32_t, 3>> out = split.corridor;
  for (int k = 0; k < 2; ++k) {
    renumber(pieces[k], split.global[k]);
    out.insert(out.end(), pieces[k].begin(), pieces[k].end());
  }
  return out;
}

/// Where a face is in triangles kept as several lists: list `list`, index `index`.
struct FaceAt {
  std::uint32_t list, index;
};

/// The repair pass of a cut surface patch over its triangles kept as several lists
/// (problem indices; their concatenation, in the order given, is the joined
/// patch), with the corridor's triangles (`corridor`, read before any change, so
/// it may be one of the lists): the faces within two rings of the corridor's
/// points are mended by flips (loop segments never flipped; flips counts them) in
/// place, and Definition 4 d) checked there. False where d) still fails (the
/// caller then meshes the patch whole). The whole is sound by construction: each
/// piece is, and its loops meet the corridor edge for edge. near (may be null)
/// gets the faces the pass may have changed, in list order. O(n + F), no copy of
/// the lists: three read-only passes over them and the near faces' copy.
bool repair_joined(const SurfaceProblem& problem, const std::vector<std::array<std::uint32_t, 3>>& corridor,
                   const std::vector<std::vector<std::array<std::uint32_t, 3>>*>& lists, std::size_t& flips,
                   std::vector<FaceAt>* near = nullptr);

/// join_pieces() for a surface patch into out, then repair_joined() on it (one
/// level of a cut). pieces is taken (and renumbered) as it is joined.
bool join_surface_pieces(const SurfaceProblem& problem, const SurfaceSplit& split,
                         std::array<std::vector<std::array<std::uint32_t, 3>>, 2> pieces,
                         std::vector<std::array<std::uint32_t, 3>>& out, std::size_t& flips);

}  // namespace sdmesh::detail
