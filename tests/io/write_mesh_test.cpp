#include <catch2/catch.hpp>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include <tbb/task_arena.h>

#include "io/write_file_atomic.h"

using namespace sdmesh;

namespace {

std::string temp_dir() {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl = std::string(base && *base ? base : "/tmp") + "/sdmesh_write_test.XXXXXX";
  REQUIRE(::mkdtemp(&tmpl[0]) != nullptr);
  return tmpl;
}

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") names.push_back(n);
    }
    ::closedir(d);
  }
  return names;
}

void remove_dir(const std::string& dir) {
  for (const std::string& n : list_dir(dir)) {
    const std::string p = dir + "/" + n;
    if (::unlink(p.c_str()) != 0) ::rmdir(p.c_str());
  }
  ::rmdir(dir.c_str());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Three points with awkward coordinates and one triangle.
void awkward_mesh(Model& m, MeshResult& r) {
  m.points = {{0.1, 1e-300, 123456789.123456789},
              {-0.0, 5e-324, -std::numeric_limits<double>::max()},
              {1.0 / 3, 2.0 / 3, 1e22}};
  m.owner = {-1, -1, -1};
  m.curves = {Curve{{0, 1, 2, 0}}};
  m.patches = {Patch{3, {Loop{{CurveRef{0, false}}}}, {}}};
  r.triangles = {{0, 1, 2}};
  r.triangle_patch = {0};
}

// Parses the numbers after the first word of each line starting with prefix.
std::vector<std::vector<std::string>> lines_with(const std::string& text, const std::string& word) {
  std::vector<std::vector<std::string>> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string first;
    ls >> first;
    if (first != word) continue;
    std::vector<std::string> fields;
    for (std::string f; ls >> f;) fields.push_back(f);
    result.push_back(fields);
  }
  return result;
}

void check_points(const Model& m, const std::vector<std::vector<std::string>>& rows) {
  REQUIRE(rows.size() == m.n_points());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    REQUIRE(rows[i].size() == 3);
    const double c[3] = {m.points[i].x, m.points[i].y, m.points[i].z};
    for (int k = 0; k < 3; ++k) {
      CAPTURE(i, k, rows[i][k]);
      CHECK(same_bits(std::strtod(rows[i][k].c_str(), nullptr), c[k]));
    }
  }
}

}  // namespace

TEST_CASE("write_mesh writes OBJ whose coordinates read back bit for bit", "[io][write]") {
  Model m;
  MeshResult r;
  awkward_mesh(m, r);
  const std::string dir = temp_dir();
  const std::string path = dir + "/mesh.obj";
  write_mesh(path, m, r);
  const std::string text = read_text(path);
  check_points(m, lines_with(text, "v"));
  CHECK(lines_with(text, "f") == std::vector<std::vector<std::string>>{{"1", "2", "3"}});
  CHECK(text.find("v 0.1 1e-300 123456789.12345679\n") != std::string::npos);
  CHECK(text.find("v -0 5e-324 ") != std::string::npos);
  CHECK(list_dir(dir) == std::vector<std::string>{"mesh.obj"});
  remove_dir(dir);
}

TEST_CASE("write_mesh writes OFF, and extensions are case-insensitive", "[io][write]") {
  Model m;
  MeshResult r;
  awkward_mesh(m, r);
  const std::string dir = temp_dir();
  const std::string path = dir + "/mesh.OFF";
  write_mesh(path, m, r);
  const std::string text = read_text(path);
  REQUIRE(text.substr(0, 10) == "OFF\n3 1 0\n");
  std::istringstream in(text.substr(10));
  std::vector<std::vector<std::string>> rows(3, std::vector<std::string>(3));
  for (auto& row : rows) {
    for (std::string& f : row) in >> f;
  }
  check_points(m, rows);
  CHECK(text.size() > 18);
  CHECK(text.substr(text.size() - 8) == "3 0 1 2\n");

  // Every point is written, even one in no triangle; an .Obj file too.
  m.points.push_back({7, 8, 9});
  m.owner.push_back(0);
  write_mesh(dir + "/more.Obj", m, r);
  CHECK(lines_with(read_text(dir + "/more.Obj"), "v").size() == 4);
  remove_dir(dir);
}

