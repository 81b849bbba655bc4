// The Eigen overloads of mesh() (include/sdmesh/eigen.h): the same triangles as
// mesh(Model), every point a vertex, the owners derived for one-patch models, a
// strided row block viewed without a copy, and the errors of a bad owner.
#include <sdmesh/eigen.h>
#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

using namespace sdmesh;

namespace {

PointMatrix matrix_of(const Model& m) {
  PointMatrix v(static_cast<Eigen::Index>(m.n_points()), 3);
  for (std::size_t i = 0; i < m.n_points(); ++i)
    v.row(static_cast<Eigen::Index>(i)) << m.points[i].x, m.points[i].y, m.points[i].z;
  return v;
}

// The matrices hold exactly the triangles and patches of reference.
void require_same(const TriangleMatrix& f, const Eigen::VectorXi& fp, const MeshResult& reference) {
  REQUIRE(static_cast<std::size_t>(f.rows()) == reference.triangles.size());
  REQUIRE(static_cast<std::size_t>(fp.size()) == reference.triangle_patch.size());
  for (Eigen::Index t = 0; t < f.rows(); ++t) {
    for (Eigen::Index k = 0; k < 3; ++k)
      REQUIRE(static_cast<std::uint32_t>(f(t, k)) ==
              reference.triangles[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)]);
    REQUIRE(static_cast<std::uint32_t>(fp(t)) == reference.triangle_patch[static_cast<std::size_t>(t)]);
  }
}

}  // namespace

TEST_CASE("eigen: mesh() of matrices gives mesh(Model)'s triangles, every point a vertex", "[api][eigen]") {
  const Model torus = generate_torus(0.35);
  const MeshResult reference = mesh(torus);
  TriangleMatrix f;
  Eigen::VectorXi fp;
  const MeshResult r = mesh(matrix_of(torus), torus.curves, torus.patches, torus.owner, f, fp);
  require_same(f, fp, reference);
  CHECK(r.triangles.empty());  // moved into the matrices
  CHECK(r.flipped_patches == reference.flipped_patches);
  REQUIRE(r.patches.size() == torus.patches.size());
  std::vector<char> used(torus.n_points(), 0);
  for (Eigen::Index t = 0; t < f.rows(); ++t)
    for (Eigen::Index k = 0; k < 3; ++k) used[static_cast<std::size_t>(f(t, k))] = 1;
  CHECK(std::count(used.begin(), used.end(), 1) == static_cast<long>(torus.n_points()));
  // The certificate of the matrices' mesh, put back into a MeshResult.
  MeshResult back = r;
  back.triangles = reference.triangles;
  back.triangle_patch = reference.triangle_patch;
  CHECK(validate(torus, back).ok());
}

TEST_CASE("eigen: a one-patch model derives its owners, several patches need them", "[api][eigen]") {
  const Model plane = generate_plane_holes(0.05, 1);
  const MeshResult reference = mesh(plane);
  TriangleMatrix f;
  Eigen::VectorXi fp;
  mesh(matrix_of(plane), plane.curves, plane.patches, f, fp);
  require_same(f, fp, reference);

  const Model torus = generate_torus(0.5);
  try {
    mesh(matrix_of(torus), torus.curves, torus.patches, f, fp);
    FAIL("no InputError for a multipatch model without owners");
  } catch (const InputError& e) {
    CHECK(e.line() == 0);
    CHECK(e.problem().find("owner is needed") != std::string::npos);
  }
  std::vector<int> short_owner(torus.owner.begin(), torus.owner.end() - 1);
  CHECK_THROWS_AS(mesh(matrix_of(torus), torus.curves, torus.patches, short_owner, f, fp), InputError);
}

TEST_CASE("eigen: a row block of a wider buffer is a PointsRef without a copy", "[api][eigen]") {
  const Model plane = generate_square_lattice(6, 1.0);
  PointMatrix padded(static_cast<Eigen::Index>(plane.n_points()) + 2, 3);
  padded.setConstant(1e300);  // rows outside the block must not be read
  padded.middleRows(1, static_cast<Eigen::Index>(plane.n_points())) = matrix_of(plane);
  const PointsRef view = padded.middleRows(1, static_cast<Eigen::Index>(plane.n_points()));
  CHECK(view.data() == padded.data() + 3);  // no temporary
  const Model m = make_model(view, plane.curves, plane.patches, plane.owner);
  REQUIRE(m.n_points() == plane.n_points());
  CHECK(m.points[5].x == plane.points[5].x);
  CHECK(m.points[5].y == plane.points[5].y);
  TriangleMatrix f;
  Eigen::VectorXi fp;
  mesh(view, plane.curves, plane.patches, plane.owner, f, fp);
  require_same(f, fp, mesh(plane));
  CHECK(f.rows() == 2 * 6 * 6);  // the (n+1)^2 lattice: 2n^2 triangles
}
