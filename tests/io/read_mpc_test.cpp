#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/model.h>

#include "io/text_scanner.h"

using namespace sdmesh;

namespace {

// The example of the MPC 1 spec, one record per line (line numbers in comments).
const char* const kExample =
    "mpc 1\n"          // 1
    "points 5\n"       // 2
    "0 0 0 -1\n"       // 3
    "1 0 0 -1\n"       // 4
    "1 1 0 -1\n"       // 5
    "0 1 0 -1\n"       // 6
    "0.5 0.4 0 0\n"    // 7
    "curves 1\n"       // 8
    "5 0 1 2 3 0\n"    // 9
    "patches 1\n"      // 10
    "7 1  1 1\n";      // 11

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

// kExample with line n (1-based) replaced.
std::string with_line(long n, const std::string& replacement, const char* base = kExample) {
  std::vector<std::string> lines = split_lines(base);
  lines.at(static_cast<std::size_t>(n - 1)) = replacement;
  return join_lines(lines);
}

// kExample with lines [first, last] (1-based) removed.
std::string without_lines(long first, long last, const char* base = kExample) {
  std::vector<std::string> lines = split_lines(base);
  lines.erase(lines.begin() + (first - 1), lines.begin() + last);
  return join_lines(lines);
}

// Reads text (and runs check_model when check) and requires an InputError at
// line with fragment in its message.
void require_error(const std::string& text, long line, const std::string& fragment,
                   bool check = false) {
  CAPTURE(text);
  try {
    const Model m = read_mpc_string(text, "t.mpc");
    if (check) check_model(m);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CAPTURE(e.what());
    CHECK(e.file() == "t.mpc");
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

std::string temp_dir() {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl = std::string(base && *base ? base : "/tmp") + "/sdmesh_mpc_test.XXXXXX";
  REQUIRE(::mkdtemp(&tmpl[0]) != nullptr);
  return tmpl;
}

}  // namespace

TEST_CASE("read_mpc reads the example of the spec", "[io][mpc]") {
  const Model m = read_mpc_string(kExample, "example.mpc");
  REQUIRE(m.n_points() == 5);
  CHECK(m.points[4].x == 0.5);
  CHECK(m.points[4].y == 0.4);
  CHECK(m.owner == std::vector<int>{-1, -1, -1, -1, 0});
  REQUIRE(m.curves.size() == 1);
  CHECK(m.curves[0].points == std::vector<std::uint32_t>{0, 1, 2, 3, 0});
  REQUIRE(m.patches.size() == 1);
  CHECK(m.patches[0].tag == 7);
  REQUIRE(m.patches[0].loops.size() == 1);
  REQUIRE(m.patches[0].loops[0].curves.size() == 1);
  CHECK(m.patches[0].loops[0].curves[0].curve == 0);
  CHECK_FALSE(m.patches[0].loops[0].curves[0].reversed);
  CHECK(m.source.file == "example.mpc");
  CHECK(m.source.point_line == std::vector<long>{3, 4, 5, 6, 7});
  CHECK(m.source.curve_line == std::vector<long>{9});
  CHECK(m.source.patch_line == std::vector<long>{11});
  CHECK_NOTHROW(check_model(m));
  CHECK(is_plane(m));
  CHECK(patch_loops(m, 0) == std::vector<std::vector<std::uint32_t>>{{0, 1, 2, 3}});
  CHECK(interior_points(m) == std::vector<std::vector<std::uint32_t>>{{4}});
}

TEST_CASE("read_mpc accepts comments, blank lines, CRLF, signs and records across lines",
          "[io][mpc]") {
  const std::string text =
      "# leading comment\r\n"
      "\r\n"
      "mpc 1 # magic\r\n"
      "points 5\r\n"
      "0 0 0 -1   0x1 0 0 -1\r\n"  // not a hex number: see below
      "1 1 0 -1\n";
  // "0x1" must be rejected, not read as 0 with trailing garbage.
  require_error(text, 5, "expected a coordinate, found '0x1'");

  const std::string ok =
      "# leading comment\r\n"
      "\r\n"
      "mpc 1 # magic\r\n"
      "points\t5\r\n"
      "0 0 0 -1   1 0 0 -1\r\n"
      "+1 1e0 -0 -1\r\n"
      "0\n1\n0\n-1#comment glued to a token\n"
      ".5 4E-1 0 +0\n"
      "curves 1 5 0 1 2 3 0 patches 1\n"
      "7 1 1 +1   # trailing comment without newline";
  const Model m = read_mpc_string(ok, "ok.mpc");
  REQUIRE(m.n_points() == 5);
  CHECK(m.points[2].x == 1);
  CHECK(std::signbit(m.points[2].z));
  CHECK(m.points[4].y == 0.4);
  CHECK(m.owner[4] == 0);
  CHECK(m.source.point_line == std::vector<long>{5, 5, 6, 7, 11});
  CHECK(m.source.curve_line == std::vector<long>{12});
  CHECK(m.source.patch_line == std::vector<long>{13});
  CHECK_NOTHROW(check_model(m));
}

TEST_CASE("read_mpc reads a domain with two holes and a two-patch seam", "[io][mpc]") {
  // Outer square [0,6]x[0,3] split by a seam x = 3 into two patches; each half
  // has a square hole.
  const std::string text = R"(mpc 1
points 14
0 0 0 -1
3 0 0 -1
6 0 0 -1
6 3 0 -1
3 3 0 -1
0 3 0 -1
1 1 0 -1
2 1 0 -1
2 2 0 -1
1 2 0 -1
4 1 0 -1
5 1 0 -1
5 2 0 -1
4 2 0 -1
curves 5
4 4 5 0 1
2 1 4
4 1 2 3 4
5 6 9 8 7 6
5 10 13 12 11 10
patches 2
1 2  2 1 2  1 4
2 2  2 3 -2  1 5
)";
  const Model m = read_mpc_string(text, "seam.mpc");
  REQUIRE_NOTHROW(check_model(m));
  REQUIRE(m.patches.size() == 2);
  CHECK(m.patches[1].tag == 2);
  for (std::size_t p = 0; p < 2; ++p) {
    const auto loops = patch_loops(m, p);
    REQUIRE(loops.size() == 2);
    CHECK(signed_area(m, loops[0]) == Approx(9));
    CHECK(signed_area(m, loops[1]) == Approx(-1));
  }
  CHECK(patch_loops(m, 1)[0] == std::vector<std::uint32_t>{1, 2, 3, 4});
}

TEST_CASE("read_mpc reports bad headers and sections with their lines", "[io][mpc]") {
  require_error("", 1, "empty file");
  require_error("# only a comment\n\n", 1, "empty file");
  require_error("mpx 1\n", 1, "expected the magic 'mpc 1', found 'mpx'");
  require_error(with_line(1, "mpc 2"), 1, "unsupported MPC version '2'");
  require_error("mpc", 1, "unexpected end of file, expected the MPC version");
  // A missing section.
  require_error(without_lines(8, 9), 8, "expected section 'curves', found 'patches'");
  require_error(without_lines(8, 11), 7, "unexpected end of file, expected section 'curves'");
  require_error(with_line(2, "point 5"), 2, "expected section 'points', found 'point'");
  // Bad counts.
  require_error(with_line(2, "points -1"), 2, "negative count (-1)");
  require_error(with_line(2, "points 99999999999"), 2, "more than the rest of the file can hold");
  require_error(with_line(2, "points 99999999999999999999"), 2, "out of range");
  require_error(with_line(2, "points five"), 2, "found 'five'");
  require_error(with_line(8, "curves 1000"), 8, "more than the rest of the file can hold");
}

TEST_CASE("read_mpc reports wrong record counts both ways", "[io][mpc]") {
  // Fewer records than declared.
  require_error(with_line(2, "points 6"), 8, "section 'points' has only 5 of the declared 6");
  require_error(with_line(8, "curves 2"), 10, "section 'curves' has only 1 of the declared 2");
  require_error(with_line(10, "patches 2"), 11,
                "unexpected end of file in section 'patches' (read 1 of 2 records)");
  require_error(with_line(9, "5 0 1 2 3", without_lines(10, 11).c_str()), 9,
                "unexpected end of file in section 'curves' (read 0 of 1 records)");
  require_error(with_line(9, "5 0 1 2"), 10, "expected a point index, found 'patches'");
  // More records than declared.
  require_error(with_line(2, "points 4"), 7,
                "expected section 'curves', found '0.5' (section 'points' has more than the "
                "declared 4 records)");
  require_error(with_line(8, "curves 0"), 9, "section 'curves' has more than the declared 0");
  require_error(std::string(kExample) + "7 1  1 1\n", 12, "unexpected text '7' after the last record");
  require_error(with_line(11, "7 1  1 1 1"), 11, "unexpected text '1' after the last record");
}

TEST_CASE("read_mpc reports bad numbers with their lines", "[io][mpc]") {
  require_error(with_line(4, "inf 0 0 -1"), 4, "coordinate is not finite: 'inf'");
  require_error(with_line(4, "1 nan 0 -1"), 4, "coordinate is not finite: 'nan'");
  require_error(with_line(4, "1 0 -infinity -1"), 4, "coordinate is not finite");
  require_error(with_line(4, "1e999 0 0 -1"), 4, "coordinate is out of range: '1e999'");
  require_error(with_line(5, "1 abc 0 -1"), 5, "expected a coordinate, found 'abc'");
  require_error(with_line(5, "1.5x 1 0 -1"), 5, "expected a coordinate, found '1.5x'");
  require_error(with_line(5, "1 1 ++0 -1"), 5, "expected a coordinate, found '++0'");
  require_error(with_line(7, "0.5 0.4 0 0.0"), 7, "expected an owner, found '0.0'");
  require_error(with_line(9, "5 0 1 2.0 3 0"), 9, "expected a point index, found '2.0'");
  require_error(with_line(9, "5.0 0 1 2 3 0"), 9, "expected a curve point count, found '5.0'");
  require_error(with_line(11, "x 1  1 1"), 11, "expected a patch tag, found 'x'");
  require_error(with_line(11, "99999999999 1  1 1"), 11, "patch tag 99999999999 is out of range");
}

TEST_CASE("read_mpc reports bad indices with their lines", "[io][mpc]") {
  require_error(with_line(9, "5 0 1 2 3 5"), 9, "point index 5 is out of range (5 points)");
  require_error(with_line(9, "5 0 1 -2 3 0"), 9, "point index -2 is negative");
  require_error(with_line(9, "1 0"), 9, "a curve needs at least 2 points (found 1)");
  require_error(with_line(9, "-3 0 1 2"), 9, "curve point count is negative");
  require_error(with_line(9, "4000000000 0 1"), 9, "more than the rest of the file can hold");
  require_error(with_line(11, "7 0"), 11, "L = 0 (a patch without boundary) is reserved");
  require_error(with_line(11, "7 -1 1 1"), 11, "loop count is negative");
  require_error(with_line(11, "7 1  0"), 11, "a loop needs at least 1 curve");
  require_error(with_line(11, "7 1  1 0"), 11, "curve reference 0 is not valid");
  require_error(with_line(11, "7 1  1 -2"), 11, "curve reference -2 is out of range (1 curves)");
  require_error(with_line(11, "7 1  1 2"), 11, "curve reference 2 is out of range");
  require_error(with_line(7, "0.5 0.4 0 1"), 7, "owner 1 of point 4 is out of range [-1, 1)");
  require_error(with_line(7, "0.5 0.4 0 -2"), 7, "owner -2 is not valid");
}

TEST_CASE("check_model reports bad loops and owners of read files", "[io][mpc]") {
  // Curves that do not chain: curve 1 ends at 2, curve 2 starts at 3.
  const char* const two_curves =
      "mpc 1\n"         // 1
      "points 5\n"      // 2
      "0 0 0 -1\n"      // 3
      "1 0 0 -1\n"      // 4
      "1 1 0 -1\n"      // 5
      "0 1 0 -1\n"      // 6
      "0.5 0.4 0 0\n"   // 7
      "curves 2\n"      // 8
      "3 0 1 2\n"       // 9
      "3 2 3 0\n"       // 10
      "patches 1\n"     // 11
      "7 1  2 1 2\n";   // 12
  REQUIRE_NOTHROW(check_model(read_mpc_string(two_curves, "t.mpc")));
  require_error(with_line(10, "2 3 0", two_curves), 12,
                "curve +2 starts at point 3 but curve +1 ends at point 2", true);
  require_error(with_line(12, "7 1  2 1 -2", two_curves), 12, "must chain end to start", true);
  // A loop that chains but does not close.
  require_error(with_line(10, "2 2 3", two_curves), 12,
                "patch 0, loop 1 does not close: it starts at point 0 but ends at point 3", true);

  // Curve 1 used by three patches, or twice the same way.
  const char* const three_patches =
      "mpc 1\n"          // 1
      "points 5\n"       // 2
      "0 0 0 -1\n"       // 3
      "1 0 0 -1\n"       // 4
      "1 1 0 -1\n"       // 5
      "0 1 0 -1\n"       // 6
      "0.5 0.4 0 0\n"    // 7
      "curves 1\n"       // 8
      "5 0 1 2 3 0\n"    // 9
      "patches 3\n"      // 10
      "1 1  1 1\n"       // 11
      "2 1  1 -1\n"      // 12
      "3 1  1 1\n";      // 13
  require_error(three_patches, 13, "curve 1 is used a third time (by patch 2)", true);
  // Two patches running their seam the same way is valid (stitch() flips one);
  // one patch running a curve the same way twice is not.
  const std::string head =
      "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\n1 1 0 -1\n0 1 0 -1\n0.5 0.4 0 0\n"
      "curves 1\n5 0 1 2 3 0\npatches 2\n";                         // lines 1-10
  CHECK_NOTHROW(sdmesh::read_mpc_string(head + "1 1  1 1\n2 1  1 1\n", "seam.mpc"));
  require_error((head + "1 2  1 1  1 1\n2 1  1 -1\n").c_str(), 11,
                "curve 1 is used twice in the same direction by patch 0", true);

  // Owners: a curve point with a patch, and an owner -1 point on no curve.
  require_error(with_line(3, "0 0 0 0"), 3, "point 0 lies on curve 1 but has owner 0", true);
  require_error(with_line(7, "0.5 0.4 0 -1"), 7, "point 4 has owner -1 but lies on no curve",
                true);
}

TEST_CASE("TextScanner tracks lines and parses numbers strictly", "[io][scanner]") {
  detail::TextScanner s("a # c\n\n  12 -3.5e2\n+4 # end", "s.txt");
  CHECK(s.peek() == "a");
  CHECK(s.peek_line() == 1);
  CHECK(s.next("a word") == "a");
  CHECK(s.line() == 1);
  CHECK(s.read_integer("an integer") == 12);
  CHECK(s.line() == 3);
  CHECK(s.read_double("a number") == -350);
  CHECK(s.read_integer("an integer") == 4);
  CHECK(s.line() == 4);
  CHECK(s.at_end());
  CHECK(s.peek().empty());
  try {
    s.next("a word");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.line() == 4);
    CHECK(std::string(e.what()) == "s.txt: line 4: unexpected end of file, expected a word");
  }
  CHECK(detail::TextScanner::quote(std::string("a\tb")) == "'a\\x09b'");
  CHECK(detail::TextScanner::quote(std::string(50, 'x')) == "'" + std::string(40, 'x') + "...'");
}

