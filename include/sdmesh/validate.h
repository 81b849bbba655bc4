#pragma once
/// An independent check of a mesh against its model.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

namespace sdmesh {

/// Findings of validate(); ok() when nothing is wrong.
struct ValidationReport {
  std::size_t n_lost_points = 0;          ///< input points in no triangle
  std::size_t n_bad_orientation = 0;      ///< triangles not strictly counter-clockwise (plane)
  std::size_t n_missing_boundary = 0;     ///< loop segments that are not a triangle edge, rightly oriented
  /// Segments of curves embedded in patches (Patch::embedded) that are not an edge
  /// with a triangle on each side. Across them no Delaunay test applies (constrained
  /// Delaunay: an edge is locally Delaunay or a constraint).
  std::size_t n_missing_constraints = 0;
  std::size_t n_nonmanifold_edges = 0;    ///< edges used more than twice, or twice the same way
  std::size_t n_open_interior_edges = 0;  ///< edges used once that are not loop segments
  /// Interior edges failing the Delaunay test: in the plane the exact incircle test;
  /// on a surface Definition 4 d) (both triangles' spheres, centred in their planes,
  /// hold the other's opposite vertex strictly inside).
  std::size_t n_delaunay_violations = 0;
  std::size_t n_degenerate = 0;           ///< triangles of zero area (surface models)
  std::size_t n_folds = 0;                ///< interior edges whose two normals differ by over 150 degrees
  /// Vertices whose triangles (of all patches together) form two or more
  /// edge-connected fans: the mesh is not a surface there.
  std::size_t n_nonmanifold_vertices = 0;
  /// Pairs of triangles that meet where they should not: beyond their shared edge
  /// or vertex, or at all when they share none (exact; degenerate triangles are
  /// left to n_degenerate). A duplicated triangle meets its original.
  std::size_t n_intersections = 0;
  /// Triangles with a corner that is an interior point of another patch
  /// (model.owner[v] >= 0 and != the triangle's patch).
  std::size_t n_foreign_triangles = 0;
  /// Patches whose Euler characteristic (patch_euler_characteristic) matches no
  /// genus: not 2 - 2g - L for an integer g >= 0 (L = its loops), or g >= 1 while
  /// the patch's edges do not bound exactly its loops.
  std::size_t n_bad_euler = 0;
  std::size_t n_patches_with_genus = 0;   ///< patches of genus >= 1 (reported, not a failure)
  /// Interior edges whose two normals differ by over 120 degrees (reported, not a
  /// failure; those over 150 are n_folds).
  std::size_t n_sharp_edges = 0;
  long euler_characteristic = 0;          ///< V - E + F over the used vertices
  std::size_t n_free_edges = 0;           ///< edges with one triangle (free boundary)
  double angle_p01_deg = 0;               ///< 1st percentile of all triangle angles
  /// Sum of triangle areas (plane), from coordinates relative to each patch's
  /// first loop point (translation-invariant).
  double area_mesh = 0;
  double area_domain = 0;                 ///< area enclosed by the loops (plane), likewise
  double min_angle_deg = 0;
  std::vector<double> patch_min_angle_deg;             ///< per patch (plane)
  std::vector<std::size_t> patch_delaunay_violations;  ///< per patch (plane)
  /// Per patch: V - E + F over its triangles, a curve the patch runs both ways
  /// (a seam within the patch) counted cut open, as the patch's loops draw it.
  std::vector<long> patch_euler_characteristic;
  /// Per patch: g with patch_euler_characteristic == 2 - 2g - (its loops), or -1
  /// when there is no such g (see n_bad_euler).
  std::vector<int> patch_genus;
  std::vector<std::string> messages;      ///< first few findings, human readable

  bool area_matches() const;
  bool ok() const {
    return n_lost_points == 0 && n_bad_orientation == 0 && n_missing_boundary == 0 && n_missing_constraints == 0 &&
           n_nonmanifold_edges == 0 && n_open_interior_edges == 0 &&
           n_delaunay_violations == 0 && n_degenerate == 0 && n_folds == 0 &&
           n_nonmanifold_vertices == 0 && n_intersections == 0 && n_foreign_triangles == 0 &&
           n_bad_euler == 0 && area_matches();
  }
};

/// Checks nothing lost, orientation, boundary segments present, edge manifoldness
/// and orientation across every edge, one fan per vertex, no two triangles meeting
/// improperly (exact, through a grid), interior points only in their own patch's
/// triangles, each patch's Euler characteristic against its loops, folds and
/// degenerate triangles, and the Delaunay property of interior edges (exact in the
/// plane, Definition 4 d) on surfaces). Works on any mesh against its model.
/// Where one projection onto an axis plane is one-to-one on the mesh (every
/// triangle turning one way in it, the free edges simple disjoint curves wound 0 or
/// 1 times: height fields, plane domains), that proves no two triangles meet and
/// no pair is tested; otherwise the pairs are (docs/algorithm3.md, "Checks").
/// O(T) expected time (for meshes of roughly even density), in parallel on the
/// caller's TBB arena (a host limits it with tbb::global_control or its own
/// task_arena); the report is the same at every thread count. Runs against
/// result.flipped_patches: those patches' triangles must run against their loops
/// (so that every seam is used once each way and closed parts face as
/// Options::orientation asked), the others with them.
ValidationReport validate(const Model& model, const MeshResult& result);

/// Options of validate(); every field documents its default.
struct ValidateOptions {
  /// Called with the share of the work done (0..1, never decreasing, by triangles
  /// checked; about a thousand calls at most, the last with 1), from whichever worker
  /// thread finished a block, one call at a time; empty = no calls. It must not throw.
  std::function<void(double)> progress;
};

/// validate() with options (progress).
ValidationReport validate(const Model& model, const MeshResult& result, const ValidateOptions& options);

/// One line naming the non-zero counts of the failed properties ("3 lost points, 1
/// folds", and "mesh area A != domain area B" when the areas differ); "unknown
/// problem" when report.ok(). What `sdmesh` prints after "validation failed: ".
std::string describe_failures(const ValidationReport& report);

/// One of the counts that decide ValidationReport::ok() (every one must be 0):
/// its key in reports (`sdmesh check --report`'s "validation" object, Python's
/// check() dict), what describe_failures() calls it, and its value.
struct ValidationCount {
  const char* key;
  const char* text;
  std::size_t count;
};

/// The counts of `report` that decide ok(), in the order `sdmesh check` prints
/// them (the area match, the other condition, is area_matches()).
std::vector<ValidationCount> validation_counts(const ValidationReport& report);

/// The patches whose triangles mostly run their own loop segments against the
/// loops' direction, ascending: what MeshResult::flipped_patches should be for a
/// mesh read from a file (sdmesh check), whatever Options::orientation made it. A
/// patch that runs each of its loop segments both ways (a closed surface of one
/// patch whose loops are only its seams, as a Gmsh sphere or torus) shows no side
/// of its loops: it is never listed, and validate() passes it either way. O(T log T).
std::vector<std::uint32_t> infer_flipped_patches(const Model& model, const MeshResult& result);

}  // namespace sdmesh