TEST_CASE("write_mesh rejects unknown formats and bad triangles", "[io][write]") {
  Model m;
  MeshResult r;
  awkward_mesh(m, r);
  const std::string dir = temp_dir();
  for (const std::string name : {"/mesh.xyz", "/mesh", "/.obj", "/mesh.stl.gz"}) {
    try {
      write_mesh(dir + name, m, r);
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(e.file() == dir + name);
      CHECK(e.line() == 0);
      const std::string what = e.what();
      CHECK(what.find("unknown output format") != std::string::npos);
      for (const char* ext : {".obj", ".off", ".ply", ".stl", ".msh", ".vtk"}) {
        CAPTURE(ext);
        CHECK(what.find(ext) != std::string::npos);
      }
    }
  }
  r.triangles[0][2] = 3;
  CHECK_THROWS_WITH(write_mesh(dir + "/bad.obj", m, r),
                    Catch::Contains("triangle 0 refers to point 3"));
  CHECK(list_dir(dir).empty());
  remove_dir(dir);
}

TEST_CASE("write_file_atomic replaces files and fails cleanly", "[io][write]") {
  const std::string dir = temp_dir();
  const std::string path = dir + "/out.txt";
  write_file_atomic(path, "first");
  write_file_atomic(path, "second, longer");
  CHECK(read_text(path) == "second, longer");
  write_file_atomic(path, "");
  CHECK(read_text(path).empty());
  CHECK(list_dir(dir) == std::vector<std::string>{"out.txt"});

  // A missing directory: IoError, nothing created.
  const std::string missing = dir + "/no/such/dir";
  CHECK_THROWS_AS(write_file_atomic(missing + "/x.obj", "x"), IoError);
  Model m;
  MeshResult r;
  awkward_mesh(m, r);
  CHECK_THROWS_AS(write_mesh(dir + "/nope/mesh.obj", m, r), IoError);
  CHECK_THROWS_AS(write_mpc(dir + "/nope/model.mpc", m), IoError);
  CHECK(list_dir(dir) == std::vector<std::string>{"out.txt"});

  // The target is a directory: the rename fails and the temporary is removed.
  const std::string sub = dir + "/sub.obj";
  REQUIRE(::mkdir(sub.c_str(), 0755) == 0);
  CHECK_THROWS_AS(write_mesh(sub, m, r), IoError);
  auto names = list_dir(dir);
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"out.txt", "sub.obj"});

  // A read-only directory (root may write anyway, so only checked for others).
  const std::string ro = dir + "/ro";
  REQUIRE(::mkdir(ro.c_str(), 0555) == 0);
  if (::geteuid() != 0) {
    CHECK_THROWS_AS(write_file_atomic(ro + "/x.txt", "x"), IoError);
    CHECK(list_dir(ro).empty());
  }
  ::chmod(ro.c_str(), 0755);
  remove_dir(dir);
}

