#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include <array>
#include <cstdint>
#include <limits>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/model.h>

#include "io/text_scanner.h"

using namespace sdmesh;

namespace {

// A unit square (surface 1, physical 7) bounded by curves 1..4 with 2 or 3 inner
// line nodes each, 3 surface nodes, two surface triangles and a point element
// (both ignored). The elements of curve 2 are out of order and one is reversed.
const char* const kSquare =
    "$MeshFormat\n"
    "4.1 0 8\n"
    "$EndMeshFormat\n"
    "$PhysicalNames\n"
    "1\n"
    "2 7 \"plate\"\n"
    "$EndPhysicalNames\n"
    "$Entities\n"
    "4 4 1 0\n"
    "1 0 0 0 0\n"
    "2 1 0 0 0\n"
    "3 1 1 0 0\n"
    "4 0 1 0 0\n"
    "1 0 0 0 1 0 0 0 2 1 -2\n"
    "2 1 0 0 1 1 0 0 2 2 -3\n"
    "3 0 1 0 1 1 0 0 2 3 -4\n"
    "4 0 0 0 0 1 0 0 2 4 -1\n"
    "1 0 0 0 1 1 0 1 7 4 1 2 3 4\n"
    "$EndEntities\n"
    "$Nodes\n"
    "9 17 1 17\n"
    "0 1 0 1\n"
    "1\n"
    "0 0 0\n"
    "0 2 0 1\n"
    "2\n"
    "1 0 0\n"
    "0 3 0 1\n"
    "3\n"
    "1 1 0\n"
    "0 4 0 1\n"
    "4\n"
    "0 1 0\n"
    "1 1 0 2\n"
    "5\n"
    "6\n"
    "0.25 0 0\n"
    "0.75 0 0\n"
    "1 2 0 3\n"
    "7\n"
    "8\n"
    "9\n"
    "1 0.25 0\n"
    "1 0.5 0\n"
    "1 0.75 0\n"
    "1 3 0 2\n"
    "10\n"
    "11\n"
    "0.75 1 0\n"
    "0.25 1 0\n"
    "1 4 0 3\n"
    "12\n"
    "13\n"
    "14\n"
    "0 0.75 0\n"
    "0 0.5 0\n"
    "0 0.25 0\n"
    "2 1 0 3\n"
    "15\n"
    "16\n"
    "17\n"
    "0.5 0.5 0\n"
    "0.3 0.4 0\n"
    "0.7 0.6 0\n"
    "$EndNodes\n"
    "$Elements\n"
    "6 17 1 17\n"
    "1 1 1 3\n"
    "1 1 5\n"
    "2 5 6\n"
    "3 6 2\n"
    "1 2 1 4\n"
    "4 8 9\n"
    "5 2 7\n"
    "6 9 3\n"
    "7 8 7\n"
    "1 3 1 3\n"
    "8 3 10\n"
    "9 10 11\n"
    "10 11 4\n"
    "1 4 1 4\n"
    "11 4 12\n"
    "12 12 13\n"
    "13 13 14\n"
    "14 14 1\n"
    "2 1 2 2\n"
    "15 1 5 16\n"
    "16 5 15 16\n"
    "0 1 15 1\n"
    "17 1\n"
    "$EndElements\n";

// A 3 x 3 square (surface 3, no physical tag) with a 1 x 1 square hole; the hole's
// curves run counter-clockwise and the surface uses them reversed.
const char* const kHole =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
    "$Entities\n"
    "8 8 1 0\n"
    "1 0 0 0 0\n2 3 0 0 0\n3 3 3 0 0\n4 0 3 0 0\n"
    "5 1 1 0 0\n6 2 1 0 0\n7 2 2 0 0\n8 1 2 0 0\n"
    "1 0 0 0 3 0 0 0 2 1 -2\n2 3 0 0 3 3 0 0 2 2 -3\n"
    "3 0 3 0 3 3 0 0 2 3 -4\n4 0 0 0 0 3 0 0 2 4 -1\n"
    "5 1 1 0 2 1 0 0 2 5 -6\n6 2 1 0 2 2 0 0 2 6 -7\n"
    "7 1 2 0 2 2 0 0 2 7 -8\n8 1 1 0 1 2 0 0 2 8 -5\n"
    "3 0 0 0 3 3 0 0 8 1 2 3 4 -8 -7 -6 -5\n"
    "$EndEntities\n"
    "$Nodes\n"
    "9 9 1 9\n"
    "0 1 0 1\n1\n0 0 0\n0 2 0 1\n2\n3 0 0\n0 3 0 1\n3\n3 3 0\n0 4 0 1\n4\n0 3 0\n"
    "0 5 0 1\n5\n1 1 0\n0 6 0 1\n6\n2 1 0\n0 7 0 1\n7\n2 2 0\n0 8 0 1\n8\n1 2 0\n"
    "2 3 0 1\n9\n0.5 0.5 0\n"
    "$EndNodes\n"
    "$Elements\n"
    "8 8 1 8\n"
    "1 1 1 1\n1 1 2\n1 2 1 1\n2 2 3\n1 3 1 1\n3 3 4\n1 4 1 1\n4 4 1\n"
    "1 5 1 1\n5 5 6\n1 6 1 1\n6 6 7\n1 7 1 1\n7 7 8\n1 8 1 1\n8 8 5\n"
    "$EndElements\n";

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t b = 0;
  while (b < text.size()) {
    const std::size_t e = text.find('\n', b);
    lines.push_back(text.substr(b, e - b));
    b = e == std::string::npos ? text.size() : e + 1;
  }
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// The 1-based line of the first line equal to content (after line `after`).
long line_of(const std::string& text, const std::string& content, long after = 0) {
  const std::vector<std::string> lines = split_lines(text);
  for (std::size_t i = static_cast<std::size_t>(after); i < lines.size(); ++i) {
    if (lines[i] == content) return static_cast<long>(i) + 1;
  }
  FAIL("line not found: " << content);
  return 0;
}

// kSquare with line n (1-based) replaced; an empty replacement removes it.
std::string with_line(long n, const std::string& replacement, bool remove = false) {
  std::vector<std::string> lines = split_lines(kSquare);
  if (remove) {
    lines.erase(lines.begin() + (n - 1));
  } else {
    lines.at(static_cast<std::size_t>(n - 1)) = replacement;
  }
  return join_lines(lines);
}

void require_error(const std::string& bytes, long line, long offset, const std::string& fragment) {
  try {
    (void)read_msh_string(bytes, "t.msh");
    FAIL("no InputError");
  } catch (const InputError& e) {
    CAPTURE(e.what());
    CHECK(e.file() == "t.msh");
    CHECK(e.line() == line);
    CHECK(e.byte_offset() == offset);
    CHECK(std::string(e.what()).find(fragment) != std::string::npos);
  }
}

// Binary MSH writer for the tests: ints 4 bytes, size_t and doubles 8 bytes.
struct Bin {
  std::string s;
  bool big = false;
  void text(const std::string& t) { s += t; }
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) s += static_cast<char>(b[big ? n - 1 - i : i]);
  }
  void i32(std::int32_t v) { raw(&v, 4); }
  void sz(std::uint64_t v) { raw(&v, 8); }
  void dbl(double v) { raw(&v, 8); }
};

