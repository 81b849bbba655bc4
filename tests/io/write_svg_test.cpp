// The SVG picture writer (io/write_svg.cpp): one polygon per front-facing
// triangle, back faces culled, every coordinate in the view box.
#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "temp_dir.h"

using namespace sdmesh;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("write_svg draws one polygon per front-facing triangle", "[io][svg]") {
  const test::TempDir tmp("svg");
  const std::string dir = tmp.path().string();
  // A plane mesh seen from above (elevation 25 degrees): every triangle faces the viewer.
  const Model plane = generate_plane_holes(0.1, 1);
  MeshResult r = mesh(plane);
  REQUIRE(!r.triangles.empty());
  write_svg(dir + "/plane.svg", plane, r);
  const std::string text = read_text(dir + "/plane.svg");
  CHECK((text.rfind("<svg", 0) == 0 || text.rfind("<?xml", 0) == 0));
  CHECK(text.find("viewBox=\"0 0 800 800\"") != std::string::npos);
  CHECK(count(text, "<polygon") == r.triangles.size());
  CHECK(text.size() >= 7);
  CHECK(text.substr(text.size() - 7) == "</svg>\n");

  // Turned over, every triangle faces away and is culled.
  for (auto& t : r.triangles) std::swap(t[1], t[2]);
  write_svg(dir + "/back.svg", plane, r);
  CHECK(count(read_text(dir + "/back.svg"), "<polygon") == 0);

  // An octahedron: of its eight faces, the four whose normal has a positive
  // component along the view direction (cos 25 cos 30, cos 25 sin 30, sin 25).
  Model oct;
  oct.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  oct.owner.assign(6, -1);
  MeshResult o;
  o.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  o.triangle_patch.assign(8, 0);
  write_svg(dir + "/oct.svg", oct, o);
  const std::string oct_text = read_text(dir + "/oct.svg");
  CHECK(count(oct_text, "<polygon") == 4);
  // Every coordinate lies in the viewBox.
  std::size_t bad = 0;
  for (std::size_t at = oct_text.find("points=\""); at != std::string::npos;
       at = oct_text.find("points=\"", at + 1)) {
    std::istringstream in(oct_text.substr(at + 8, oct_text.find('"', at + 8) - at - 8));
    for (std::string pair; in >> pair;) {
      const double x = std::stod(pair.substr(0, pair.find(','))),
                   y = std::stod(pair.substr(pair.find(',') + 1));
      bad += !(x >= 0 && x <= 800 && y >= 0 && y <= 800);
    }
  }
  CHECK(bad == 0);

  // A triangle out of range: InputError, no file.
  o.triangles[0][0] = 6;
  CHECK_THROWS_AS(write_svg(dir + "/bad.svg", oct, o), InputError);
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"back.svg", "oct.svg", "plane.svg"});
}