TEST_CASE("writing to a full device throws IoError", "[io][write]") {
  struct stat st {};
  if (::stat("/dev/full", &st) != 0 || !S_ISCHR(st.st_mode)) return;
  // A device is written in place (never replaced by a rename), and every write
  // is checked: /dev/full accepts the open and fails the write.
  CHECK_THROWS_AS(write_file_atomic("/dev/full", "some text"), IoError);
  CHECK_THROWS_WITH(write_file_atomic("/dev/full", std::string(3 << 20, 'x')),
                    Catch::Contains("/dev/full: cannot write: No space left on device"));
  {
    detail::AtomicFile file("/dev/full");
    detail::TextWriter out(file);
    for (int i = 0; i < 1000; ++i) out.put_double(0.1 * i);
    CHECK_THROWS_AS(out.flush(), IoError);
    CHECK_THROWS_AS(file.commit(), IoError);  // closed after the failure
  }
  REQUIRE(::stat("/dev/full", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
  // Writing nothing succeeds even there.
  CHECK_NOTHROW(write_file_atomic("/dev/full", ""));
}

TEST_CASE("AtomicFile removes its temporary unless committed", "[io][write]") {
  const std::string dir = temp_dir();
  const std::string path = dir + "/a.txt";
  {
    detail::AtomicFile file(path);
    detail::TextWriter out(file);
    out.put("hello ");
    out.put_integer(-42);
    out.put(' ');
    out.put_double(0.1);
    out.flush();
    CHECK(list_dir(dir).size() == 1);  // the temporary
    CHECK(list_dir(dir) != std::vector<std::string>{"a.txt"});
  }
  CHECK(list_dir(dir).empty());
  {
    detail::AtomicFile file(path);
    detail::TextWriter out(file);
    // More than one block, to cross the buffer boundary in put(string_view).
    const std::string line(1000, 'y');
    for (int i = 0; i < 3000; ++i) {
      out.put(line);
      out.put('\n');
    }
    out.flush();
    file.commit();
  }
  CHECK(read_text(path).size() == 3000u * 1001u);
  CHECK(list_dir(dir) == std::vector<std::string>{"a.txt"});
  CHECK(detail::lowercase_extension("/a.b/c.OBJ") == ".obj");
  CHECK(detail::lowercase_extension("/a.b/c").empty());
  CHECK(detail::lowercase_extension("/a/.off").empty());
  remove_dir(dir);
}

TEST_CASE("TextWriter::put_each puts the serial loop's text, in order, at any thread count", "[io][write]") {
  // Items of uneven length (up to a few kilobytes, so a block outgrows its first
  // buffer), around the block and window sizes; into a file and into memory.
  auto item = [](detail::TextWriter& w, std::size_t i) {
    w.put_integer(static_cast<long long>(i));
    w.put(' ');
    w.put_double(1.0 / static_cast<double>(i + 3));
    if (i % 977 == 0) w.put(std::string(3000 + i % 5000, 'z'));
    w.put('\n');
  };
  const std::string dir = temp_dir();
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1023}, std::size_t{1024}, std::size_t{1025},
                        std::size_t{131073}, std::size_t{300000}}) {
    CAPTURE(n);
    std::string expected;
    {
      detail::TextWriter serial;
      for (std::size_t i = 0; i < n; ++i) item(serial, i);
      expected = std::string(serial.text());
    }
    for (int threads : {1, 2, 4}) {
      CAPTURE(threads);
      tbb::task_arena arena(threads);
      std::vector<std::size_t> done;
      std::string in_memory, in_file;
      arena.execute([&] {
        detail::TextWriter w;
        w.put_each(n, item, [&](std::size_t k) { done.push_back(k); });
        in_memory = std::string(w.text());
        detail::AtomicFile file(dir + "/each.txt");
        detail::TextWriter out(file);
        out.put("head\n");
        out.put_each(n, item);
        out.flush();
        file.commit();
      });
      in_file = read_text(dir + "/each.txt");
      CHECK(in_memory == expected);
      CHECK(in_file == "head\n" + expected);
      if (n > 0) {
        CHECK(std::is_sorted(done.begin(), done.end()));
        CHECK(done.back() == n);
        // After each item of a small run, after each block of 1024 of a large one.
        CHECK(done.size() == (n <= 1024 ? n : (n + 1023) / 1024));
      }
    }
  }
  remove_dir(dir);
}

TEST_CASE("write_mpc writes the layout of the spec", "[io][write]") {
  Model m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.4, 0}};
  m.owner = {-1, -1, -1, -1, 0};
  m.curves = {Curve{{0, 1, 2, 3, 0}}};
  m.patches = {Patch{7, {Loop{{CurveRef{0, false}}}}, {}}};
  const std::string dir = temp_dir();
  write_mpc(dir + "/example.mpc", m);
  CHECK(read_text(dir + "/example.mpc") ==
        "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\n1 1 0 -1\n0 1 0 -1\n0.5 0.4 0 0\n"
        "curves 1\n5 0 1 2 3 0\npatches 1\n7 1  1 1\n");
  m.patches[0].loops[0].curves[0].reversed = true;
  m.patches[0].tag = -2;
  write_mpc(dir + "/example.mpc", m);
  CHECK(read_text(dir + "/example.mpc").find("patches 1\n-2 1  1 -1\n") != std::string::npos);
  remove_dir(dir);
}

