// Written files open elsewhere and come back (issue 4, formats): our MSH read back
// by read_model() is the same model, consistently oriented; Gmsh re-saves it and
// we read that; meshio reads every format we write with every point and triangle.
// Gmsh and meshio are used when installed (scripts/setup.sh installs both).
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "temp_dir.h"
#include "test_models.h"

using namespace sdmesh;
using test::reverse_loops;
using test::TempDir;
namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

bool have_meshio() { return run("/usr/bin/python3 -c 'import meshio' >/dev/null 2>&1") == 0; }
bool have_gmsh() { return run("gmsh --version >/dev/null 2>&1") == 0; }

struct Case {
  const char* name;
  Model model;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"torus", generate_torus(0.35)});
  Model flipped = generate_torus(0.35);
  for (std::size_t p : {1, 4, 5}) reverse_loops(flipped, p);
  c.push_back({"torus, 3 patches reversed", flipped});
  Model cuboid = generate_cylinder_cuboid(0.2);
  for (std::size_t p = 0; p < cuboid.patches.size(); p += 2) reverse_loops(cuboid, p);
  c.push_back({"cylinder-cuboid, every other patch reversed", cuboid});
  c.push_back({"sphere-cap (free boundary)", generate_sphere_cap(0.15)});
  c.push_back({"plane with holes", generate_plane_holes(0.08, 3)});
  return c;
}

// The model mesh() was really run on, with the flipped patches' loops reversed: what
// a consistently oriented file describes.
Model oriented(const Model& m, const MeshResult& r) {
  Model o = m;
  for (auto p : r.flipped_patches) reverse_loops(o, p);
  return o;
}

void require_same_model(const Model& a, const Model& b) {
  REQUIRE(a.n_points() == b.n_points());
  for (std::size_t i = 0; i < a.n_points(); ++i) {
    REQUIRE(a.points[i].x == b.points[i].x);
    REQUIRE(a.points[i].y == b.points[i].y);
    REQUIRE(a.points[i].z == b.points[i].z);
  }
  REQUIRE(a.owner == b.owner);
  REQUIRE(a.curves.size() == b.curves.size());
  for (std::size_t c = 0; c < a.curves.size(); ++c) REQUIRE(a.curves[c].points == b.curves[c].points);
  REQUIRE(a.patches.size() == b.patches.size());
  for (std::size_t p = 0; p < a.patches.size(); ++p) {
    REQUIRE(a.patches[p].tag == b.patches[p].tag);
    REQUIRE(patch_loops(a, p) == patch_loops(b, p));
  }
}

}  // namespace

TEST_CASE("MSH written, read back: the same model, oriented, meshing the same", "[io][msh][roundtrip]") {
  for (const Case& c : cases()) {
    INFO(c.name);
    TempDir dir;
    const MeshResult r = mesh(c.model);
    write_mesh(dir.at("out.msh"), c.model, r);
    const Model back = read_model(dir.at("out.msh"));
    require_same_model(oriented(c.model, r), back);
    const MeshResult again = mesh(back);
    CHECK(again.flipped_patches.empty());  // the file is consistent
    CHECK(again.triangles.size() == r.triangles.size());
    CHECK(validate(back, again).ok());
    if (r.flipped_patches.empty()) CHECK(again.triangles == r.triangles);
  }
}

