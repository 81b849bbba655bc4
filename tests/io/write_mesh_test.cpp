#include <catch2/catch.hpp>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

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
  m.patches = {Patch{3, {Loop{{CurveRef{0, false}}}}}};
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
  for (const std::string name : {"/mesh.stl", "/mesh", "/.obj"}) {
    try {
      write_mesh(dir + name, m, r);
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(e.file() == dir + name);
      CHECK(e.line() == 0);
      CHECK(std::string(e.what()).find("unknown output format") != std::string::npos);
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

TEST_CASE("write_mpc writes the layout of the spec", "[io][write]") {
  Model m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.4, 0}};
  m.owner = {-1, -1, -1, -1, 0};
  m.curves = {Curve{{0, 1, 2, 3, 0}}};
  m.patches = {Patch{7, {Loop{{CurveRef{0, false}}}}}};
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