namespace {

// A unit square (bent a little out of plane) split into two patches, tags 5
// (left half) and 9 (right half); points 1 and 4 are shared, point 6 is in no
// triangle.
void two_patch_mesh(Model& m, MeshResult& r) {
  m.points = {{0, 0, 0},   {0.5, 0, 0.1}, {1, 0, 0},  {1, 1, 0},
              {0.5, 1, 1.0 / 3}, {0, 1, 0}, {0.25, 0.7, -1e-17}};
  m.owner = {-1, -1, -1, -1, -1, -1, 0};
  m.curves = {Curve{{1, 4}}, Curve{{4, 5, 0, 1}}, Curve{{1, 2, 3, 4}}};
  m.patches = {Patch{5, {Loop{{CurveRef{1, false}, CurveRef{0, false}}}}, {}},
               Patch{9, {Loop{{CurveRef{2, false}, CurveRef{0, true}}}}, {}}};
  r.triangles = {{0, 1, 4}, {0, 4, 5}, {1, 2, 3}, {1, 3, 4}};
  r.triangle_patch = {0, 0, 1, 1};
}

const int kTags[4] = {5, 5, 9, 9};

// The whitespace-separated words of text.
std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> w;
  std::istringstream in(text);
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

long to_long(const std::string& s) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  REQUIRE(end != s.c_str());
  REQUIRE(*end == '\0');
  return v;
}

void check_coords(const Point3& p, const std::string& x, const std::string& y,
                  const std::string& z) {
  CAPTURE(x, y, z);
  CHECK(same_bits(std::strtod(x.c_str(), nullptr), p.x));
  CHECK(same_bits(std::strtod(y.c_str(), nullptr), p.y));
  CHECK(same_bits(std::strtod(z.c_str(), nullptr), p.z));
}

}  // namespace

TEST_CASE("write_mesh writes ASCII PLY with a patch tag per face", "[io][write]") {
  Model m;
  MeshResult r;
  two_patch_mesh(m, r);
  const std::string dir = temp_dir();
  write_mesh(dir + "/mesh.Ply", m, r);
  const std::vector<std::string> lines = split_lines(read_text(dir + "/mesh.Ply"));
  const std::vector<std::string> header = {
      "ply", "format ascii 1.0", "comment sdmesh", "element vertex 7", "property double x",
      "property double y", "property double z", "element face 4",
      "property list uchar int vertex_indices", "property int patch", "end_header"};
  REQUIRE(lines.size() == header.size() + 7 + 4);
  CHECK(std::vector<std::string>(lines.begin(), lines.begin() + 11) == header);
  for (std::size_t i = 0; i < 7; ++i) {
    const auto w = words(lines[11 + i]);
    REQUIRE(w.size() == 3);
    check_coords(m.points[i], w[0], w[1], w[2]);
  }
  for (std::size_t t = 0; t < 4; ++t) {
    const auto w = words(lines[18 + t]);
    REQUIRE(w.size() == 5);
    CHECK(to_long(w[0]) == 3);
    for (int k = 0; k < 3; ++k) CHECK(to_long(w[1 + k]) == r.triangles[t][k]);
    CHECK(to_long(w[4]) == kTags[t]);
  }
  CHECK(list_dir(dir) == std::vector<std::string>{"mesh.Ply"});
  remove_dir(dir);
}

TEST_CASE("write_mesh writes ASCII STL with unit facet normals", "[io][write]") {
  Model m;
  MeshResult r;
  two_patch_mesh(m, r);
  r.triangles.push_back({0, 2, 1});  // facing the other way
  r.triangles.push_back({0, 0, 3});  // a truly degenerate one: normal 0 0 0
  r.triangle_patch = {};             // STL does not need patches
  const std::string dir = temp_dir();
  write_mesh(dir + "/mesh.stl", m, r);
  const std::vector<std::string> lines = split_lines(read_text(dir + "/mesh.stl"));
  REQUIRE(lines.size() == 2 + 7 * r.triangles.size());
  CHECK(lines.front() == "solid sdmesh");
  CHECK(lines.back() == "endsolid sdmesh");
  for (std::size_t t = 0; t < r.triangles.size(); ++t) {
    CAPTURE(t);
    const std::size_t at = 1 + 7 * t;
    const auto n = words(lines[at]);
    REQUIRE(n.size() == 5);
    CHECK(n[0] == "facet");
    CHECK(n[1] == "normal");
    const double nx = std::strtod(n[2].c_str(), nullptr);
    const double ny = std::strtod(n[3].c_str(), nullptr);
    const double nz = std::strtod(n[4].c_str(), nullptr);
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (t == 5) {
      CHECK(len == 0);
    } else {
      CHECK(std::fabs(len - 1) < 1e-14);
      // Right-handed with the vertex order.
      const Point3& a = m.points[r.triangles[t][0]];
      const Point3& b = m.points[r.triangles[t][1]];
      const Point3& c = m.points[r.triangles[t][2]];
      const double u[3] = {b.x - a.x, b.y - a.y, b.z - a.z};
      const double v[3] = {c.x - a.x, c.y - a.y, c.z - a.z};
      const double cx = u[1] * v[2] - u[2] * v[1], cy = u[2] * v[0] - u[0] * v[2],
                   cz = u[0] * v[1] - u[1] * v[0];
      CHECK(nx * cx + ny * cy + nz * cz > 0);
    }
    CHECK(words(lines[at + 1]) == std::vector<std::string>{"outer", "loop"});
    for (int k = 0; k < 3; ++k) {
      const auto w = words(lines[at + 2 + k]);
      REQUIRE(w.size() == 4);
      CHECK(w[0] == "vertex");
      check_coords(m.points[r.triangles[t][k]], w[1], w[2], w[3]);
    }
    CHECK(words(lines[at + 5]) == std::vector<std::string>{"endloop"});
    CHECK(words(lines[at + 6]) == std::vector<std::string>{"endfacet"});
  }
  remove_dir(dir);
}

