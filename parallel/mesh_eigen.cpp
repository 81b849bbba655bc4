// The Eigen overloads of mesh() (include/sdmesh/eigen.h): a Model from the
// matrices, the library's mesh(), the result back as matrices.
#include <sdmesh/eigen.h>

#include <climits>
#include <cstdint>
#include <string>
#include <utility>

#include <sdmesh/error.h>

namespace sdmesh {

namespace {

// Owners of a one-patch model: -1 on the curves, 0 elsewhere.
std::vector<int> one_patch_owners(std::size_t n_points, const std::vector<Curve>& curves, std::size_t n_patches) {
  if (n_patches > 1)
    throw InputError("", 0,
                     "owner is needed for a model of " + std::to_string(n_patches) +
                         " patches (which patch holds each interior point)");
  std::vector<int> owner(n_points, 0);
  for (const Curve& c : curves)
    for (const std::uint32_t v : c.points)
      if (v < n_points) owner[v] = -1;  // an index out of range is check_model()'s to report
  return owner;
}

}  // namespace

Model make_model(const PointsRef& points, std::vector<Curve> curves, std::vector<Patch> patches,
                 std::vector<int> owner) {
  const auto n = static_cast<std::size_t>(points.rows());
  if (n > static_cast<std::size_t>(INT_MAX))
    throw InputError("", 0, std::to_string(n) + " points: at most 2^31 - 1 fit a TriangleMatrix");
  Model model;
  model.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    model.points[i] = {points(r, 0), points(r, 1), points(r, 2)};
  }
  if (owner.empty()) {
    owner = one_patch_owners(n, curves, patches.size());
  } else if (owner.size() != n) {
    throw InputError("", 0,
                     "owner has " + std::to_string(owner.size()) + " entries for " + std::to_string(n) + " points");
  }
  model.owner = std::move(owner);
  model.curves = std::move(curves);
  model.patches = std::move(patches);
  return model;
}

void to_eigen(const MeshResult& result, TriangleMatrix& triangles, Eigen::VectorXi& triangle_patch) {
  const auto m = static_cast<Eigen::Index>(result.triangles.size());
  triangles.resize(m, 3);
  for (Eigen::Index t = 0; t < m; ++t)
    for (Eigen::Index k = 0; k < 3; ++k) {
      const std::uint32_t v = result.triangles[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
      if (v > static_cast<std::uint32_t>(INT_MAX))
        throw InputError("", 0, "triangle " + std::to_string(t) + ": point index " + std::to_string(v) +
                                    " does not fit an int");
      triangles(t, k) = static_cast<int>(v);
    }
  triangle_patch.resize(static_cast<Eigen::Index>(result.triangle_patch.size()));
  for (std::size_t t = 0; t < result.triangle_patch.size(); ++t)
    triangle_patch(static_cast<Eigen::Index>(t)) = static_cast<int>(result.triangle_patch[t]);
}

MeshResult mesh(const PointsRef& points, const std::vector<Curve>& curves, const std::vector<Patch>& patches,
                const std::vector<int>& owner, TriangleMatrix& triangles, Eigen::VectorXi& triangle_patch,
                const Options& options) {
  MeshResult result = mesh(make_model(points, curves, patches, owner), options);
  to_eigen(result, triangles, triangle_patch);
  result.triangles = {};  // now in the matrices: release the library's copy
  result.triangle_patch = {};
  return result;
}

MeshResult mesh(const PointsRef& points, const std::vector<Curve>& curves, const std::vector<Patch>& patches,
                TriangleMatrix& triangles, Eigen::VectorXi& triangle_patch, const Options& options) {
  return mesh(points, curves, patches, {}, triangles, triangle_patch, options);
}

}  // namespace sdmesh