TEST_CASE("read_model reads files and reports bad paths", "[io][mpc]") {
  const std::string data = SDMESH_TEST_DATA;
  const Model m = read_model(data + "/square_hole.mpc");
  REQUIRE(m.n_points() == 13);
  CHECK(m.source.file == data + "/square_hole.mpc");
  REQUIRE(m.patches.size() == 1);
  CHECK(m.patches[0].tag == 5);
  const auto loops = patch_loops(m, 0);
  REQUIRE(loops.size() == 2);
  CHECK(signed_area(m, loops[0]) == 16);
  CHECK(signed_area(m, loops[1]) == -1);
  CHECK(interior_points(m)[0] == std::vector<std::uint32_t>{8, 9, 10, 11, 12});
  CHECK(m.source.point_line[8] == 14);

  CHECK_THROWS_AS(read_model(data + "/no_such_file.mpc"), IoError);
  const std::string dir = temp_dir();
  const std::string as_dir = dir + "/folder.mpc";
  REQUIRE(::mkdir(as_dir.c_str(), 0755) == 0);
  CHECK_THROWS_AS(read_model(as_dir), IoError);
  try {
    read_model(dir + "/model.xyz");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == dir + "/model.xyz");
    CHECK(e.line() == 0);
    CHECK(std::string(e.what()).find("unknown input format '.xyz' (expected .mpc, .poly, .node or .msh)") !=
          std::string::npos);
  }
  // check_model runs: a loop that does not close is reported at its patch line.
  const std::string bad = dir + "/BAD.MPC";
  write_file_atomic(bad, with_line(9, "4 0 1 2 3"));
  try {
    read_model(bad);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.line() == 11);
    CHECK(std::string(e.what()).find("does not close") != std::string::npos);
  }
  ::unlink(bad.c_str());
  ::rmdir(as_dir.c_str());
  ::rmdir(dir.c_str());
}

