#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>

using namespace sdmesh;

namespace {

// The unit square with one interior vertex, 1-based (line numbers in comments).
const char* const kSquare =
    "5 2 0 0\n"      // 1
    "1 0 0\n"        // 2
    "2 1 0\n"        // 3
    "3 1 1\n"        // 4
    "4 0 1\n"        // 5
    "5 0.5 0.5\n"    // 6
    "4 0\n"          // 7
    "1 1 2\n"        // 8
    "2 2 3\n"        // 9
    "3 3 4\n"        // 10
    "4 4 1\n"        // 11
    "0\n";           // 12

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// base with line n (1-based) replaced by replacement (which may hold several lines).
std::string with_line(long n, const std::string& replacement, const std::string& base = kSquare) {
  std::vector<std::string> lines = split_lines(base);
  lines.at(static_cast<std::size_t>(n - 1)) = replacement;
  return join_lines(lines);
}

std::string without_line(long n, const std::string& base = kSquare) {
  std::vector<std::string> lines = split_lines(base);
  lines.erase(lines.begin() + (n - 1));
  return join_lines(lines);
}

void require_error(const std::string& text, long line, const std::string& fragment) {
  CAPTURE(text);
  try {
    read_poly_string(text, "t.poly");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CAPTURE(e.what());
    CHECK(e.file() == "t.poly");
    CHECK(e.line() == line);
    CHECK(std::string(e.what()).find(fragment) != std::string::npos);
  }
}

double signed_area(const Model& m, const std::vector<std::uint32_t>& cycle) {
  double a = 0;
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const Point3& p = m.points[cycle[i]];
    const Point3& q = m.points[cycle[(i + 1) % cycle.size()]];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}

// Signed areas of the loops of patch p, as patch_loops orients them.
std::vector<double> loop_areas(const Model& m, std::size_t p) {
  std::vector<double> areas;
  for (const auto& cycle : patch_loops(m, p)) areas.push_back(signed_area(m, cycle));
  return areas;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("read_poly reads a square with a hole and a hole point", "[io][poly]") {
  const std::string path = std::string(SDMESH_TEST_DATA) + "/square_hole.poly";
  const Model m = read_model(path);
  REQUIRE(m.n_points() == 13);
  CHECK(is_plane(m));
  CHECK(m.source.file == path);
  CHECK(m.source.point_line.front() == 4);
  CHECK(m.source.point_line.back() == 16);
  REQUIRE(m.curves.size() == 2);
  CHECK(m.curves[0].points == std::vector<std::uint32_t>{0, 1, 2, 3, 0});
  CHECK(m.curves[1].points == std::vector<std::uint32_t>{4, 5, 6, 7, 4});
  CHECK(m.source.curve_line == std::vector<long>{19, 23});
  REQUIRE(m.patches.size() == 1);
  CHECK(m.patches[0].tag == 0);
  CHECK(m.source.patch_line == std::vector<long>{19});
  CHECK(loop_areas(m, 0) == std::vector<double>{16, -1});
  CHECK(m.owner == std::vector<int>{-1, -1, -1, -1, -1, -1, -1, -1, 0, 0, 0, 0, 0});
  CHECK(interior_points(m)[0] == std::vector<std::uint32_t>{8, 9, 10, 11, 12});

  // The same domain as square_hole.mpc.
  const Model mpc = read_model(std::string(SDMESH_TEST_DATA) + "/square_hole.mpc");
  REQUIRE(mpc.n_points() == m.n_points());
  for (std::size_t i = 0; i < m.n_points(); ++i) {
    CHECK(mpc.points[i].x == m.points[i].x);
    CHECK(mpc.points[i].y == m.points[i].y);
  }
  CHECK(mpc.owner == m.owner);
  CHECK(loop_areas(mpc, 0) == loop_areas(m, 0));
}

TEST_CASE("read_poly makes an island in a hole its own patch", "[io][poly]") {
  // Outer square [0,10]^2, a hole ring [2,8]^2 with a hole point, an island
  // [4,6]^2 inside the hole whose segments run clockwise. 0-based numbering.
  const std::string text =
      "14 2 0 0\n"                                                       // 1
      "0 0 0\n1 10 0\n2 10 10\n3 0 10\n"                                 // 2-5
      "4 2 2\n5 8 2\n6 8 8\n7 2 8\n"                                     // 6-9
      "8 4 4\n9 6 4\n10 6 6\n11 4 6\n"                                   // 10-13
      "12 1 1\n13 5 5\n"                                                 // 14-15
      "12 0\n"                                                           // 16
      "0 0 1\n1 1 2\n2 2 3\n3 3 0\n"                                     // 17-20
      "4 4 5\n5 5 6\n6 6 7\n7 7 4\n"                                     // 21-24
      "8 8 11\n9 11 10\n10 10 9\n11 9 8\n"                               // 25-28
      "1\n"                                                              // 29
      "0 3 5\n";                                                         // 30
  const Model m = read_poly_string(text, "island.poly");
  REQUIRE_NOTHROW(check_model(m));
  REQUIRE(m.curves.size() == 3);
  CHECK(m.source.curve_line == std::vector<long>{17, 21, 25});
  REQUIRE(m.patches.size() == 2);
  CHECK(m.source.patch_line == std::vector<long>{17, 25});
  // Outer loops counter-clockwise, holes clockwise.
  CHECK(loop_areas(m, 0) == std::vector<double>{100, -36});
  CHECK(loop_areas(m, 1) == std::vector<double>{4});
  CHECK(m.patches[1].loops[0].curves[0].reversed);  // traced clockwise, used reversed
  CHECK(m.owner[12] == 0);
  CHECK(m.owner[13] == 1);
  CHECK(m.source.point_line[13] == 15);
}

TEST_CASE("read_poly makes a loop between two domain regions a seam", "[io][poly]") {
  const std::string text =
      "8 2 0 0\n"
      "0 0 0\n1 4 0\n2 4 4\n3 0 4\n"
      "4 1 1\n5 3 1\n6 3 3\n7 1 3\n"
      "8 0\n"
      "0 0 1\n1 1 2\n2 2 3\n3 3 0\n"
      "4 4 5\n5 5 6\n6 6 7\n7 7 4\n"
      "0\n";
  const Model m = read_poly_string(text, "seam.poly");
  REQUIRE_NOTHROW(check_model(m));
  REQUIRE(m.patches.size() == 2);
  CHECK(loop_areas(m, 0) == std::vector<double>{16, -4});
  CHECK(loop_areas(m, 1) == std::vector<double>{4});
  // The inner curve is used once each way.
  CHECK(m.patches[0].loops[1].curves[0].curve == 1);
  CHECK(m.patches[1].loops[0].curves[0].curve == 1);
  CHECK(m.patches[0].loops[1].curves[0].reversed != m.patches[1].loops[0].curves[0].reversed);
}

TEST_CASE("read_poly reads 1-based numbering, attributes, markers and regions", "[io][poly]") {
  const std::string text =
      "# 1-based, two attributes and a marker per vertex\n"
      "5 2 2 1\n"
      "1 0 0 0.5 -1 1\n"
      "2 1 0 0.25 3 1\n"
      "3 1 1 7 8 1\n"
      "4 0 1 0 0 1\n"
      "5 0.5 0.5 1 1 0\n"
      "4 1\n"
      "1 1 2 5\n"
      "2 2 3 5\n"
      "3 3 4 5\n"
      "4 4 1 5\n"
      "0\n"
      "1\n"
      "1 0.5 0.25 42.9 0.01\n";
  const Model m = read_poly_string(text, "attrs.poly");
  REQUIRE_NOTHROW(check_model(m));
  REQUIRE(m.n_points() == 5);
  CHECK(m.points[2].x == 1);
  CHECK(m.points[2].y == 1);
  CHECK(m.points[2].z == 0);
  CHECK(m.curves[0].points == std::vector<std::uint32_t>{0, 1, 2, 3, 0});
  REQUIRE(m.patches.size() == 1);
  CHECK(m.patches[0].tag == 42);
  CHECK(m.owner[4] == 0);

  // The area constraint may be left out; a region point in no loop changes nothing.
  const Model n = read_poly_string(with_line(12, "0\n2\n1 0.5 0.25 -3\n2 9 9 5 1"), "r.poly");
  CHECK(n.patches.at(0).tag == -3);
}

TEST_CASE("read_poly reports bad input with its line", "[io][poly]") {
  require_error("", 1, "empty file");
  require_error(with_line(1, "0 2 0 0"), 1, "vertices in a separate .node file are not supported");
  require_error(with_line(1, "5 3 0 0"), 1, "dimension is 3");
  require_error(with_line(1, "5 2 0 2"), 1, "the number of boundary markers must be 0 or 1");
  require_error(with_line(1, "99999 2 0 0"), 1, "more than the rest of the file can hold");
  require_error(with_line(1, "-5 2 0 0"), 1, "number of vertices is negative");
  require_error("5 2 0 0\n1 0 0\n2 1 0\n", 3,
                "unexpected end of file in section 'vertices' (read 2 of 5 records)");
  require_error(with_line(3, "2 1 abc"), 3, "expected a coordinate, found 'abc'");
  require_error(with_line(3, "2 1 inf"), 3, "coordinate is not finite");
  // Numbering: from 0 or 1, then consecutive.
  require_error(with_line(2, "2 0 0"), 2, "the first vertex is numbered 2");
  require_error(with_line(4, "4 1 1"), 4, "vertex number 4 is not consecutive (expected 3)");
  // Segments.
  require_error(with_line(7, "0 0"), 7, "the file has no segments");
  require_error(with_line(9, "2 2 2"), 9, "segment 2 has zero length (both ends are vertex 2)");
  require_error(with_line(9, "2 2 6"), 9,
                "segment endpoint 6 is not a vertex (vertices are numbered 1 to 5)");
  require_error(with_line(9, "2 0 3"), 9, "segment endpoint 0 is not a vertex");
  require_error(with_line(7, "5 0", with_line(11, "4 4 1\n5 2 1")), 12,
                "segment 5 duplicates segment 1");
  // An open chain is a constraint of the region around it: with no loop there is
  // none (Triangle's -c is not built); loops meeting at a vertex, reported there.
  require_error(without_line(11, with_line(7, "3 0")), 8,
                "segment 1 lies outside the domain (it ends inside no region that is meshed)");
  // A diagonal: three segments at vertices 1 and 3, two regions (the point on the
  // diagonal is then the mesher's error: it lies on a boundary segment).
  CHECK(read_poly_string(with_line(7, "5 0", with_line(11, "4 4 1\n5 1 3")), "t.poly").patches.size() == 2);
  // Holes.
  require_error(without_line(12), 11, "unexpected end of file, expected the number of holes");
  require_error(with_line(12, "1\n1 5 5"), 13, "hole 1 lies outside every segment loop");
  require_error(with_line(12, "1\n1 0.5 0.25"), 8, "bounds no part of the domain");
  require_error(with_line(6, "5 2 2"), 6,
                "vertex 5 lies outside the domain; every point must become a mesh vertex");
  require_error(with_line(12, "0\n0\nfoo"), 14, "unexpected text 'foo' after the last section");
  require_error("3 2 0 0\n0 0 0\n1 1 1\n2 2 2\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n", 6,
                "encloses no area");
}

TEST_CASE("read_poly reports a vertex in a hole", "[io][poly]") {
  const std::string path = std::string(SDMESH_TEST_DATA) + "/square_hole.poly";
  const std::string text = read_text(path);
  REQUIRE_NOTHROW(read_poly_string(text, "t.poly"));
  require_error(with_line(16, "13 2 2.2 0", text), 16,
                "vertex 13 lies in a hole; every point must become a mesh vertex");
  // A missing hole point leaves the hole as a second patch, which is valid.
  const Model m = read_poly_string(with_line(28, "0", without_line(29, text)), "t.poly");
  CHECK(m.patches.size() == 2);
}

TEST_CASE("read_poly numbers segments consecutively and names a wrong count", "[io][poly]") {
  require_error(with_line(8, "2 1 2"), 8, "the first segment is numbered 2; numbering must start at 0 or 1");
  require_error(with_line(10, "4 3 4"), 10, "segment number 4 is not consecutive (expected 3)");
  // One segment too many declared: the hole count is read as a segment number.
  require_error(with_line(7, "5 0"), 12, "segment number 0 is not consecutive (expected 5); line 7 declares 5 segments");
  // One vertex too many declared: the segment header is read as a vertex.
  require_error(with_line(1, "6 2 0 0"), 7, "vertex number 4 is not consecutive (expected 6); line 1 declares 6 vertices");
  // One vertex too few: the last vertex is read as the segment header.
  require_error(with_line(1, "4 2 0 0", with_line(6, "5 3 0")), 6,
                "the number of segment markers must be 0 or 1, found 3 (line 1 declares 4 vertices");
  // 0-based segments are fine.
  CHECK_NOTHROW(read_poly_string(with_line(8, "0 1 2", with_line(9, "1 2 3", with_line(10, "2 3 4",
                                 with_line(11, "3 4 1")))), "t.poly"));
}

TEST_CASE("read_poly reports a free vertex on the boundary", "[io][poly]") {
  require_error(with_line(6, "5 1 0.5"), 6, "vertex 5 lies on segment 2; a vertex on the boundary must be an end");
  require_error(with_line(6, "5 1 1"), 6, "vertex 5 has the same coordinates as vertex 3, an end of a segment");
}

TEST_CASE(".poly: open chains of segments are constraints inside their region", "[io][poly][embedded]") {
  // A square with a mouth (an open chain of two segments), two eyes (one segment
  // each) and a nose (three segments meeting at one vertex), one interior point.
  const std::string text =
      "16 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n5 3 3\n6 5 2.5\n7 7 3\n8 3 7\n9 3.5 7.5\n"
      "10 6.5 7\n11 7 7.5\n12 5 5\n13 5 6\n14 4.4 4.6\n15 5.6 4.6\n16 1 1\n"
      "11 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 8 9\n8 10 11\n9 12 13\n10 12 14\n11 12 15\n0\n";
  const Model m = read_poly_string(text, "face.poly");
  REQUIRE(m.patches.size() == 1);
  // The mouth one curve, each eye one, the nose three (they meet at vertex 12).
  CHECK(m.patches[0].embedded.size() == 6);
  const MeshResult r = mesh(m);
  const ValidationReport v = validate(m, r);
  CHECK(v.ok());
  CHECK(v.n_missing_constraints == 0);
  // As Triangle counts them: 2n - b - 2 for n points, b of them on the boundary.
  CHECK(r.triangles.size() == 2 * 16 - 4 - 2);
  // A chain in a hole is refused.
  const std::string in_hole =
      "10 2 0 0\n1 0 0\n2 10 0\n3 10 10\n4 0 10\n5 4 4\n6 6 4\n7 6 6\n8 4 6\n9 4.5 5\n10 5.5 5\n"
      "9 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 7 8\n8 8 5\n9 9 10\n1\n1 5 4.5\n";
  try {
    mesh(read_poly_string(in_hole, "hole.poly"));
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("segment 9 lies in a hole") != std::string::npos);
  }
}

TEST_CASE(".poly: loops that meet at vertices split the domain into regions, one patch each",
          "[io][poly][junction]") {
  // A square split at x = 5 (three segments at (5, 0) and at (5, 10)), a triangular
  // hole in the left part, an inner square in the right part split by its diagonal
  // (a component with junctions of its own, inside a face of the outer one), a
  // crack of two segments in the left part; regional attributes 11 and 22.
  const std::string text = "# square 0..10 split at x=5 (junctions at (5,0), (5,10)); a triangular hole in the\n# left part; an inner square 6..9 x 6..9 in the right part split by a diagonal\n# (its own junctions); a crack in the left part; interior points\n22 2 0 0\n1 0 0\n2 5 0\n3 10 0\n4 10 10\n5 5 10\n6 0 10\n7 1 1\n8 3 1\n9 2 3\n10 6 6\n11 9 6\n12 9 9\n13 6 9\n14 1 6\n15 3 7\n16 2.5 8\n17 7 3\n18 8 2\n19 4 4\n20 7.5 5\n21 2 5\n22 8.2 7.1\n17 0\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 6\n6 6 1\n7 2 5\n8 7 8\n9 8 9\n10 9 7\n11 10 11\n12 11 12\n13 12 13\n14 13 10\n15 10 12\n16 14 15\n17 15 16\n1\n1 2 2\n2\n1 1 5 11\n2 8 1 22\n";
  const Model m = read_poly_string(text, "regions.poly");
  REQUIRE(m.patches.size() == 4);
  std::multiset<int> tags;
  for (const Patch& p : m.patches) tags.insert(p.tag);
  CHECK(tags == std::multiset<int>{0, 0, 11, 22});
  const MeshResult r = mesh(m);
  const ValidationReport v = validate(m, r);
  CHECK(v.ok());
  // Triangle's count for a domain with n points, b on its boundary (outer 6, hole
  // 3; the seams are inside) and h = 1 hole: 2n - b + 2h - 2.
  CHECK(r.triangles.size() == 2 * 22 - 9 + 2 - 2);
  CHECK(v.area_mesh == Approx(98));
  // Every segment is an edge of the mesh.
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& t : r.triangles)
    for (int k = 0; k < 3; ++k) edges.insert({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
  for (const Curve& c : m.curves)
    for (std::size_t k = 0; k + 1 < c.points.size(); ++k)
      CHECK(edges.count({std::min(c.points[k], c.points[k + 1]), std::max(c.points[k], c.points[k + 1])}));
}

TEST_CASE(".node files and --convex-hull mesh the convex hull of the vertices", "[io][poly][hull]") {
  // Nine vertices: a hull of five (one of them on a side, (2, 0)), four inside.
  const std::string node = "9 2 0 0\n1 0 0\n2 2 0\n3 4 0\n4 5 3\n5 1 4\n6 2 1\n7 3 2\n8 1.5 2.5\n9 3.5 1\n";
  const Model hull = read_node_string(node, "pts.node");
  REQUIRE(hull.patches.size() == 1);
  const MeshResult r = mesh(hull);
  CHECK(validate(hull, r).ok());
  CHECK(r.triangles.size() == 2 * 9 - 5 - 2);
  // Text after the vertices is no .node file.
  CHECK_THROWS_AS(read_node_string(node + "1 0\n1 1 2\n", "pts.node"), InputError);
  // Collinear vertices enclose nothing.
  CHECK_THROWS_AS(mesh(read_node_string("3 2 0 0\n1 0 0\n2 1 1\n3 2 2\n", "line.node")), InputError);

  // A square's corners, a segment inside and a triangle loop holding a hole seed:
  // without -c the segments enclose nothing to mesh; with it the hull is the
  // domain, the segment a constraint, the triangle a hole.
  const std::string poly =
      "9 2 0 0\n1 0 0\n2 6 0\n3 6 6\n4 0 6\n5 1 1\n6 2 2\n7 3 3\n8 5 3\n9 4 5\n"
      "4 0\n1 5 6\n2 7 8\n3 8 9\n4 9 7\n1\n1 4 3.6\n";
  CHECK_THROWS_AS(read_poly_string(poly, "c.poly"), InputError);
  ReadOptions options;
  options.convex_hull = true;
  const Model m = read_poly_string(poly, "c.poly", options);
  const MeshResult rc = mesh(m);
  const ValidationReport v = validate(m, rc);
  CHECK(v.ok());
  CHECK(v.n_missing_constraints == 0);
  // 2n - b + 2h - 2: the hull's 4 corners and the hole's 3 vertices on the boundary.
  CHECK(rc.triangles.size() == 2 * 9 - 7 + 2 - 2);
  CHECK(v.area_mesh == Approx(36 - 2));
}
