#pragma once
/// The multipatch model: points, boundary curves shared between patches, and
/// patches bounded by loops of those curves (see docs/formats.md, MPC 1).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sdmesh {

/// A point in 3D; plane domains have z == 0.
struct Point3 {
  double x = 0, y = 0, z = 0;
};

/// A polyline through point indices, from points.front() to points.back();
/// closed when front() == back().
struct Curve {
  std::vector<std::uint32_t> points;
};

/// A curve used by a loop, as written (reversed == false) or backwards.
struct CurveRef {
  std::uint32_t curve = 0;  ///< 0-based curve index
  bool reversed = false;
};

/// A closed loop made of curves chained end to start.
struct Loop {
  std::vector<CurveRef> curves;
};

/// A patch: the region left of its loops (outer counter-clockwise, holes clockwise,
/// seen from the side its normal points to).
struct Patch {
  int tag = 0;  ///< user tag, carried to the output
  std::vector<Loop> loops;
  /// Curves embedded in the patch (0-based curve indices): constraints inside it,
  /// open or closed, crossing nothing, that its mesh must contain as edges (cracks,
  /// interfaces, load lines); not holes. Their points are curve points (owner -1)
  /// of this patch. A curve is embedded in one patch at most and bounds none.
  /// Plane patches only for now (a surface patch with one is an InputError).
  std::vector<std::uint32_t> embedded;
};

/// Where each record came from, for error messages (all lines 1-based, 0 = unknown).
struct SourceMap {
  std::string file;
  std::vector<long> point_line;  ///< per point
  std::vector<long> curve_line;  ///< per curve
  std::vector<long> patch_line;  ///< per patch
};

/// A multipatch surface as given: every point becomes output vertex i.
struct Model {
  std::vector<Point3> points;
  /// Per point: the 0-based patch whose interior holds it, or -1 for a curve point.
  std::vector<int> owner;
  std::vector<Curve> curves;
  std::vector<Patch> patches;
  SourceMap source;

  std::size_t n_points() const { return points.size(); }
};

/// The loops of patch p as cyclic point sequences (closing point not repeated),
/// each oriented as the patch uses it. Precondition: check_model() passed.
std::vector<std::vector<std::uint32_t>> patch_loops(const Model& model, std::size_t p);

/// The segments of the curves embedded in patch p (Patch::embedded), as point
/// pairs in curve order. Precondition: check_model() passed.
std::vector<std::array<std::uint32_t, 2>> embedded_segments(const Model& model, std::size_t p);

/// The interior points (owner == p) of every patch, in input order.
std::vector<std::vector<std::uint32_t>> interior_points(const Model& model);

/// Checks the rules of MPC 1 (every coordinate finite and at most 1e75 in
/// magnitude, indices in range, curves with >= 2
/// points, loops that chain and close, curve use <= 2 and consistent, owners
/// valid, every curve point owned by -1 and every -1 point on a curve).
/// Throws InputError naming the file and line of the offending record.
void check_model(const Model& model);

/// True when every point has z == 0 exactly.
bool is_plane(const Model& model);

}  // namespace sdmesh
