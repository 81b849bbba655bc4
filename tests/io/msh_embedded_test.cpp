// Gmsh's embedded entities read from MSH (issue 15, item 4): OpenCASCADE models
// whose curves were embedded in a plane, a cylinder's side, a sphere and two faces
// of a box (tests/data/cad/embedded.py, gmsh.model.mesh.embed). A curve that bounds
// no surface but whose segments are edges of one surface's triangles is a
// constraint of that patch; a point entity on no curve that one surface's triangles
// use is that patch's point. sdmesh re-meshes the nodes: every embedded segment
// must be an edge with a triangle on each side, the certificate clean, nothing
// lost; and the MSH we write keeps the curves as line elements, so reading it back
// gives the same model and mesh.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "temp_dir.h"

using namespace sdmesh;

namespace {

std::string data(const std::string& name) { return std::string(SDMESH_TEST_DATA) + "/cad/" + name; }

std::size_t n_embedded(const Model& m) {
  std::size_t n = 0;
  for (const Patch& p : m.patches) n += p.embedded.size();
  return n;
}

// Embedded segments that are not an edge run both ways (independent of validate()).
std::size_t missing_segments(const Model& m, const MeshResult& r) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
  for (const auto& t : r.triangles)
    for (int k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
  std::size_t missing = 0;
  for (const Patch& p : m.patches)
    for (std::uint32_t c : p.embedded) {
      const auto& pts = m.curves[c].points;
      for (std::size_t k = 0; k + 1 < pts.size(); ++k)
        missing += !directed.count({pts[k], pts[k + 1]}) || !directed.count({pts[k + 1], pts[k]});
    }
  return missing;
}

// The triangles as a set, each turned to start at its smallest corner (orientation kept).
std::set<std::array<std::uint32_t, 3>> oriented(const MeshResult& r) {
  std::set<std::array<std::uint32_t, 3>> s;
  for (auto t : r.triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    s.insert(t);
  }
  return s;
}

struct EmbeddedCase {
  const char* name;
  std::size_t curves;  // embedded curves in the file
  long chi;            // Euler characteristic of the surface
};

}  // namespace

TEST_CASE("curves embedded in Gmsh surfaces (plane, cylinder, sphere, box) are edges of the mesh",
          "[io][msh][embedded]") {
  for (const EmbeddedCase& c : {EmbeddedCase{"embedded_plane", 5, 1}, EmbeddedCase{"embedded_cylinder", 3, 2},
                                EmbeddedCase{"embedded_sphere", 2, 2}, EmbeddedCase{"embedded_box", 5, 2}}) {
    INFO(c.name);
    const Model m = read_model(data(std::string(c.name) + ".msh"));
    CHECK(n_embedded(m) == c.curves);
    Options o;
    o.threads = 2;
    const MeshResult r = mesh(m, o);
    const ValidationReport v = validate(m, r);
    INFO((v.messages.empty() ? std::string() : v.messages.front()));
    CHECK(v.ok());
    CHECK(v.n_missing_constraints == 0);
    CHECK(v.n_lost_points == 0);
    CHECK(v.euler_characteristic == c.chi);
    CHECK(missing_segments(m, r) == 0);

    // Written as MSH (the curves as line elements, the triangles as surface
    // elements) and read back: the same curves embedded, the same triangles.
    test::TempDir dir;
    write_mesh(dir.at("out.msh"), m, r);
    const Model back = read_model(dir.at("out.msh"));
    REQUIRE(back.patches.size() == m.patches.size());
    for (std::size_t p = 0; p < m.patches.size(); ++p) CHECK(back.patches[p].embedded == m.patches[p].embedded);
    // (The loops come back run the way the output's triangles run, so a flipped
    // patch's triangles start from another corner: compare oriented triangles.)
    CHECK(oriented(mesh(back, o)) == oriented(r));
  }
}

TEST_CASE("a point embedded in a Gmsh surface is a point of that patch", "[io][msh][embedded]") {
  const Model m = read_model(data("embedded_plane.msh"));
  std::size_t found = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (m.points[i].x == 0.5 && m.points[i].y == 0.85) {
      ++found;
      CHECK(m.owner[i] == 0);
    }
  CHECK(found == 1);
}

TEST_CASE("an unbound curve whose segments are edges of two surfaces is an InputError", "[io][msh][embedded]") {
  // Two squares, each a surface bounded by its own closed curve; curve 3 bounds
  // neither, yet a triangle of each surface has its segment 9-10: it would bound
  // both, so it must be listed as doing so.
  const std::string msh =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Entities\n0 3 2 0\n"
      "1 0 0 0 1 1 0 0 0\n"
      "2 3 0 0 4 1 0 0 0\n"
      "3 2 0 0 2 1 0 0 0\n"
      "1 0 0 0 1 1 0 0 1 1\n"
      "2 3 0 0 4 1 0 0 1 2\n"
      "$EndEntities\n"
      "$Nodes\n3 10 1 10\n"
      "1 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
      "1 2 0 4\n5\n6\n7\n8\n3 0 0\n4 0 0\n4 1 0\n3 1 0\n"
      "1 3 0 2\n9\n10\n2 0.2 0\n2 0.8 0\n"
      "$EndNodes\n"
      "$Elements\n5 11 1 11\n"
      "1 1 1 4\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n"
      "1 2 1 4\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n"
      "1 3 1 1\n9 9 10\n"
      "2 1 2 1\n10 1 9 10\n"
      "2 2 2 1\n11 5 10 9\n"
      "$EndElements\n";
  std::string what;
  try {
    read_msh_string(msh, "two.msh");
  } catch (const InputError& e) {
    what = e.what();
  }
  CHECK(what.find("two.msh") != std::string::npos);
  CHECK(what.find("curve entity 3 bounds no surface") != std::string::npos);
}
