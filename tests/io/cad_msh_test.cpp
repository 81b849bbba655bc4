// Gmsh meshes of OpenCASCADE solids (tests/data/cad, made by shapes.sh): their
// nodes re-meshed by sdmesh, ASCII and binary. What CAD output brings: seams run
// the same way by two faces (the box), one face running its seam both ways (the
// cylinder, the torus with its four-fold corner), degenerate curves at a pole or an
// apex (sphere, cone), bounding-curve signs that do not tell a hole from the outer
// loop (the plate), several bodies in one file, a boolean union. Each must give a
// closed (or correctly bounded) consistently oriented surface with the right Euler
// characteristic, every node a vertex, passing validate(). The cone's apex has
// three neighbours: its facets bend by 140 degrees, a sharp tip and not a fold.
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/trimesh.h>
#include <sdmesh/validate.h>

#include <catch2/catch.hpp>
#include <string>

using namespace sdmesh;

namespace {

struct CadCase {
  const char* name;
  long chi;            // Euler characteristic of the surface
  std::size_t free;    // free edges (0: closed)
};

void check_cad(const CadCase& c, const std::string& file) {
  INFO(file);
  const Model m = read_model(file);
  Options o;
  o.threads = 2;
  const MeshResult r = mesh(m, o);
  const ValidationReport v = validate(m, r);
  INFO((v.messages.empty() ? std::string() : v.messages.front()));
  CHECK(v.ok());
  CHECK(v.n_lost_points == 0);
  CHECK(v.euler_characteristic == c.chi);
  if (c.free == 0) {
    CHECK(v.n_free_edges == 0);
    REQUIRE(r.mesh);
    for (auto h : r.mesh->halfedges()) CHECK_FALSE(r.mesh->is_boundary(h));
  } else {
    CHECK(v.n_free_edges > 0);
  }
}

}  // namespace

TEST_CASE("CAD meshes from Gmsh re-meshed: box, sphere, torus, plate", "[io][msh][cad]") {
  for (const CadCase& c : {CadCase{"box", 2, 0}, CadCase{"sphere", 2, 0}, CadCase{"torus", 0, 0},
                           CadCase{"plate", 0, 1}}) {
    for (const char* suffix : {".msh", ".bin.msh"})
      check_cad(c, std::string(SDMESH_TEST_DATA) + "/cad/" + c.name + suffix);
  }
}

TEST_CASE("CAD meshes from Gmsh re-meshed: cylinder, cone, union, several bodies", "[io][msh][cad]") {
  // The cylinder's side is one loop: rim, seam down, other rim, seam up, with both
  // rims listed unsigned by Gmsh (the reader turns one).
  for (const CadCase& c : {CadCase{"cylinder", 2, 0}, CadCase{"cone", 2, 0}, CadCase{"fused", 2, 0},
                           CadCase{"bodies", 6, 0}}) {
    for (const char* suffix : {".msh", ".bin.msh"})
      check_cad(c, std::string(SDMESH_TEST_DATA) + "/cad/" + c.name + suffix);
  }
}