struct NodeBlock {
  int dim, tag;
  std::vector<std::uint64_t> tags;
  std::vector<std::array<double, 3>> xyz;
};

// The model of kSquare in binary (data_size is written as given).
std::string square_binary(bool big = false, const char* data_size = "8") {
  Bin b;
  b.big = big;
  b.text("$MeshFormat\n4.1 1 ");
  b.text(data_size);
  b.text("\n");
  b.i32(1);
  b.text("\n$EndMeshFormat\n$Entities\n");
  b.sz(4); b.sz(4); b.sz(1); b.sz(0);
  const double pts[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    b.i32(i + 1); b.dbl(pts[i][0]); b.dbl(pts[i][1]); b.dbl(0); b.sz(0);
  }
  for (int c = 0; c < 4; ++c) {
    b.i32(c + 1);
    for (int k = 0; k < 6; ++k) b.dbl(0);
    b.sz(0);
    b.sz(2); b.i32(c + 1); b.i32(-((c + 1) % 4 + 1));
  }
  b.i32(1);
  for (int k = 0; k < 6; ++k) b.dbl(0);
  b.sz(1); b.i32(7);
  b.sz(4); b.i32(1); b.i32(2); b.i32(3); b.i32(4);
  b.text("\n$EndEntities\n$Nodes\n");
  const std::vector<NodeBlock> blocks = {
      {0, 1, {1}, {{{0, 0, 0}}}},
      {0, 2, {2}, {{{1, 0, 0}}}},
      {0, 3, {3}, {{{1, 1, 0}}}},
      {0, 4, {4}, {{{0, 1, 0}}}},
      {1, 1, {5, 6}, {{{0.25, 0, 0}}, {{0.75, 0, 0}}}},
      {1, 2, {7, 8, 9}, {{{1, 0.25, 0}}, {{1, 0.5, 0}}, {{1, 0.75, 0}}}},
      {1, 3, {10, 11}, {{{0.75, 1, 0}}, {{0.25, 1, 0}}}},
      {1, 4, {12, 13, 14}, {{{0, 0.75, 0}}, {{0, 0.5, 0}}, {{0, 0.25, 0}}}},
      {2, 1, {15, 16, 17}, {{{0.5, 0.5, 0}}, {{0.3, 0.4, 0}}, {{0.7, 0.6, 0}}}},
  };
  b.sz(blocks.size()); b.sz(17); b.sz(1); b.sz(17);
  for (const NodeBlock& nb : blocks) {
    b.i32(nb.dim); b.i32(nb.tag); b.i32(0); b.sz(nb.tags.size());
    for (const std::uint64_t t : nb.tags) b.sz(t);
    for (const auto& q : nb.xyz) {
      for (const double v : q) b.dbl(v);
    }
  }
  b.text("\n$EndNodes\n$Elements\n");
  struct ElemBlock {
    int dim, tag, type;
    std::vector<std::vector<std::uint64_t>> elems;  // tag, nodes
  };
  const std::vector<ElemBlock> eblocks = {
      {1, 1, 1, {{1, 1, 5}, {2, 5, 6}, {3, 6, 2}}},
      {1, 2, 1, {{4, 8, 9}, {5, 2, 7}, {6, 9, 3}, {7, 8, 7}}},
      {1, 3, 1, {{8, 3, 10}, {9, 10, 11}, {10, 11, 4}}},
      {1, 4, 1, {{11, 4, 12}, {12, 12, 13}, {13, 13, 14}, {14, 14, 1}}},
      {2, 1, 2, {{15, 1, 5, 16}, {16, 5, 15, 16}}},
      {0, 1, 15, {{17, 1}}},
  };
  b.sz(eblocks.size()); b.sz(17); b.sz(1); b.sz(17);
  for (const ElemBlock& eb : eblocks) {
    b.i32(eb.dim); b.i32(eb.tag); b.i32(eb.type); b.sz(eb.elems.size());
    for (const auto& e : eb.elems) {
      for (const std::uint64_t v : e) b.sz(v);
    }
  }
  b.text("\n$EndElements\n");
  return b.s;
}

