#pragma once
/// Meshing from Eigen matrices, for C++ hosts that keep their geometry the libigl
/// way: points as an N x 3 row-major double matrix (row i = point i), triangles
/// as an M x 3 int matrix of row indices, one value per row in a vector.
///
///   sdmesh::TriangleMatrix F;
///   Eigen::VectorXi P;
///   const sdmesh::MeshResult r = sdmesh::mesh(V, curves, patches, owner, F, P);
///
/// The curves, patches and owners are those of sdmesh::Model (model.h); the
/// Eigen::Ref parameter takes any matrix whose rows are contiguous triples of
/// doubles (a PointMatrix, a row block of one, a mapped buffer) without a copy.
/// Including this header needs Eigen 3.3 or later (the installed package's
/// sdmeshConfig.cmake finds it; sdmesh::sdmesh links Eigen3::Eigen).
#include <vector>

#include <Eigen/Core>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

namespace sdmesh {

/// N x 3 points, row-major: row i is model point i (x, y, z).
using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// M x 3 triangles of point indices (rows of the PointMatrix), row-major.
using TriangleMatrix = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// A view of N x 3 points with contiguous rows: binds to a PointMatrix (or a map
/// of a C-order N x 3 double buffer) without a copy.
using PointsRef = Eigen::Ref<const PointMatrix>;

/// The Model of points (copied, row by row: the Model owns a std::vector<Point3>),
/// curves, patches and owner (moved in). An empty owner means a one-patch model:
/// -1 for every point on a curve, 0 for the others. Runs no check (mesh() and
/// check_model() do). Throws InputError (line 0) when owner is empty and the model
/// has several patches, when owner is not empty and its size is not the point
/// count, or when there are more than 2^31 - 1 points (TriangleMatrix holds ints).
Model make_model(const PointsRef& points, std::vector<Curve> curves, std::vector<Patch> patches,
                 std::vector<int> owner = {});

/// Meshes the model of make_model(points, curves, patches, owner) as mesh(Model,
/// Options) does, and gives the triangles as `triangles` (M x 3, row t =
/// MeshResult::triangles[t]) and each triangle's patch index as `triangle_patch`
/// (M). The returned MeshResult carries everything else (patch reports,
/// flipped_patches, parts, the stitched mesh when Options::stitch, timings); its
/// `triangles` and `triangle_patch` vectors are left empty, their contents being
/// in the matrices (one copy of the library's result, no second one kept). Same
/// thread safety and errors as mesh(Model, Options), and those of make_model().
MeshResult mesh(const PointsRef& points, const std::vector<Curve>& curves, const std::vector<Patch>& patches,
                const std::vector<int>& owner, TriangleMatrix& triangles, Eigen::VectorXi& triangle_patch,
                const Options& options = {});

/// The same for a one-patch model, owners derived as make_model() does for an empty
/// owner (InputError for several patches).
MeshResult mesh(const PointsRef& points, const std::vector<Curve>& curves, const std::vector<Patch>& patches,
                TriangleMatrix& triangles, Eigen::VectorXi& triangle_patch, const Options& options = {});

/// result's triangles as an M x 3 TriangleMatrix and its triangle_patch as a
/// vector (copies; result is left as it was). Throws InputError when a point
/// index is beyond 2^31 - 1.
void to_eigen(const MeshResult& result, TriangleMatrix& triangles, Eigen::VectorXi& triangle_patch);

}  // namespace sdmesh
