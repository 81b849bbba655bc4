#pragma once
/// An independent check of a mesh against its model.
#include <cstddef>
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
  std::size_t n_nonmanifold_edges = 0;    ///< edges used more than twice, or twice the same way
  std::size_t n_open_interior_edges = 0;  ///< edges used once that are not loop segments
  /// Interior edges failing the Delaunay test: in the plane the exact incircle test;
  /// on a surface Definition 4 d) (both triangles' spheres, centred in their planes,
  /// hold the other's opposite vertex strictly inside).
  std::size_t n_delaunay_violations = 0;
  std::size_t n_degenerate = 0;           ///< triangles of zero area (surface models)
  std::size_t n_folds = 0;                ///< interior edges whose two normals differ by over 150 degrees
  long euler_characteristic = 0;          ///< V - E + F over the used vertices
  std::size_t n_free_edges = 0;           ///< edges with one triangle (free boundary)
  double angle_p01_deg = 0;               ///< 1st percentile of all triangle angles
  double area_mesh = 0;                   ///< sum of triangle areas (plane)
  double area_domain = 0;                 ///< area enclosed by the loops (plane)
  double min_angle_deg = 0;
  std::vector<double> patch_min_angle_deg;             ///< per patch (plane)
  std::vector<std::size_t> patch_delaunay_violations;  ///< per patch (plane)
  std::vector<std::string> messages;      ///< first few findings, human readable

  bool area_matches() const;
  bool ok() const {
    return n_lost_points == 0 && n_bad_orientation == 0 && n_missing_boundary == 0 &&
           n_nonmanifold_edges == 0 && n_open_interior_edges == 0 &&
           n_delaunay_violations == 0 && n_degenerate == 0 && n_folds == 0 && area_matches();
  }
};

/// Checks nothing lost, orientation, boundary segments present, edge manifoldness
/// and orientation across every edge, folds and degenerate triangles, and the
/// Delaunay property of interior edges (exact in the plane, Definition 4 d) on
/// surfaces). Works on any mesh against its model. O(T log T).
/// Runs against result.flipped_patches: those patches' triangles must run against
/// their loops (so that every seam is used once each way and closed parts face as
/// Options::orientation asked), the others with them.
ValidationReport validate(const Model& model, const MeshResult& result);

/// The patches whose triangles mostly run their own loop segments against the
/// loops' direction, ascending: what MeshResult::flipped_patches should be for a
/// mesh read from a file (sdmesh check), whatever Options::orientation made it. A
/// patch that runs each of its loop segments both ways (a closed surface of one
/// patch whose loops are only its seams, as a Gmsh sphere or torus) shows no side
/// of its loops: it is never listed, and validate() passes it either way. O(T log T).
std::vector<std::uint32_t> infer_flipped_patches(const Model& model, const MeshResult& result);

}  // namespace sdmesh