void check_square(const Model& m) {
  REQUIRE_NOTHROW(check_model(m));
  REQUIRE(m.n_points() == 17);
  for (std::size_t i = 0; i < 17; ++i) CHECK(m.owner[i] == (i < 14 ? -1 : 0));
  CHECK(m.points[4].x == 0.25);
  CHECK(m.points[15].x == 0.3);
  CHECK(m.points[15].y == 0.4);
  REQUIRE(m.curves.size() == 4);
  CHECK(m.curves[0].points == std::vector<std::uint32_t>{0, 4, 5, 1});
  CHECK(m.curves[1].points == std::vector<std::uint32_t>{1, 6, 7, 8, 2});
  CHECK(m.curves[2].points == std::vector<std::uint32_t>{2, 9, 10, 3});
  CHECK(m.curves[3].points == std::vector<std::uint32_t>{3, 11, 12, 13, 0});
  REQUIRE(m.patches.size() == 1);
  CHECK(m.patches[0].tag == 7);
  REQUIRE(m.patches[0].loops.size() == 1);
  const std::vector<CurveRef>& refs = m.patches[0].loops[0].curves;
  REQUIRE(refs.size() == 4);
  for (std::uint32_t c = 0; c < 4; ++c) {
    CHECK(refs[c].curve == c);
    CHECK(!refs[c].reversed);
  }
  const auto loops = patch_loops(m, 0);
  CHECK(loops[0] == std::vector<std::uint32_t>{0, 4, 5, 1, 6, 7, 8, 2, 9, 10, 3, 11, 12, 13});
}