TEST_CASE("write_mpc round-trips a model", "[io][mpc]") {
  const std::string data = SDMESH_TEST_DATA;
  Model m = read_model(data + "/square_hole.mpc");
  m.points[8].x = 0.1;
  m.points[9].y = 1e-300;
  m.points[10].x = 123456789.123456789;
  m.points[11].y = -0.0;
  m.points[12].x = 1.0 / 3;
  const std::string dir = temp_dir();
  const std::string path = dir + "/out.mpc";
  write_mpc(path, m);
  const Model back = read_model(path);
  REQUIRE(back.n_points() == m.n_points());
  for (std::size_t i = 0; i < m.n_points(); ++i) {
    CHECK(std::memcmp(&back.points[i], &m.points[i], sizeof(Point3)) == 0);
  }
  CHECK(back.owner == m.owner);
  REQUIRE(back.curves.size() == m.curves.size());
  for (std::size_t c = 0; c < m.curves.size(); ++c) CHECK(back.curves[c].points == m.curves[c].points);
  REQUIRE(back.patches.size() == 1);
  CHECK(back.patches[0].tag == 5);
  CHECK(patch_loops(back, 0) == patch_loops(m, 0));
  CHECK(back.source.patch_line == std::vector<long>{21});  // 2 + 13 points + 1 + 3 curves + 1
  ::unlink(path.c_str());
  ::rmdir(dir.c_str());
}