TEST_CASE("Gmsh re-saves our MSH and we read its file", "[io][msh][gmsh][roundtrip]") {
  // A missing tool fails the test: a skipped check passes unnoticed.
  if (!have_gmsh()) FAIL("gmsh is not installed (no 'gmsh' on PATH): scripts/setup.sh installs it");
  for (const Case& c : cases()) {
    INFO(c.name);
    TempDir dir;
    const MeshResult r = mesh(c.model);
    write_mesh(dir.at("out.msh"), c.model, r);
    REQUIRE(run("gmsh -0 '" + dir.at("out.msh") + "' -o '" + dir.at("gmsh.msh") +
                "' -format msh41 >'" + dir.at("gmsh.log") + "' 2>&1") == 0);
    INFO(read_text(dir.at("gmsh.log")));
    const Model back = read_model(dir.at("gmsh.msh"));
    const Model want = oriented(c.model, r);
    REQUIRE(back.n_points() == want.n_points());
    // Gmsh prints 16 significant digits: equal to within a rounding.
    for (std::size_t i = 0; i < want.n_points(); ++i) {
      const Point3 &a = want.points[i], &b = back.points[i];
      const double scale = 1 + std::abs(a.x) + std::abs(a.y) + std::abs(a.z);
      REQUIRE(std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z) <= 1e-14 * scale);
    }
    REQUIRE(back.owner == want.owner);
    REQUIRE(back.curves.size() == want.curves.size());
    REQUIRE(back.patches.size() == want.patches.size());
    for (std::size_t p = 0; p < want.patches.size(); ++p) {
      CHECK(back.patches[p].tag == want.patches[p].tag);
      CHECK(patch_loops(back, p) == patch_loops(want, p));
    }
    const MeshResult again = mesh(back);
    CHECK(again.triangles.size() == r.triangles.size());
    CHECK(validate(back, again).ok());
  }
}

TEST_CASE("meshio reads every format we write", "[io][meshio][roundtrip][slow]") {
  if (!have_meshio())
    FAIL("python3-meshio is not installed ('/usr/bin/python3 -c \"import meshio\"' fails): "
         "scripts/setup.sh installs it");
  for (const Case& c : cases()) {
    INFO(c.name);
    TempDir dir;
    const MeshResult r = mesh(c.model);
    // Triangles per patch tag, as meshio should find them in the cell data.
    std::map<int, std::size_t> per_tag;
    for (auto p : r.triangle_patch) ++per_tag[c.model.patches[p].tag];
    std::string expect_tags;
    for (const auto& [tag, n] : per_tag) expect_tags += std::to_string(tag) + ":" + std::to_string(n) + " ";
    for (const char* ext : {"obj", "off", "ply", "stl", "msh", "vtk"}) {
      INFO(ext);
      const std::string file = dir.at(std::string("out.") + ext);
      write_mesh(file, c.model, r);
      // Points, triangles, and triangles per tag where the format carries tags.
      const std::string script =
          "import meshio, collections, sys\n"
          "m = meshio.read(sys.argv[1])\n"
          "tris = [c for c in m.cells if c.type == 'triangle']\n"
          "n = sum(len(c.data) for c in tris)\n"
          "key = {'msh': 'gmsh:physical', 'vtk': 'patch_tag', 'ply': 'patch'}.get(sys.argv[2])\n"
          "tags = collections.Counter()\n"
          "if key:\n"
          "    for i, c in enumerate(m.cells):\n"
          "        if c.type == 'triangle':\n"
          "            for t in m.cell_data[key][i]: tags[int(t)] += 1\n"
          "print(len(m.points), n, ' '.join('%d:%d' % kv for kv in sorted(tags.items())))\n";
      std::ofstream(dir.at("check.py")) << script;
      REQUIRE(run("/usr/bin/python3 '" + dir.at("check.py") + "' '" + file + "' " + ext + " >'" +
                  dir.at("meshio.txt") + "' 2>'" + dir.at("meshio.err") + "'") == 0);
      INFO(read_text(dir.at("meshio.err")));
      std::string got = read_text(dir.at("meshio.txt"));
      while (!got.empty() && (got.back() == '\n' || got.back() == ' ')) got.pop_back();
      got = got.substr(std::min(got.size(), got.find_last_of('\n') + 1));  // the last line
      std::string want = std::to_string(c.model.n_points()) + " " + std::to_string(r.triangles.size());
      const std::string ext_s = ext;
      // MSH physical groups are numbered by the tag when every tag is positive (true here).
      if (ext_s == "msh" || ext_s == "vtk" || ext_s == "ply") {
        std::string tags = expect_tags;
        while (!tags.empty() && tags.back() == ' ') tags.pop_back();
        want += " " + tags;
      } else {
        want += " ";
        while (!want.empty() && want.back() == ' ') want.pop_back();
      }
      CHECK(got == want);
    }
  }
}