bool same_model(const Model& a, const Model& b) {
  if (a.points.size() != b.points.size() || a.owner != b.owner) return false;
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (a.points[i].x != b.points[i].x || a.points[i].y != b.points[i].y ||
        a.points[i].z != b.points[i].z) {
      return false;
    }
  }
  if (a.curves.size() != b.curves.size() || a.patches.size() != b.patches.size()) return false;
  for (std::size_t c = 0; c < a.curves.size(); ++c) {
    if (a.curves[c].points != b.curves[c].points) return false;
  }
  for (std::size_t p = 0; p < a.patches.size(); ++p) {
    const Patch& x = a.patches[p];
    const Patch& y = b.patches[p];
    if (x.tag != y.tag || x.loops.size() != y.loops.size()) return false;
    for (std::size_t l = 0; l < x.loops.size(); ++l) {
      if (x.loops[l].curves.size() != y.loops[l].curves.size()) return false;
      for (std::size_t j = 0; j < x.loops[l].curves.size(); ++j) {
        if (x.loops[l].curves[j].curve != y.loops[l].curves[j].curve ||
            x.loops[l].curves[j].reversed != y.loops[l].curves[j].reversed) {
          return false;
        }
      }
    }
  }
  return true;
}

}  // namespace

TEST_CASE("read_msh reads an ASCII unit square", "[io][msh]") {
  const Model m = read_msh_string(kSquare, "sq.msh");
  check_square(m);
  CHECK(m.source.file == "sq.msh");
  CHECK(m.source.point_line[14] == line_of(kSquare, "0.5 0.5 0"));
  CHECK(m.source.patch_line[0] == line_of(kSquare, "1 0 0 0 1 1 0 1 7 4 1 2 3 4"));
}

TEST_CASE("read_msh reads the same square in binary, either byte order", "[io][msh]") {
  const Model a = read_msh_string(kSquare, "sq.msh");
  const Model b = read_msh_string(square_binary(), "sq.msh");
  check_square(b);
  CHECK(same_model(a, b));
  const Model c = read_msh_string(square_binary(true), "sq.msh");
  CHECK(same_model(a, c));
}

TEST_CASE("read_msh reads a square with a square hole as two loops", "[io][msh]") {
  const Model m = read_msh_string(kHole, "hole.msh");
  REQUIRE_NOTHROW(check_model(m));
  CHECK(m.n_points() == 9);
  CHECK(m.owner[8] == 0);
  REQUIRE(m.curves.size() == 8);
  CHECK(m.curves[4].points == std::vector<std::uint32_t>{4, 5});
  REQUIRE(m.patches.size() == 1);
  CHECK(m.patches[0].tag == 3);
  REQUIRE(m.patches[0].loops.size() == 2);
  const auto& outer = m.patches[0].loops[0].curves;
  const auto& hole = m.patches[0].loops[1].curves;
  REQUIRE(outer.size() == 4);
  REQUIRE(hole.size() == 4);
  for (std::uint32_t j = 0; j < 4; ++j) {
    CHECK(outer[j].curve == j);
    CHECK(!outer[j].reversed);
    CHECK(hole[j].curve == 7 - j);
    CHECK(hole[j].reversed);
  }
  const auto loops = patch_loops(m, 0);
  CHECK(loops[0] == std::vector<std::uint32_t>{0, 1, 2, 3});
  CHECK(loops[1] == std::vector<std::uint32_t>{4, 7, 6, 5});
}

