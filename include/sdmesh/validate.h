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
  std::size_t n_delaunay_violations = 0;  ///< interior edges failing the exact incircle test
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
           n_delaunay_violations == 0 && area_matches();
  }
};

/// Checks nothing lost, orientation, boundary segments present, edge manifoldness,
/// and the exact Delaunay property of interior edges (plane models).
ValidationReport validate(const Model& model, const MeshResult& result);

}  // namespace sdmesh