TEST_CASE("write_mesh writes legacy VTK with patch tags as cell data", "[io][write]") {
  Model m;
  MeshResult r;
  two_patch_mesh(m, r);
  const std::string dir = temp_dir();
  write_mesh(dir + "/mesh.VTK", m, r);
  const std::vector<std::string> lines = split_lines(read_text(dir + "/mesh.VTK"));
  REQUIRE(lines.size() == 5 + 7 + 1 + 4 + 1 + 4 + 3 + 4);
  CHECK(lines[0] == "# vtk DataFile Version 3.0");
  CHECK(lines[1] == "sdmesh");
  CHECK(lines[2] == "ASCII");
  CHECK(lines[3] == "DATASET UNSTRUCTURED_GRID");
  CHECK(lines[4] == "POINTS 7 double");
  std::size_t at = 5;
  for (std::size_t i = 0; i < 7; ++i, ++at) {
    const auto w = words(lines[at]);
    REQUIRE(w.size() == 3);
    check_coords(m.points[i], w[0], w[1], w[2]);
  }
  CHECK(lines[at++] == "CELLS 4 16");
  for (std::size_t t = 0; t < 4; ++t, ++at) {
    const auto w = words(lines[at]);
    REQUIRE(w.size() == 4);
    CHECK(to_long(w[0]) == 3);
    for (int k = 0; k < 3; ++k) CHECK(to_long(w[1 + k]) == r.triangles[t][k]);
  }
  CHECK(lines[at++] == "CELL_TYPES 4");
  for (std::size_t t = 0; t < 4; ++t) CHECK(lines[at++] == "5");
  CHECK(lines[at++] == "CELL_DATA 4");
  CHECK(lines[at++] == "SCALARS patch_tag int 1");
  CHECK(lines[at++] == "LOOKUP_TABLE default");
  for (std::size_t t = 0; t < 4; ++t) CHECK(to_long(lines[at++]) == kTags[t]);
  remove_dir(dir);
}