TEST_CASE("read_msh reports bad ASCII files with their lines", "[io][msh]") {
  SECTION("wrong version") {
    require_error(with_line(2, "4.0 0 8"), 2, -1, "unsupported MSH version '4.0'");
  }
  SECTION("not an MSH file") { require_error("mpc 1\n", 1, -1, "not a Gmsh MSH file"); }
  SECTION("truncated $Nodes") {
    const std::string t = with_line(line_of(kSquare, "0.7 0.6 0"), "", true);
    require_error(t, line_of(t, "$EndNodes"), -1, "truncated");
  }
  SECTION("file cut inside $Nodes") {
    const std::string full = kSquare;
    const std::string t = full.substr(0, full.find("0.7 0.6 0\n"));
    require_error(t, line_of(t, "0.3 0.4 0"), -1, "end of file");
  }
  SECTION("non-numeric token") {
    const long n = line_of(kSquare, "0.5 0.5 0");
    require_error(with_line(n, "0.5 abc 0"), n, -1, "abc");
  }
  SECTION("nan coordinate") {
    const long n = line_of(kSquare, "0.3 0.4 0");
    require_error(with_line(n, "0.3 nan 0"), n, -1, "nan");
  }
  SECTION("unknown entity tag in a node block") {
    const long n = line_of(kSquare, "2 1 0 3");
    require_error(with_line(n, "2 9 0 3"), n, -1, "unknown surface entity 9");
  }
  SECTION("nodes on a volume") {
    const long n = line_of(kSquare, "2 1 0 3");
    require_error(with_line(n, "3 1 0 3"), n, -1, "volume");
  }
  SECTION("curve lines that do not chain") {
    require_error(with_line(line_of(kSquare, "6 9 3"), "6 10 3"), line_of(kSquare, "1 2 1 4"), -1,
                  "do not chain");
  }
  SECTION("node count that does not match") {
    const long n = line_of(kSquare, "9 17 1 17");
    require_error(with_line(n, "9 18 1 18"), n, -1, "declares 18 nodes but its blocks hold 17");
  }
  SECTION("unknown node tag in an element") {
    const long n = line_of(kSquare, "16 5 15 16");
    require_error(with_line(n, "16 5 15 99"), n, -1, "unknown node tag 99");
  }
  SECTION("absurd count") {
    const long n = line_of(kSquare, "9 17 1 17");
    require_error(with_line(n, "9 100000000000 1 17"), n, -1, "more than the rest of the file");
  }
  SECTION("quadratic lines on a curve") {
    const long n = line_of(kSquare, "1 3 1 3");
    require_error(with_line(n, "1 3 8 3"), n, -1, "only 2-node lines");
  }
}

TEST_CASE("read_msh reports bad binary files with their byte offsets", "[io][msh]") {
  SECTION("data size 4") {
    const long at = static_cast<long>(std::strlen("$MeshFormat\n4.1 1 "));
    require_error(square_binary(false, "4"), 0, at, "data size '4'");
  }
  SECTION("truncated") {
    const std::string full = square_binary();
    // Cut inside $Nodes: its first count has only 3 of its 8 bytes.
    const std::size_t cut = full.find("$Nodes\n") + 7 + 3;
    require_error(full.substr(0, cut), 0, static_cast<long>(cut) - 3, "end of file");
  }
  SECTION("truncated last node block fails at its size") {
    const std::string full = square_binary();
    const std::size_t end = full.find("\n$EndNodes");
    // The last block holds 3 nodes (3 tags and 9 doubles after its size field).
    const std::size_t size_at = end - 96 - 8;
    require_error(full.substr(0, end - 13), 0, static_cast<long>(size_at),
                  "more than the rest of the file");
  }
  SECTION("bad endianness check") {
    std::string b = square_binary();
    const std::size_t at = std::strlen("$MeshFormat\n4.1 1 8\n");
    b[at] = 2;
    require_error(b, 0, static_cast<long>(at), "endianness");
  }
  SECTION("absurd node count") {
    std::string b = square_binary();
    const std::size_t at = b.find("$Nodes\n") + 7 + 8;
    const std::uint64_t huge = std::uint64_t{1} << 60;
    std::memcpy(&b[at], &huge, 8);
    require_error(b, 0, static_cast<long>(at), "more than the rest of the file");
  }
  SECTION("non-finite coordinate") {
    std::string b = square_binary();
    // The first node block: dim, tag, parametric (4 bytes each), count, tag (8 each), x.
    const std::size_t at = b.find("$Nodes\n") + 7 + 32 + 12 + 16;
    const double inf = std::numeric_limits<double>::infinity();
    std::memcpy(&b[at], &inf, 8);
    require_error(b, 0, static_cast<long>(at), "not a finite number");
  }
}

