#include <catch2/catch.hpp>

#include <dirent.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>

using namespace sdmesh;

namespace {

// A folder under TMPDIR removed with everything in it when the test ends.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    path_ = std::string(base && *base ? base : "/tmp") + "/sdmesh_read_mesh_test.XXXXXX";
    REQUIRE(::mkdtemp(&path_[0]) != nullptr);
  }
  ~TempDir() {
    if (DIR* d = ::opendir(path_.c_str())) {
      while (const dirent* e = ::readdir(d)) {
        const std::string n = e->d_name;
        if (n != "." && n != "..") ::unlink((path_ + "/" + n).c_str());
      }
      ::closedir(d);
    }
    ::rmdir(path_.c_str());
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes text to the file name in the folder and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = path_ + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string at(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

Model model_from(const std::string& mpc) {
  Model m = read_mpc_string(mpc, "model.mpc");
  check_model(m);
  return m;
}

// A unit square with one interior point (4) and its four triangles around it.
const char* const kSquareMpc =
    "mpc 1\n"
    "points 5\n"
    "0 0 0 -1\n"
    "1 0 0 -1\n"
    "1 1 0 -1\n"
    "0 1 0 -1\n"
    "0.5 0.4 0 0\n"
    "curves 1\n"
    "5 0 1 2 3 0\n"
    "patches 1\n"
    "7 1  1 1\n";

const std::vector<std::array<std::uint32_t, 3>> kSquareTriangles = {
    {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

// The square's mesh as OBJ, one statement per line (line numbers in comments).
const char* const kSquareObj =
    "v 0 0 0\n"        // 1
    "v 1 0 0\n"        // 2
    "v 1 1 0\n"        // 3
    "v 0 1 0\n"        // 4
    "v 0.5 0.4 0\n"    // 5
    "f 1 2 5\n"        // 6
    "f 2 3 5\n"        // 7
    "f 3 4 5\n"        // 8
    "f 4 1 5\n";       // 9

// The same as OFF.
const char* const kSquareOff =
    "OFF\n"            // 1
    "5 4 0\n"          // 2
    "0 0 0\n"          // 3
    "1 0 0\n"          // 4
    "1 1 0\n"          // 5
    "0 1 0\n"          // 6
    "0.5 0.4 0\n"      // 7
    "3 0 1 4\n"        // 8
    "3 1 2 4\n"        // 9
    "3 2 3 4\n"        // 10
    "3 3 0 4\n";       // 11

// Two plane patches sharing a bent seam (1 -> 12 -> 6 -> 4); the right one has no
// interior point, so some of its triangles touch no loop segment at all.
const char* const kTwoPatchMpc =
    "mpc 1\n"
    "points 15\n"
    "0 0 0 -1\n1 0 0 -1\n2 0 0 -1\n2 1 0 -1\n1 1 0 -1\n0 1 0 -1\n1 0.5 0 -1\n"
    "0.3 0.4 0 0\n0.6 0.7 0 0\n"
    "1.5 -0.1 0 -1\n2.2 0.5 0 -1\n1.5 1.1 0 -1\n1.02 0.25 0 -1\n1.9 0.3 0 -1\n1.85 0.75 0 -1\n"
    "curves 3\n"
    "4 4 5 0 1\n"
    "9 1 9 2 13 10 14 3 11 4\n"
    "4 1 12 6 4\n"
    "patches 2\n"
    "3 1  2 1 3\n"
    "4 1  2 2 -3\n";

// text with line n (1-based) replaced (an empty replacement keeps an empty line).
std::string with_line(const std::string& text, long n, const std::string& replacement) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    lines.push_back(text.substr(start, nl - start));
    start = nl == std::string::npos ? text.size() : nl + 1;
  }
  lines.at(static_cast<std::size_t>(n - 1)) = replacement;
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// Reads text as file name against model and requires an InputError at line whose
// problem contains part.
void require_error(const Model& model, const std::string& name, const std::string& text, long line,
                   const std::string& part) {
  const TempDir dir;
  const std::string path = dir.write(name, text);
  CAPTURE(name, text);
  try {
    read_mesh(path, model);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CAPTURE(e.what());
    CHECK(e.file() == path);
    CHECK(e.line() == line);
    CHECK(e.problem().find(part) != std::string::npos);
  }
}

void require_round_trip(const Model& model) {
  const MeshResult meshed = mesh(model);
  REQUIRE(validate(model, meshed).ok());
  const TempDir dir;
  for (const char* name : {"mesh.obj", "mesh.off"}) {
    CAPTURE(name);
    write_mesh(dir.at(name), model, meshed);
    const MeshResult read = read_mesh(dir.at(name), model);
    CHECK(read.triangles == meshed.triangles);
    CHECK(read.triangle_patch == meshed.triangle_patch);
    REQUIRE(read.patches.size() == model.patches.size());
    for (std::size_t p = 0; p < read.patches.size(); ++p)
      CHECK(read.patches[p].n_triangles == meshed.patches[p].n_triangles);
    CHECK(validate(model, read).ok());
  }
}

}  // namespace

TEST_CASE("read_mesh reads back what write_mesh wrote, OBJ and OFF", "[io][read_mesh]") {
  SECTION("a plane domain with holes") { require_round_trip(generate_plane_holes(0.05, 2)); }
  SECTION("a closed surface of 8 patches, every curve a seam") { require_round_trip(generate_torus(0.5)); }
  SECTION("a surface with a free rim, 3 patches meeting at a point") {
    require_round_trip(generate_sphere_cap(0.2));
  }
  SECTION("two patches; triangles away from interior points and loops find their patch") {
    const Model model = model_from(kTwoPatchMpc);
    const MeshResult meshed = mesh(model);
    // The case the neighbour rule exists for: a triangle of curve points only,
    // none of its edges a loop segment.
    bool isolated = false;
    for (std::size_t t = 0; t < meshed.triangles.size(); ++t) {
      const auto& tri = meshed.triangles[t];
      bool touches = false;
      for (const std::uint32_t v : tri) touches = touches || model.owner[v] >= 0;
      for (const auto& loop : patch_loops(model, meshed.triangle_patch[t]))
        for (std::size_t i = 0; i < loop.size(); ++i)
          for (int k = 0; k < 3; ++k)
            touches = touches || (tri[k] == loop[i] && tri[(k + 1) % 3] == loop[(i + 1) % loop.size()]);
      isolated = isolated || !touches;
    }
    REQUIRE(isolated);
    require_round_trip(model);
  }
}

TEST_CASE("read_mesh takes the OBJ forms other programs write", "[io][read_mesh]") {
  const Model model = model_from(kSquareMpc);
  const TempDir dir;
  const std::string obj =
      "# written by hand\n"
      "mtllib mesh.mtl\n"
      "o square\n"
      "v 0 0 0\n"
      "v 1 0 0 1.0\n"            // w
      "v 1 1 0 0.5 0.5 0.5\n"    // a colour
      "v 0 1 0\r\n"              // CRLF
      "v 0.5 0.4 0  # centre\n"
      "vt 0 0\nvt 1 0\nvn 0 0 1\n"
      "g all\nusemtl plain\ns off\n"
      "f 1/1 2/2 5/1\n"
      "f 2//1 3//1 5//1\n"
      "f 3/1/1 4/2/1 -1/1/1\n"   // -1: the last vertex so far (5)
      "f -2 -5 -1\n";            // 4 1 5
  const MeshResult r = read_mesh(dir.write("mesh.OBJ", obj), model);
  CHECK(r.triangles == kSquareTriangles);
  CHECK(r.triangle_patch == std::vector<std::uint32_t>(4, 0));
  REQUIRE(r.patches.size() == 1);
  CHECK(r.patches[0].n_triangles == 4);
  CHECK(r.patches[0].n_points == 5);
  CHECK(validate(model, r).ok());

  const MeshResult off = read_mesh(
      dir.write("mesh.off", "# comment\nOFF\n# counts follow\n5 4\n" + std::string(kSquareOff).substr(10) +
                                "\n"),
      model);
  CHECK(off.triangles == kSquareTriangles);
  const MeshResult coloured = read_mesh(dir.write("c.off", with_line(kSquareOff, 8, "3 0 1 4 255 0 0")), model);
  CHECK(coloured.triangles == kSquareTriangles);
}

TEST_CASE("read_mesh names file and line of each malformed OBJ", "[io][read_mesh]") {
  const Model model = model_from(kSquareMpc);
  // Vertex count: one too few (found at the end) and one too many (at the extra vertex).
  require_error(model, "m.obj", with_line(kSquareObj, 5, "# no centre"), 9,
                "the file has 4 vertices, but the model has 5 points");
  require_error(model, "m.obj", with_line(kSquareObj, 6, "v 2 2 0"), 6,
                "vertex 6 is beyond the model's 5 points");
  // Coordinates: both are named, exactly.
  require_error(model, "m.obj", with_line(kSquareObj, 3, "v 1 1.0000000000000002 0"), 3,
                "vertex 3 is at (1, 1.0000000000000002, 0), but point 2 of the model is at (1, 1, 0)");
  // Indices out of range.
  require_error(model, "m.obj", with_line(kSquareObj, 7, "f 2 3 6"), 7,
                "vertex index 6 is out of range (the model has 5 points)");
  require_error(model, "m.obj", with_line(kSquareObj, 7, "f 2 3 -6"), 7,
                "relative vertex index -6 is out of range (5 vertices so far)");
  require_error(model, "m.obj", with_line(kSquareObj, 7, "f 2 3 0"), 7, "vertex index 0 is not valid");
  // Faces that are not triangles.
  require_error(model, "m.obj", with_line(kSquareObj, 8, "f 1 2 3 4"), 8,
                "face has 4 vertices; only triangles are checked");
  require_error(model, "m.obj", with_line(kSquareObj, 8, "f 1 2"), 8, "face has 2 vertices");
  // Garbage.
  require_error(model, "m.obj", with_line(kSquareObj, 7, "f 2 3 five"), 7,
                "expected a vertex index (v, v/vt, v//vn or v/vt/vn), found 'five'");
  require_error(model, "m.obj", with_line(kSquareObj, 7, "f 2 3 5/x"), 7, "found '5/x'");
  require_error(model, "m.obj", with_line(kSquareObj, 2, "v 1 zero 0"), 2,
                "expected a coordinate, found 'zero'");
  require_error(model, "m.obj", with_line(kSquareObj, 2, "v 1 0"), 2, "a vertex needs 3 coordinates");
  require_error(model, "m.obj", with_line(kSquareObj, 4, "vertex 0 1 0"), 4,
                "unknown OBJ statement 'vertex'");
}

TEST_CASE("read_mesh names file and line of each malformed OFF", "[io][read_mesh]") {
  const Model model = model_from(kSquareMpc);
  require_error(model, "m.off", with_line(kSquareOff, 2, "6 4 0"), 2,
                "the file declares 6 vertices, but the model has 5 points");
  require_error(model, "m.off", with_line(kSquareOff, 4, "1 -0.5 0"), 4,
                "vertex 1 is at (1, -0.5, 0), but point 1 of the model is at (1, 0, 0)");
  require_error(model, "m.off", with_line(kSquareOff, 9, "3 1 2 5"), 9,
                "vertex index 5 is out of range (5 vertices)");
  require_error(model, "m.off", with_line(kSquareOff, 9, "3 1 -2 4"), 9,
                "vertex index -2 is out of range");
  require_error(model, "m.off", with_line(kSquareOff, 10, "4 0 1 2 3"), 10,
                "face has 4 vertices; only triangles are checked");
  require_error(model, "m.off", with_line(kSquareOff, 10, "3 2 x 4"), 10, "expected a vertex index, found 'x'");
  require_error(model, "m.off", with_line(kSquareOff, 10, "3 2 3"), 10, "face lists fewer than its 3");
  require_error(model, "m.off", with_line(kSquareOff, 5, "1 1 0 1"), 5, "vertex 2 has more than 3 coordinates");
  require_error(model, "m.off", with_line(kSquareOff, 1, "COFF"), 1, "unsupported OFF variant 'COFF'");
  require_error(model, "m.off", with_line(kSquareOff, 1, "PLY"), 1, "expected the header 'OFF', found 'PLY'");
  require_error(model, "m.off", std::string(kSquareOff) + "3 0 1 2\n", 12, "unexpected text '3' after the last face");
  // Truncated: in the faces, within a face, and in the vertices.
  const std::string off = kSquareOff;
  require_error(model, "m.off", off.substr(0, off.find("3 2 3 4")), 9,
                "unexpected end of file in section 'faces' (read 2 of 4 records)");
  require_error(model, "m.off", off.substr(0, off.find("3 2 3 4") + 3), 10,
                "unexpected end of file in section 'faces' (read 2 of 4 records)");
  require_error(model, "m.off", off.substr(0, off.find("0 1 0")), 5,
                "unexpected end of file in section 'vertices' (read 3 of 5 records)");
  require_error(model, "m.off", "", 1, "empty file");
}

TEST_CASE("read_mesh: unknown formats and unreadable files", "[io][read_mesh]") {
  const Model model = model_from(kSquareMpc);
  const TempDir dir;
  try {
    read_mesh(dir.write("mesh.stl", "solid"), model);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.line() == 0);
    CHECK(e.problem().find("unknown mesh format '.stl'") != std::string::npos);
  }
  CHECK_THROWS_AS(read_mesh(dir.at("missing.obj"), model), IoError);
  CHECK_THROWS_WITH(read_mesh(dir.at("missing.obj"), model), Catch::Contains("missing.obj"));
}