namespace {

// What a small MSH 4.1 reader makes of a file: sections in order, physical
// names, surface entities -> physical tag, nodes, element blocks.
struct Msh {
  std::vector<std::string> sections;
  std::map<long, std::string> physical_names;  // 2D physical tag -> name
  std::map<long, long> surface_physical;        // surface tag -> its physical tag
  std::map<long, std::array<std::string, 3>> nodes;  // node tag -> coordinates
  std::map<long, long> node_entity;             // node tag -> 100 * dim + entity
  std::map<long, std::vector<long>> surface_bounding;  // surface tag -> signed curves
  long n_curves = 0;
  std::vector<std::array<long, 3>> lines;        // curve entity, node, node
  struct Element {
    long tag, entity;
    std::array<long, 3> nodes;
  };
  std::vector<Element> elements;
};

Msh parse_msh(const std::string& text) {
  Msh msh;
  std::istringstream in(text);
  std::string word;
  auto next = [&]() {
    REQUIRE(in >> word);
    return word;
  };
  auto number = [&]() { return to_long(next()); };
  while (in >> word) {
    REQUIRE(word.size() > 1);
    REQUIRE(word[0] == '$');
    const std::string name = word.substr(1);
    msh.sections.push_back(name);
    if (name == "MeshFormat") {
      CHECK(next() == "4.1");
      CHECK(number() == 0);
      CHECK(number() == 8);
    } else if (name == "PhysicalNames") {
      const long n = number();
      for (long i = 0; i < n; ++i) {
        const long dim = number();
        const long tag = number();
        const std::string group = next();
        if (dim == 1) {  // every curve is in the 1D group 1, "curves"
          CHECK(tag == 1);
          CHECK(group == "\"curves\"");
          continue;
        }
        CHECK(dim == 2);
        CHECK(msh.physical_names.count(tag) == 0);
        msh.physical_names[tag] = group;
      }
    } else if (name == "Entities") {
      CHECK(number() == 0);
      msh.n_curves = number();
      const long surfaces = number();
      CHECK(number() == 0);
      for (long c = 0; c < msh.n_curves; ++c) {
        CHECK(number() == c + 1);
        double box[6];
        for (double& b : box) b = std::strtod(next().c_str(), nullptr);
        for (int k = 0; k < 3; ++k) CHECK(box[k] <= box[k + 3]);
        CHECK(number() == 1);  // one physical tag: 1 ("curves")
        CHECK(number() == 1);
        CHECK(number() == 0);  // no bounding points
      }
      for (long s = 0; s < surfaces; ++s) {
        const long tag = number();
        double box[6];
        for (double& b : box) b = std::strtod(next().c_str(), nullptr);
        for (int k = 0; k < 3; ++k) CHECK(box[k] <= box[k + 3]);
        CHECK(number() == 1);
        msh.surface_physical[tag] = number();
        const long nb = number();
        for (long b = 0; b < nb; ++b) msh.surface_bounding[tag].push_back(number());
      }
    } else if (name == "Nodes") {
      const long blocks = number(), n = number(), min_tag = number(), max_tag = number();
      CHECK(min_tag == 1);
      CHECK(max_tag == n);
      long seen = 0;
      for (long b = 0; b < blocks; ++b) {
        const long dim = number();
        CHECK((dim == 1 || dim == 2));
        const long entity = 100 * dim + number();
        CHECK(number() == 0);  // not parametric
        const long count = number();
        std::vector<long> tags;
        for (long i = 0; i < count; ++i) tags.push_back(number());
        for (long tag : tags) {
          CHECK(msh.nodes.count(tag) == 0);
          std::array<std::string, 3> c{next(), next(), next()};
          msh.nodes[tag] = c;
          msh.node_entity[tag] = entity;
        }
        seen += count;
      }
      CHECK(seen == n);
    } else if (name == "Elements") {
      const long blocks = number(), n = number(), min_tag = number(), max_tag = number();
      CHECK(min_tag == 1);
      CHECK(max_tag == n);
      for (long b = 0; b < blocks; ++b) {
        const long dim = number();
        const long entity = number();
        CHECK(number() == (dim == 2 ? 2 : 1));  // 3-node triangle or 2-node line
        const long count = number();
        for (long i = 0; i < count; ++i) {
          Msh::Element e{};
          e.tag = number();
          e.entity = entity;
          if (dim == 1) {
            CHECK(e.tag == static_cast<long>(msh.elements.size() + msh.lines.size()) + 1);
            const long a = number();
            msh.lines.push_back({entity, a, number()});
            continue;
          }
          CHECK(dim == 2);
          for (long& v : e.nodes) v = number();
          msh.elements.push_back(e);
        }
      }
      CHECK(static_cast<long>(msh.elements.size() + msh.lines.size()) == n);
    } else {
      FAIL("unexpected section " << name);
    }
    CHECK(next() == "$End" + name);
  }
  return msh;
}

}  // namespace