TEST_CASE("read_msh reads a closed curve without bounding points", "[io][msh]") {
  const std::string disk =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Entities\n0 1 1 0\n"
      "1 -1 -1 0 1 1 0 0 0\n"
      "1 -1 -1 0 1 1 0 0 1 1\n"
      "$EndEntities\n"
      "$Nodes\n2 5 1 5\n"
      "1 1 0 4\n1\n2\n3\n4\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n"
      "2 1 0 1\n5\n0 0 0\n"
      "$EndNodes\n"
      "$Elements\n1 4 1 4\n1 1 1 4\n1 3 4\n2 1 2\n3 4 1\n4 2 3\n$EndElements\n";
  const Model m = read_msh_string(disk, "disk.msh");
  REQUIRE_NOTHROW(check_model(m));
  REQUIRE(m.curves.size() == 1);
  CHECK(m.curves[0].points.front() == m.curves[0].points.back());
  CHECK(m.curves[0].points.size() == 5);
  // Without bounding points a closed curve starts at its first element's first node.
  CHECK(m.curves[0].points == std::vector<std::uint32_t>{2, 3, 0, 1, 2});
  CHECK(m.patches[0].tag == 1);
  CHECK(m.owner[4] == 0);
}

TEST_CASE("read_model reads .msh files", "[io][msh]") {
  char tmpl[] = "/tmp/sdmesh_msh_test.XXXXXX";
  REQUIRE(::mkdtemp(tmpl) != nullptr);
  const std::string ascii = std::string(tmpl) + "/square.msh";
  const std::string binary = std::string(tmpl) + "/square_bin.MSH";
  write_file_atomic(ascii, kSquare);
  write_file_atomic(binary, square_binary());
  check_square(read_model(ascii));
  check_square(read_model(binary));
  std::remove(ascii.c_str());
  std::remove(binary.c_str());
  ::rmdir(tmpl);
}

TEST_CASE("read_model gives the byte offset of model errors found in binary files", "[io][msh]") {
  // Corpus cases whose problem is found after parsing (check_model, the plane checks).
  const std::string bad = std::string(SDMESH_TEST_DATA) + "/bad/msh-binary/";
  const std::pair<const char*, const char*> cases[] = {
      {"curve-three-uses.msh", "curve 1 is used a third time"},
      {"duplicate-points.msh", "point 11 has the same coordinates as point 10"},
      {"hole-outside.msh", "lies outside its outer loop"},
  };
  for (const auto& [name, fragment] : cases) {
    CAPTURE(name);
    try {
      read_model(bad + name);
      FAIL("no InputError");
    } catch (const InputError& e) {
      CAPTURE(e.what());
      CHECK(e.line() == 0);
      CHECK(e.byte_offset() > 0);
      CHECK(std::string(e.what()).find(": byte " + std::to_string(e.byte_offset()) + ": ") !=
            std::string::npos);
      CHECK(e.problem().find(fragment) != std::string::npos);
    }
  }
  // A valid binary file keeps no byte offsets where later messages would read lines.
  const Model m = read_msh_string(square_binary(), "sq.msh");
  CHECK(m.source.point_line.empty());
  CHECK(m.source.patch_line.empty());
}

TEST_CASE("read_msh says where a binary section really ends when its sizes are wrong", "[io][msh]") {
  const std::string full = square_binary();
  // Drop the last node's coordinates: the blocks claim 24 bytes more than there are.
  const std::size_t end = full.find("\n$EndNodes");
  const std::string cut = full.substr(0, end - 24) + full.substr(end);
  require_error(cut, 0, static_cast<long>(end),
                "is at byte " + std::to_string(end - 24 + 1) + ", so the data of $Nodes is 24 bytes shorter");
  // A node block count one too large: the end marker is read as a block header.
  std::string more = full;
  const std::size_t counts = more.find("$Nodes\n") + 7;
  std::uint64_t n_blocks = 0;
  std::memcpy(&n_blocks, &more[counts], 8);
  ++n_blocks;
  std::memcpy(&more[counts], &n_blocks, 8);
  require_error(more, 0, static_cast<long>(end),
                "found '$EndNodes' where node block " + std::to_string(n_blocks) + " belongs");
}

TEST_CASE("TextScanner::quote caps what it prints, escapes included", "[io]") {
  CHECK(detail::TextScanner::quote("abc") == "'abc'");
  CHECK(detail::TextScanner::quote(std::string(50, 'x')) == "'" + std::string(40, 'x') + "...'");
  // Ten escapes fill the 40 characters.
  CHECK(detail::TextScanner::quote(std::string(20, '\0')) ==
        "'" + [] { std::string s; for (int i = 0; i < 10; ++i) s += "\\x00"; return s; }() + "...'");
}