// The points section of a written file (one record per line) is parsed in parallel
// chunks; anything else (here: a comment on the header line, or on one record) is
// read token by token. Both must give the same model, to the bit, with the same
// lines; a bad record deep in a long section is reported at its line either way.
TEST_CASE("read_mpc reads a long points section in parallel exactly as token by token",
          "[io][mpc]") {
  const std::size_t n = 50000;  // several chunks of 16384 lines
  std::string records;
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  char buf[128];
  for (std::size_t i = 0; i < n; ++i) {
    const double x = (next() - 0.5) * 1e3, y = (next() - 0.5) * 1e-3, z = next() * 1e17;
    const char* forms[] = {"%.17g %.17g %.17g %d\n", "%+.6e\t%.17g  %.3f %d\r\n", "%.17g %.17g %.17g\t%d \n"};
    std::snprintf(buf, sizeof buf, forms[i % 3], x, y, z, i % 5 == 0 ? -1 : 0);
    records += buf;
  }
  const std::string tail = "curves 1\n2 0 1\npatches 1\n1 1 1 1\n";
  const std::string head = "mpc 1\npoints " + std::to_string(n);
  const Model plain = read_mpc_string(head + "\n" + records + tail, "plain.mpc");
  const Model tokens = read_mpc_string(head + " # header comment\n" + records + tail, "tokens.mpc");
  std::string commented = records;
  commented.insert(commented.find('\n', records.size() / 2), " # a comment on a record");
  const Model mixed = read_mpc_string(head + "\n" + commented + tail, "mixed.mpc");
  REQUIRE(plain.points.size() == n);
  for (const Model* m : {&tokens, &mixed}) {
    REQUIRE(m->points.size() == n);
    CHECK(m->owner == plain.owner);
    CHECK(m->source.point_line == plain.source.point_line);
    CHECK(std::memcmp(m->points.data(), plain.points.data(), n * sizeof(Point3)) == 0);
  }
  CHECK(plain.source.point_line[n - 1] == static_cast<long>(n + 2));
  REQUIRE(plain.curves.size() == 1);
  CHECK(plain.source.curve_line[0] == static_cast<long>(n + 4));

  // A NaN on record 30000 (line 30003), and a record with a fifth token.
  std::string bad = records;
  std::size_t at = 0;
  for (int k = 0; k < 30000; ++k) at = bad.find('\n', at) + 1;
  bad.insert(at, "nan ");
  try {
    read_mpc_string(head + "\n" + bad + tail, "bad.mpc");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("bad.mpc: line 30003") != std::string::npos);
  }
  std::string five = records;
  five.insert(five.find('\n', at) , " 7");
  CHECK_THROWS_AS(read_mpc_string(head + "\n" + five + tail, "five.mpc"), InputError);
}