TEST_CASE("write_mesh writes Gmsh MSH 4.1 with a physical group per patch tag", "[io][write]") {
  Model m;
  MeshResult r;
  two_patch_mesh(m, r);
  const std::string dir = temp_dir();
  write_mesh(dir + "/mesh.msh", m, r);
  const Msh msh = parse_msh(read_text(dir + "/mesh.msh"));
  CHECK(msh.sections == std::vector<std::string>{"MeshFormat", "PhysicalNames", "Entities",
                                                  "Nodes", "Elements"});
  CHECK(msh.physical_names == std::map<long, std::string>{{5, "\"patch_5\""}, {9, "\"patch_9\""}});
  CHECK(msh.surface_physical == std::map<long, long>{{1, 5}, {2, 9}});
  // Every node tag 1..N once, node i+1 at point i, bit for bit.
  REQUIRE(msh.nodes.size() == m.n_points());
  for (std::size_t i = 0; i < m.n_points(); ++i) {
    const auto it = msh.nodes.find(static_cast<long>(i) + 1);
    REQUIRE(it != msh.nodes.end());
    check_coords(m.points[i], it->second[0], it->second[1], it->second[2]);
  }
  // Curve points on the first curve through them, the interior point on its
  // patch's surface (100 * dim + entity).
  CHECK(msh.node_entity == std::map<long, long>{{1, 102}, {2, 101}, {3, 103}, {4, 103},
                                                {5, 101}, {6, 102}, {7, 201}});
  // Bounding curves as the loops run; each curve's segments as line elements.
  CHECK(msh.n_curves == 3);
  CHECK(msh.surface_bounding == std::map<long, std::vector<long>>{{1, {2, 1}}, {2, {3, -1}}});
  CHECK(msh.lines == std::vector<std::array<long, 3>>{
                         {1, 2, 5}, {2, 5, 6}, {2, 6, 1}, {2, 1, 2}, {3, 2, 3}, {3, 3, 4}, {3, 4, 5}});
  // A flipped patch lists its loops backwards (the way its triangles run).
  {
    MeshResult f = r;
    f.flipped_patches = {1};
    write_mesh(dir + "/flipped.msh", m, f);
    const Msh fm = parse_msh(read_text(dir + "/flipped.msh"));
    CHECK(fm.surface_bounding == std::map<long, std::vector<long>>{{1, {2, 1}}, {2, {1, -3}}});
  }
  REQUIRE(msh.elements.size() == 4);
  for (std::size_t t = 0; t < 4; ++t) {
    const Msh::Element& e = msh.elements[t];
    CHECK(e.tag == static_cast<long>(t) + 1);
    CHECK(e.entity == static_cast<long>(r.triangle_patch[t]) + 1);
    CHECK(msh.physical_names.at(msh.surface_physical.at(e.entity)) ==
          "\"patch_" + std::to_string(kTags[t]) + "\"");
    for (int k = 0; k < 3; ++k) CHECK(e.nodes[k] == static_cast<long>(r.triangles[t][k]) + 1);
  }

  // Non-positive tags get physical numbers 1, 2, ...; triangles out of patch
  // order are grouped per patch.
  m.patches[0].tag = 0;
  m.patches[1].tag = -3;
  r.triangles = {{1, 2, 3}, {0, 1, 4}, {1, 3, 4}, {0, 4, 5}};
  r.triangle_patch = {1, 0, 1, 0};
  write_mesh(dir + "/mesh.MSH", m, r);
  const Msh msh2 = parse_msh(read_text(dir + "/mesh.MSH"));
  CHECK(msh2.physical_names == std::map<long, std::string>{{1, "\"patch_-3\""}, {2, "\"patch_0\""}});
  CHECK(msh2.surface_physical == std::map<long, long>{{1, 2}, {2, 1}});
  REQUIRE(msh2.elements.size() == 4);
  const long entities[4] = {1, 1, 2, 2};
  for (std::size_t e = 0; e < 4; ++e) {
    CHECK(msh2.elements[e].tag == static_cast<long>(e) + 1);
    CHECK(msh2.elements[e].entity == entities[e]);
  }
  CHECK(msh2.elements[0].nodes == std::array<long, 3>{1, 2, 5});
  CHECK(msh2.elements[2].nodes == std::array<long, 3>{2, 3, 4});
  CHECK(msh2.node_entity.at(2) == 101);  // point 1: on curve 1
  remove_dir(dir);
}

TEST_CASE("write_mesh needs a valid patch per triangle for PLY, MSH and VTK", "[io][write]") {
  Model m;
  MeshResult r;
  two_patch_mesh(m, r);
  const std::string dir = temp_dir();
  r.triangle_patch[3] = 2;
  for (const char* name : {"/a.ply", "/a.msh", "/a.vtk"}) {
    CHECK_THROWS_WITH(write_mesh(dir + name, m, r),
                      Catch::Contains("triangle 3 refers to patch 2"));
  }
  r.triangle_patch.pop_back();
  CHECK_THROWS_AS(write_mesh(dir + "/a.ply", m, r), InputError);
  CHECK(list_dir(dir).empty());
  write_mesh(dir + "/a.stl", m, r);  // STL keeps no patches
  CHECK(list_dir(dir) == std::vector<std::string>{"a.stl"});
  remove_dir(dir);
}
