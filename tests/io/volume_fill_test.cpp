// Meshes a volume mesher fills (issue 13, item 3): the MSH output of a closed model
// holds one volume entity per closed shell, bounded by exactly that shell's
// surfaces, and Gmsh's 3D mesher fills it; TetGen fills the OFF and PLY outputs.
// Either way the tetrahedral mesh's boundary (faces of exactly one tetrahedron) is
// exactly our triangles, on our points. A missing tool fails the test.
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.h"

using namespace sdmesh;
using test::TempDir;

namespace {

using Face = std::array<std::uint32_t, 3>;

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

std::set<Face> our_faces(const MeshResult& result) {
  std::set<Face> faces;
  for (const auto& t : result.triangles) faces.insert(sorted(t));
  return faces;
}

// Faces in one set and not the other (0: the same faces), for a short message.
std::size_t difference(const std::set<Face>& a, const std::set<Face>& b) {
  std::size_t n = 0;
  for (const Face& f : a) n += b.count(f) ? 0 : 1;
  for (const Face& f : b) n += a.count(f) ? 0 : 1;
  return n;
}

// The faces of exactly one tetrahedron.
std::set<Face> boundary_of(const std::vector<std::array<std::uint32_t, 4>>& tets) {
  std::map<Face, int> uses;
  for (const auto& q : tets)
    for (const auto& f : {Face{q[0], q[1], q[2]}, Face{q[0], q[1], q[3]}, Face{q[0], q[2], q[3]},
                          Face{q[1], q[2], q[3]}})
      ++uses[sorted(f)];
  std::set<Face> out;
  for (const auto& [f, n] : uses)
    if (n == 1) out.insert(f);
  return out;
}

struct Closed {
  std::string name;
  Model model;
};

std::vector<Closed> closed_models() {
  std::vector<Closed> c;
  c.push_back({"torus", generate_torus(0.35)});
  c.push_back({"cylinder-cuboid", generate_cylinder_cuboid(0.2)});
  // Gmsh OpenCASCADE shapes (tests/data/cad): four bodies in one file (four shells),
  // and a fused box and cylinder; their surfaces do not agree in orientation.
  c.push_back({"cad/bodies.msh", read_model(std::string(SDMESH_TEST_DATA) + "/cad/bodies.msh")});
  c.push_back({"cad/fused.msh", read_model(std::string(SDMESH_TEST_DATA) + "/cad/fused.msh")});
  return c;
}

}  // namespace

TEST_CASE("Gmsh fills the volume entities of our MSH output, our triangles its boundary",
          "[io][msh][gmsh][volume]") {
  if (run("/usr/bin/python3 -c 'import gmsh' >/dev/null 2>&1") != 0)
    FAIL("python3-gmsh is not installed ('/usr/bin/python3 -c \"import gmsh\"' fails): scripts/setup.sh installs it");
  TempDir dir;
  for (const Closed& c : closed_models()) {
    INFO(c.name);
    const MeshResult result = mesh(c.model);
    std::vector<const OrientedPart*> closed;
    for (const OrientedPart& part : result.parts)
      if (part.closed) closed.push_back(&part);
    REQUIRE(!closed.empty());
    write_mesh(dir.at("out.msh"), c.model, result);
    const std::string script = std::string(SDMESH_TEST_SOURCE) + "/io/gmsh_fill.py";
    REQUIRE(run("/usr/bin/python3 '" + script + "' '" + dir.at("out.msh") + "' '" + dir.at("fill.txt") + "' >'" +
                dir.at("fill.log") + "' 2>&1") == 0);
    std::istringstream in(read_text(dir.at("fill.txt")));
    // One volume per closed part, bounded by exactly its patches' surfaces.
    std::string line;
    for (const OrientedPart* part : closed) {
      REQUIRE(std::getline(in, line));
      std::string expected;
      for (std::uint32_t p : part->patches) expected += " " + std::to_string(p + 1);
      CHECK(line.substr(line.find(':') + 1) == expected);
    }
    long n_tets = 0, n_nodes = 0;
    std::string word;
    REQUIRE(static_cast<bool>(in >> word >> n_tets));
    REQUIRE(word == "tetrahedra");
    REQUIRE(static_cast<bool>(in >> word >> n_nodes));
    REQUIRE(word == "nodes");
    CHECK(n_tets > 0);
    std::set<Face> boundary;
    for (std::uint32_t a, b, c3; in >> a >> b >> c3;) boundary.insert({a, b, c3});
    CHECK(boundary.size() == result.triangles.size());
    CHECK(difference(boundary, our_faces(result)) == 0);
  }
}

TEST_CASE("TetGen fills our OFF and PLY output without a point of its own on the boundary",
          "[io][tetgen][volume]") {
  if (run("tetgen -h >/dev/null 2>&1") != 0 && run("command -v tetgen >/dev/null 2>&1") != 0)
    FAIL("tetgen is not installed (no 'tetgen' on PATH): scripts/setup.sh installs it");
  TempDir dir;
  for (const Closed& c : closed_models()) {
    for (const char* ext : {"off", "ply"}) {
      INFO(c.name << " as ." << ext);
      const MeshResult result = mesh(c.model);
      const std::string base = dir.at(std::string("shell_") + ext);
      write_mesh(base + "." + ext, c.model, result);
      // -p: a piecewise linear complex; -Y: no Steiner point on the boundary; -Q: quiet.
      REQUIRE(run("tetgen -pYQ '" + base + "." + ext + "' >'" + base + ".log' 2>&1") == 0);
      std::istringstream nodes(read_text(base + ".1.node"));
      std::size_t n_nodes = 0;
      REQUIRE(static_cast<bool>(nodes >> n_nodes));
      CHECK(n_nodes >= c.model.n_points());
      std::istringstream ele(read_text(base + ".1.ele"));
      std::size_t n_tets = 0, per = 0, attributes = 0;
      REQUIRE(static_cast<bool>(ele >> n_tets >> per >> attributes));
      REQUIRE(per == 4);
      CHECK(n_tets > 0);
      std::vector<std::array<std::uint32_t, 4>> tets(n_tets);
      for (auto& q : tets) {
        std::uint32_t index = 0;
        REQUIRE(static_cast<bool>(ele >> index >> q[0] >> q[1] >> q[2] >> q[3]));
        for (std::size_t k = 0; k < attributes; ++k) {
          double ignored = 0;
          ele >> ignored;
        }
      }
      // TetGen numbers nodes from the input's first index (0 for OFF and PLY), our
      // points first, in order.
      const std::set<Face> boundary = boundary_of(tets);
      CHECK(boundary.size() == result.triangles.size());
      CHECK(difference(boundary, our_faces(result)) == 0);
    }
  }
}
