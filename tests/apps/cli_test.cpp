// End-to-end tests of the sdmesh CLI (apps/cli.h): each runs the built binary in a
// fresh temporary folder and checks exit codes, messages and the files left behind.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/validate.h>
#include <sdmesh/version.h>

#include "test_models.h"

#ifndef SDMESH_CLI_PATH
#error "SDMESH_CLI_PATH must name the sdmesh binary"
#endif

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// What one run of the CLI did.
struct RunResult {
  int code = -1;
  std::string out, err;
};

/// A fresh folder holding work/ (the CLI's current folder, so it holds only what
/// the test and the CLI put there) and the captured stdout and stderr beside it.
class Sandbox {
 public:
  Sandbox() {
    static std::atomic<int> counter{0};
    root_ = fs::temp_directory_path() /
            ("sdmesh-cli-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(work());
  }
  ~Sandbox() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  fs::path work() const { return root_ / "work"; }
  fs::path at(const std::string& name) const { return work() / name; }

  /// Runs `sdmesh ARGS` (args already shell-quoted where needed) inside work().
  RunResult run(const std::string& args) const {
    const fs::path out = root_ / "stdout.txt", err = root_ / "stderr.txt";
    const std::string command = "cd " + shell_quote(work().string()) + " && " +
                                shell_quote(SDMESH_CLI_PATH) + " " + args + " >" +
                                shell_quote(out.string()) + " 2>" + shell_quote(err.string());
    const int status = std::system(command.c_str());
    RunResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }

  /// The names in work().
  std::set<std::string> files() const {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(work())) names.insert(e.path().filename().string());
    return names;
  }

 private:
  fs::path root_;
};

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// The number of lines of text that start with prefix.
std::size_t count_lines_starting(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);)
    if (starts_with(line, prefix)) ++n;
  return n;
}

/// N from the "points N" line of MPC text (0 when absent).
std::size_t mpc_point_count(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    std::size_t n = 0;
    if (words >> key >> n && key == "points") return n;
  }
  return 0;
}

/// Checks the shape of a usage or input error: exit 2, one "sdmesh: error: " message.
void require_bad_input(const RunResult& r) {
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 2);
  REQUIRE(starts_with(r.err, "sdmesh: error: "));
}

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

}  // namespace

TEST_CASE("cli: --version and --help exit 0", "[cli]") {
  const Sandbox box;
  const RunResult v = box.run("--version");
  CAPTURE(v.err);
  REQUIRE(v.code == 0);
  REQUIRE(v.out == std::string("sdmesh ") + sdmesh::kVersion + "\n");

  for (const char* args : {"--help", "-h", "help"}) {
    CAPTURE(args);
    const RunResult h = box.run(args);
    CAPTURE(h.err);
    REQUIRE(h.code == 0);
    for (const char* word : {"mesh", "generate", "demo", "--threads", "--report", "--rho", "--seed", ".mpc",
                             ".poly", ".obj", ".off", "Exit codes"})
      CHECK(contains(h.out, word));
  }
  for (const char* args : {"mesh --help", "generate --help", "demo --help", "help mesh"}) {
    CAPTURE(args);
    const RunResult h = box.run(args);
    REQUIRE(h.code == 0);
    REQUIRE(contains(h.out, "Usage"));
  }
  REQUIRE(box.files().empty());
}

TEST_CASE("cli: usage errors exit 2 with a message", "[cli]") {
  const Sandbox box;
  write_text(box.at("in.mpc"), kSquareMpc);
  for (const char* args : {"", "frobnicate", "help frobnicate", "mesh", "mesh in.mpc", "mesh in.mpc -o",
                           "mesh in.mpc -o out.obj --bogus", "mesh in.mpc -o out.obj --threads",
                           "mesh in.mpc -o out.obj --threads many", "mesh in.mpc -o out.obj --threads 2x",
                           "mesh in.mpc -o out.obj --threads -1", "mesh in.mpc -o out.obj --threads ''",
                           "mesh in.mpc other.mpc -o out.obj", "mesh in.mpc -o out.txt",
                           "generate", "generate plane-holes", "generate circle -o c.mpc",
                           "generate plane-holes --rho abc -o c.mpc", "generate plane-holes --rho 0 -o c.mpc",
                           "generate plane-holes --rho nan -o c.mpc", "generate plane-holes --seed -3 -o c.mpc",
                           "generate plane-holes --n 5 -o c.mpc", "generate square-lattice --n 0 -o c.mpc",
                           "generate hex-lattice --h -1 -o c.mpc", "generate hex-lattice --rho 1 -o c.mpc",
                           "demo extra"}) {
    CAPTURE(args);
    require_bad_input(box.run(args));
  }
  const RunResult r = box.run("frobnicate");
  REQUIRE(contains(r.err, "frobnicate"));
  REQUIRE(box.files() == std::set<std::string>{"in.mpc"});
}

TEST_CASE("cli: a missing input file exits 2 and names the file", "[cli]") {
  const Sandbox box;
  const RunResult r = box.run("mesh no-such-input.mpc -o out.obj");
  require_bad_input(r);
  REQUIRE(contains(r.err, "no-such-input.mpc"));
  REQUIRE(box.files().empty());
}

TEST_CASE("cli: malformed MPC exits 2, names file and line, writes nothing", "[cli]") {
  const std::pair<const char*, const char*> bad[] = {
      {"bad-magic.mpc", "mpx 1\npoints 1\n0 0 0 -1\ncurves 0\npatches 0\n"},
      {"bad-nan.mpc",
       "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\nnan 1 0 -1\n0 1 0 -1\n0.5 0.4 0 0\n"
       "curves 1\n5 0 1 2 3 0\npatches 1\n7 1  1 1\n"},
      {"bad-index.mpc",
       "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\n1 1 0 -1\n0 1 0 -1\n0.5 0.4 0 0\n"
       "curves 1\n5 0 1 2 9 0\npatches 1\n7 1  1 1\n"},
      {"bad-truncated.mpc", "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\n1 1"},
  };
  for (const auto& [name, text] : bad) {
    const Sandbox box;
    write_text(box.at(name), text);
    const RunResult r = box.run(std::string("mesh ") + name + " -o out.obj --report r.json");
    CAPTURE(name, r.err);
    require_bad_input(r);
    CHECK(contains(r.err, name));
    CHECK(contains(r.err, "line"));
    // Neither the outputs nor any temporary of them exist afterwards.
    REQUIRE(box.files() == std::set<std::string>{name});
  }
}

TEST_CASE("cli: generate then mesh writes one OBJ vertex per point and a report", "[cli]") {
  const Sandbox box;
  const RunResult g = box.run("generate plane-holes --rho 0.05 --seed 3 -o x.mpc");
  CAPTURE(g.out, g.err);
  REQUIRE(g.code == 0);
  const std::size_t n_points = mpc_point_count(read_text(box.at("x.mpc")));
  REQUIRE(n_points > 100);

  const RunResult m = box.run("mesh x.mpc -o x.obj --report r.json");
  CAPTURE(m.out, m.err);
  REQUIRE(m.code == 0);
  REQUIRE(contains(m.out, std::to_string(n_points) + " points"));
  const std::string obj = read_text(box.at("x.obj"));
  REQUIRE(count_lines_starting(obj, "v ") == n_points);
  // A triangulation of a domain with h holes has 2n - b + 2h - 2 triangles > n.
  REQUIRE(count_lines_starting(obj, "f ") > n_points);

  const std::string report = read_text(box.at("r.json"));
  for (const char* key : {"\"input\"", "\"output\"", "\"input_points\"", "\"patches\"", "\"triangles\"",
                          "\"seconds\"", "\"read\"", "\"mesh\"", "\"validate\"", "\"write\"", "\"total\"",
                          "\"min_angle_deg\"", "\"delaunay_violations\"", "\"validation\"", "\"ok\": true",
                          "\"tag\": 1"})
    CHECK(contains(report, key));
  REQUIRE(contains(report, "\"input_points\": " + std::to_string(n_points)));
  REQUIRE(box.files() == std::set<std::string>{"x.mpc", "x.obj", "r.json"});
}

TEST_CASE("cli: lattices and OFF output", "[cli]") {
  const Sandbox box;
  for (const char* kind : {"square-lattice", "hex-lattice"}) {
    CAPTURE(kind);
    const RunResult g = box.run(std::string("generate ") + kind + " --n 6 --h 0.5 -o l.mpc");
    CAPTURE(g.err);
    REQUIRE(g.code == 0);
    const std::size_t n_points = mpc_point_count(read_text(box.at("l.mpc")));
    REQUIRE(n_points == (std::string(kind) == "square-lattice" ? 49u : 127u));
    const RunResult m = box.run("mesh l.mpc -o l.off --threads 1");
    CAPTURE(m.err);
    REQUIRE(m.code == 0);
    std::istringstream off(read_text(box.at("l.off")));
    std::string magic;
    std::size_t nv = 0, nf = 0;
    off >> magic >> nv >> nf;
    REQUIRE(magic == "OFF");
    REQUIRE(nv == n_points);
    REQUIRE(nf > 0);
  }
}

TEST_CASE("cli: the same seed gives byte-identical files", "[cli][parallel]") {
  const Sandbox box;
  REQUIRE(box.run("generate plane-holes --rho 0.05 --seed 3 -o a.mpc").code == 0);
  REQUIRE(box.run("generate plane-holes --rho=0.05 --seed=3 --output b.mpc").code == 0);
  REQUIRE(box.run("generate plane-holes --rho 0.05 --seed 4 -o c.mpc").code == 0);
  const std::string a = read_text(box.at("a.mpc"));
  REQUIRE(!a.empty());
  REQUIRE(a == read_text(box.at("b.mpc")));
  REQUIRE(a != read_text(box.at("c.mpc")));

  // The mesh does not depend on the thread count either.
  REQUIRE(box.run("mesh a.mpc -o one.obj --threads 1").code == 0);
  REQUIRE(box.run("mesh a.mpc -o four.obj --threads 4").code == 0);
  REQUIRE(read_text(box.at("one.obj")) == read_text(box.at("four.obj")));
}

TEST_CASE("cli: output into a missing folder fails and creates nothing", "[cli]") {
  const Sandbox box;
  write_text(box.at("in.mpc"), kSquareMpc);
  for (const char* args : {"mesh in.mpc -o nowhere/out.obj", "mesh in.mpc -o out.obj --report nowhere/r.json",
                           "generate plane-holes --rho 0.1 -o nowhere/x.mpc",
                           "generate hex-lattice --n 3 -o nowhere/x.mpc"}) {
    CAPTURE(args);
    const RunResult r = box.run(args);
    CAPTURE(r.err);
    REQUIRE(r.code != 0);
    REQUIRE(starts_with(r.err, "sdmesh: error: "));
    REQUIRE(contains(r.err, "nowhere"));
    REQUIRE(box.files() == std::set<std::string>{"in.mpc"});
  }
}

TEST_CASE("cli: the MPC example and a .poly square mesh", "[cli]") {
  const Sandbox box;
  write_text(box.at("square.mpc"), kSquareMpc);
  RunResult r = box.run("mesh square.mpc -o square.obj");
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  const std::string obj = read_text(box.at("square.obj"));
  REQUIRE(count_lines_starting(obj, "v ") == 5);
  REQUIRE(count_lines_starting(obj, "f ") == 4);

  write_text(box.at("square.poly"),
             "5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.5 0.4\n"
             "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  r = box.run("mesh square.poly -o square.off");
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  std::istringstream off(read_text(box.at("square.off")));
  std::string magic;
  std::size_t nv = 0, nf = 0;
  off >> magic >> nv >> nf;
  REQUIRE(nv == 5);
  REQUIRE(nf == 4);
}

TEST_CASE("cli: demo meshes every example and passes its checks", "[cli][slow]") {
  const Sandbox box;
  const RunResult r = box.run("demo --out demo-out");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 0);
  REQUIRE(!contains(r.out, "FAIL"));
  for (const char* name : {"plane-holes-0.05", "plane-holes-0.005", "square-lattice-100", "hex-lattice-40"}) {
    CAPTURE(name);
    REQUIRE(contains(r.out, name));
    REQUIRE(fs::is_regular_file(box.at("demo-out") / (std::string(name) + ".mpc")));
    REQUIRE(fs::is_regular_file(box.at("demo-out") / (std::string(name) + ".obj")));
  }
}

namespace {

/// The lines of text.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

/// The index of the n-th (0-based; -1 = last) line starting with "f ".
std::size_t face_line(const std::vector<std::string>& lines, int n) {
  std::vector<std::size_t> faces;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (starts_with(lines[i], "f ")) faces.push_back(i);
  REQUIRE(!faces.empty());
  return n < 0 ? faces.back() : faces.at(static_cast<std::size_t>(n));
}

// A quadrilateral whose Delaunay diagonal is 0-2 (3 lies outside the circle through 0, 1, 2).
const char* const kQuadMpc =
    "mpc 1\n"
    "points 4\n"
    "0 0 0 -1\n"
    "4 0 0 -1\n"
    "4 1 0 -1\n"
    "0 3 0 -1\n"
    "curves 1\n"
    "5 0 1 2 3 0\n"
    "patches 1\n"
    "1 1  1 1\n";

}  // namespace

TEST_CASE("cli: check passes the meshes that mesh writes, and reports", "[cli][check]") {
  const Sandbox box;
  REQUIRE(box.run("generate plane-holes --rho 0.05 --seed 3 -o x.mpc").code == 0);
  REQUIRE(box.run("mesh x.mpc -o x.obj").code == 0);
  REQUIRE(box.run("mesh x.mpc -o x.off").code == 0);
  for (const char* mesh : {"x.obj", "x.off"}) {
    CAPTURE(mesh);
    const RunResult r = box.run(std::string("check x.mpc ") + mesh + " --report r.json");
    CAPTURE(r.out, r.err);
    REQUIRE(r.code == 0);
    REQUIRE(r.err.empty());
    for (const char* line : {"points lost            0", "badly oriented         0", "non-manifold edges     0",
                             "open interior edges    0", "Delaunay violations    0   (exact incircle)",
                             "Euler characteristic   -2", "smallest angle", "1st percentile", "verdict: ok"})
      CHECK(contains(r.out, line));
    const std::string report = read_text(box.at("r.json"));
    for (const char* key : {"\"ok\": true", "\"lost_points\": 0", "\"bad_orientation\": 0", "\"missing_boundary\": 0",
                            "\"nonmanifold_edges\": 0", "\"open_interior_edges\": 0", "\"delaunay_violations\": 0",
                            "\"degenerate\": 0", "\"folds\": 0", "\"euler_characteristic\": -2", "\"free_edges\"",
                            "\"min_angle_deg\"", "\"angle_p01_deg\"", "\"area_mesh\"", "\"area_domain\"",
                            "\"messages\": []", "\"per_patch\""})
      CHECK(contains(report, key));
  }
  // mesh's own report carries the same fields.
  REQUIRE(box.run("mesh x.mpc -o y.obj --report m.json").code == 0);
  const std::string report = read_text(box.at("m.json"));
  for (const char* key : {"\"degenerate\": 0", "\"folds\": 0", "\"euler_characteristic\": -2", "\"free_edges\"",
                          "\"angle_p01_deg\""})
    CHECK(contains(report, key));
  REQUIRE(box.files() == std::set<std::string>{"x.mpc", "x.obj", "x.off", "r.json", "y.obj", "m.json"});
}

TEST_CASE("cli: check passes a surface mesh (Definition 4 d)", "[cli][check]") {
  const Sandbox box;
  REQUIRE(box.run("generate torus --rho 0.5 -o t.mpc").code == 0);
  REQUIRE(box.run("mesh t.mpc -o t.off").code == 0);
  const RunResult r = box.run("check t.mpc t.off");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "8 patches (surface)"));
  CHECK(contains(r.out, "Delaunay violations    0   (Definition 4 d))"));
  CHECK(contains(r.out, "free edges             0"));
  CHECK(contains(r.out, "Euler characteristic   0"));
  CHECK(contains(r.out, "verdict: ok"));
}

TEST_CASE("cli: check fails a mesh with a flipped or a missing face", "[cli][check]") {
  const Sandbox box;
  write_text(box.at("in.mpc"), kSquareMpc);
  REQUIRE(box.run("mesh in.mpc -o in.obj").code == 0);
  const std::vector<std::string> lines = lines_of(read_text(box.at("in.obj")));

  // Swapping two indices of one face turns it clockwise.
  std::vector<std::string> flipped = lines;
  std::istringstream face(flipped[face_line(flipped, 0)]);
  std::string f, a, b, c;
  face >> f >> a >> b >> c;
  flipped[face_line(flipped, 0)] = "f " + b + " " + a + " " + c;
  write_text(box.at("flipped.obj"), joined(flipped));
  RunResult r = box.run("check in.mpc flipped.obj --report r.json");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 3);
  CHECK(contains(r.out, "badly oriented         1"));
  CHECK(contains(r.out, "verdict: FAIL"));
  CHECK(starts_with(r.err, "sdmesh: error: flipped.obj: validation failed"));
  CHECK(contains(r.err, "triangle 0 is not counter-clockwise"));
  // The report is written for a failing mesh too.
  CHECK(contains(read_text(box.at("r.json")), "\"ok\": false"));
  CHECK(contains(read_text(box.at("r.json")), "\"bad_orientation\": 1"));

  // Without its last face the mesh has a hole.
  std::vector<std::string> holed = lines;
  holed.erase(holed.begin() + static_cast<std::ptrdiff_t>(face_line(holed, -1)));
  write_text(box.at("holed.obj"), joined(holed));
  r = box.run("check in.mpc holed.obj");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 3);
  CHECK(contains(r.out, "verdict: FAIL"));
  CHECK((contains(r.err, "open interior edges") || contains(r.err, "lost points")));
  CHECK(contains(r.err, "has one triangle but is not a loop segment"));
}

TEST_CASE("cli: check counts the Delaunay violation of the wrong diagonal", "[cli][check]") {
  const Sandbox box;
  write_text(box.at("quad.mpc"), kQuadMpc);
  // The other diagonal, 1-3: both triangles counter-clockwise, boundary complete.
  write_text(box.at("wrong.obj"), "v 0 0 0\nv 4 0 0\nv 4 1 0\nv 0 3 0\nf 1 2 4\nf 2 3 4\n");
  write_text(box.at("right.obj"), "v 0 0 0\nv 4 0 0\nv 4 1 0\nv 0 3 0\nf 1 2 3\nf 1 3 4\n");
  RunResult r = box.run("check quad.mpc wrong.obj --report r.json");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 3);
  CHECK(contains(r.out, "Delaunay violations    1"));
  CHECK(contains(r.out, "badly oriented         0"));
  CHECK(contains(r.out, "open interior edges    0"));
  CHECK(contains(r.err, "1 Delaunay violations"));
  CHECK(contains(r.err, "edge 1-3 is not locally Delaunay"));
  CHECK(contains(read_text(box.at("r.json")), "\"delaunay_violations\": 1"));
  r = box.run("check quad.mpc right.obj");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "verdict: ok"));
}

TEST_CASE("cli: check refuses a duplicated and a crossing triangle, with their counts", "[cli][check]") {
  const Sandbox box;
  REQUIRE(box.run("generate torus --rho 0.5 -o t.mpc").code == 0);
  REQUIRE(box.run("mesh t.mpc -o t.obj").code == 0);
  const std::vector<std::string> lines = lines_of(read_text(box.at("t.obj")));

  // The middle face twice.
  std::vector<std::string> twice = lines;
  twice.push_back(lines[face_line(lines, static_cast<int>(std::count_if(lines.begin(), lines.end(), [](const std::string& l) {
                                        return starts_with(l, "f ");
                                      }) / 2))]);
  write_text(box.at("twice.obj"), joined(twice));
  RunResult r = box.run("check t.mpc twice.obj --report r.json");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 3);
  CHECK(contains(r.out, "intersecting pairs     1   (triangles meeting beyond a shared vertex or edge)"));
  CHECK(contains(r.out, "non-manifold edges     3"));
  CHECK(contains(r.out, "verdict: FAIL"));
  CHECK(contains(r.err, "1 intersecting triangle pairs"));
  CHECK(contains(r.err, "meet where they should not"));
  CHECK(contains(read_text(box.at("r.json")), "\"intersections\": 1"));

  // A face across the hole through the tube, from the points nearest (3, 0, 0),
  // (0, 1, 0) and (-3, 0, 0): its count is what the library finds in that file.
  std::vector<std::array<double, 3>> v;
  for (const std::string& l : lines)
    if (starts_with(l, "v ")) {
      std::istringstream in(l.substr(2));
      std::array<double, 3> p{};
      in >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    }
  const auto nearest = [&v](double x, double y) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < v.size(); ++i)
      if (std::hypot(v[i][0] - x, v[i][1] - y, v[i][2]) < std::hypot(v[best][0] - x, v[best][1] - y, v[best][2]))
        best = i;
    return std::to_string(best + 1);
  };
  std::vector<std::string> crossed = lines;
  crossed.push_back("f " + nearest(3, 0) + " " + nearest(0, 1) + " " + nearest(-3, 0));
  write_text(box.at("crossed.obj"), joined(crossed));
  const sdmesh::Model model = sdmesh::read_model(box.at("t.mpc").string());
  sdmesh::MeshResult read = sdmesh::read_mesh(box.at("crossed.obj").string(), model);
  read.flipped_patches = sdmesh::infer_flipped_patches(model, read);
  const std::size_t n = sdmesh::validate(model, read).n_intersections;
  CHECK(n >= 4);
  r = box.run("check t.mpc crossed.obj");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 3);
  char row[64];
  std::snprintf(row, sizeof row, "intersecting pairs     %zu   (", n);
  CHECK(contains(r.out, row));
  CHECK(contains(r.err, std::to_string(n) + " intersecting triangle pairs"));
  CHECK(contains(r.out, "verdict: FAIL"));
}

TEST_CASE("cli: check usage and input errors exit 2", "[cli][check]") {
  const Sandbox box;
  write_text(box.at("in.mpc"), kSquareMpc);
  REQUIRE(box.run("mesh in.mpc -o in.obj").code == 0);
  write_text(box.at("quad.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.4 0\nf 1 2 3 4\n");
  for (const char* args : {"check", "check in.mpc", "check in.mpc in.obj extra.obj", "check in.mpc in.txt",
                           "check in.mpc in.obj --bogus", "check in.mpc in.obj --report",
                           "check in.mpc in.obj --report ''", "check in.mpc in.obj --report in.obj",
                           "check in.mpc in.obj --report in.mpc", "check missing.mpc in.obj",
                           "check in.mpc missing.obj", "check in.mpc quad.obj --report r.json"}) {
    CAPTURE(args);
    require_bad_input(box.run(args));
  }
  const RunResult r = box.run("check in.mpc quad.obj");
  CHECK(contains(r.err, "quad.obj: line 6: face has 4 vertices; only triangles are checked"));
  REQUIRE(box.files() == std::set<std::string>{"in.mpc", "in.obj", "quad.obj"});

  const RunResult h = box.run("check --help");
  REQUIRE(h.code == 0);
  CHECK(contains(h.out, "sdmesh check INPUT MESH"));
  CHECK(contains(box.run("--help").out, "sdmesh check INPUT MESH"));
  CHECK(box.run("help check").code == 0);
}

TEST_CASE("cli: a cloud with no surface exits 3, names the patch, and --debug-front shows the front",
          "[cli]") {
  const Sandbox box;
  // A loop around the equator of a ball filled with points: no surface to mesh.
  std::string text = "mpc 1\npoints 1040\n";
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * M_PI * i / 40;
    text += std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0 -1\n";
  }
  text += sdmesh::test::ball_cloud_records(1000, 7, 0);
  text += "curves 1\n41";
  for (int i = 0; i < 40; ++i) text += " " + std::to_string(i);
  text += " 0\npatches 1\n1 1 1 1\n";
  write_text(box.at("ball.mpc"), text);
  const RunResult r = box.run("mesh ball.mpc -o ball.obj --debug-front front.obj");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 3);
  CHECK(contains(r.err, "patch 0"));
  CHECK(contains(r.err, "front could not close"));
  REQUIRE(box.files() == std::set<std::string>{"ball.mpc", "front.obj"});  // no mesh file
  const std::string front = read_text(box.at("front.obj"));
  CHECK(count_lines_starting(front, "v ") == 1040);
  CHECK(count_lines_starting(front, "l ") > 0);
}

namespace {

/// The lines of a batch summary (stdout) that start with an input's name.
std::vector<std::string> summary_rows(const std::string& out, const std::vector<std::string>& names) {
  std::vector<std::string> rows;
  for (const std::string& line : lines_of(out))
    for (const std::string& name : names)
      if (starts_with(line, name + " ")) rows.push_back(line);
  return rows;
}

/// Generates a.mpc, t.mpc (torus) and c.mpc into box, and an empty folder out/.
void make_batch_inputs(const Sandbox& box) {
  REQUIRE(box.run("generate plane-holes --rho 0.05 --seed 1 -o a.mpc").code == 0);
  REQUIRE(box.run("generate torus --rho 0.5 -o t.mpc").code == 0);
  REQUIRE(box.run("generate plane-holes --rho 0.04 --seed 2 -o c.mpc").code == 0);
  write_text(box.at("bad.mpc"), "mpx 1\npoints 1\n0 0 0 -1\ncurves 0\npatches 0\n");
  fs::create_directories(box.at("out"));
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

}  // namespace

TEST_CASE("cli: batch meshes every input of a list and prints them in list order", "[cli][batch][parallel]") {
  const Sandbox box;
  make_batch_inputs(box);
  fs::create_directories(box.at("lists"));
  // Paths are relative to the list's folder; comments and blank lines are skipped.
  write_text(box.at("lists/in.txt"), "# three inputs\n../t.mpc\n\n  ../a.mpc  \n../c.mpc\r\n");
  const RunResult r = box.run("batch lists/in.txt -o out --threads 2");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 0);
  REQUIRE(r.err.empty());  // no progress lines: stderr is no terminal
  const std::vector<std::string> rows = summary_rows(r.out, {"../a.mpc", "../t.mpc", "../c.mpc"});
  REQUIRE(rows.size() == 3);
  CHECK(starts_with(rows[0], "../t.mpc "));
  CHECK(starts_with(rows[1], "../a.mpc "));
  CHECK(starts_with(rows[2], "../c.mpc "));
  for (const std::string& row : rows) CHECK(contains(row, " ok"));
  CHECK(contains(r.out, "input"));
  CHECK(contains(r.out, "status"));
  REQUIRE(names_in(box.at("out")) == std::set<std::string>{"a.obj", "t.obj", "c.obj"});
  const std::size_t n_points = mpc_point_count(read_text(box.at("a.mpc")));
  CHECK(count_lines_starting(read_text(box.at("out/a.obj")), "v ") == n_points);
  CHECK(contains(rows[1], " " + std::to_string(n_points) + " "));
  // The same as mesh writes.
  REQUIRE(box.run("mesh t.mpc -o t.obj").code == 0);
  CHECK(read_text(box.at("t.obj")) == read_text(box.at("out/t.obj")));

  const RunResult off = box.run("batch lists/in.txt -o out --format off");
  REQUIRE(off.code == 0);
  CHECK(fs::is_regular_file(box.at("out/c.off")));
}

TEST_CASE("cli: batch stops after a failure unless --keep-going", "[cli][batch][parallel]") {
  const Sandbox box;
  make_batch_inputs(box);
  write_text(box.at("in.txt"), "a.mpc\nbad.mpc\nc.mpc\n");

  // One input at a time: a.mpc is written, bad.mpc fails, c.mpc never starts.
  RunResult r = box.run("batch in.txt -o out --threads 1");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 2);
  CHECK(contains(r.err, "bad.mpc: line 1"));
  std::vector<std::string> rows = summary_rows(r.out, {"a.mpc", "bad.mpc", "c.mpc"});
  REQUIRE(rows.size() == 3);
  CHECK(contains(rows[0], " ok"));
  CHECK(contains(rows[1], "error 2: "));
  CHECK(contains(rows[2], "not started"));
  REQUIRE(names_in(box.at("out")) == std::set<std::string>{"a.obj"});
  fs::remove(box.at("out/a.obj"));

  // Two at once: whatever ran is whole, nothing is written for bad.mpc.
  r = box.run("batch in.txt -o out");
  REQUIRE(r.code == 2);
  for (const std::string& name : names_in(box.at("out"))) {
    CAPTURE(name);
    CHECK((name == "a.obj" || name == "c.obj"));
    CHECK(count_lines_starting(read_text(box.at("out") / name), "f ") > 0);
  }

  r = box.run("batch in.txt -o out --keep-going");
  CAPTURE(r.out, r.err);
  REQUIRE(r.code == 2);
  rows = summary_rows(r.out, {"a.mpc", "bad.mpc", "c.mpc"});
  REQUIRE(rows.size() == 3);
  CHECK(contains(rows[0], " ok"));
  CHECK(contains(rows[1], "error 2: "));
  CHECK(contains(rows[1], "bad.mpc"));
  CHECK(contains(rows[2], " ok"));
  REQUIRE(names_in(box.at("out")) == std::set<std::string>{"a.obj", "c.obj"});
}

TEST_CASE("cli: batch refuses bad lists before meshing anything", "[cli][batch]") {
  const Sandbox box;
  make_batch_inputs(box);
  fs::create_directories(box.at("sub"));
  REQUIRE(box.run("generate hex-lattice --n 3 -o sub/a.mpc").code == 0);
  write_text(box.at("dup.txt"), "c.mpc\na.mpc\nsub/a.mpc\n");
  write_text(box.at("ext.txt"), "a.mpc\n# fine\nnotes.txt\n");
  write_text(box.at("empty.txt"), "# nothing\n\n");

  RunResult r = box.run("batch missing.txt -o out");
  require_bad_input(r);
  CHECK(contains(r.err, "missing.txt"));

  r = box.run("batch dup.txt -o out");
  require_bad_input(r);
  CHECK(contains(r.err, "dup.txt: line 3"));
  CHECK(r.out.empty());

  r = box.run("batch ext.txt -o out");
  require_bad_input(r);
  CHECK(contains(r.err, "ext.txt: line 3"));

  r = box.run("batch empty.txt -o out");
  require_bad_input(r);
  CHECK(contains(r.err, "empty.txt"));

  for (const char* args : {"batch", "batch dup.txt", "batch a.txt b.txt -o out", "batch ext.txt -o out --format txt",
                           "batch ext.txt -o out --threads -2", "batch ext.txt -o out --bogus 1"})
    require_bad_input(box.run(args));
  REQUIRE(names_in(box.at("out")).empty());

  // A missing output folder is a failure to write (exit 1), and is not created.
  write_text(box.at("ok.txt"), "a.mpc\n");
  r = box.run("batch ok.txt -o nowhere");
  CAPTURE(r.err);
  REQUIRE(r.code == 1);
  CHECK(contains(r.err, "nowhere"));
  CHECK(!fs::exists(box.at("nowhere")));

  const RunResult h = box.run("batch --help");
  REQUIRE(h.code == 0);
  CHECK(contains(h.out, "sdmesh batch LIST -o DIR"));
  CHECK(contains(box.run("--help").out, "--keep-going"));
  CHECK(box.run("help batch").code == 0);
}

TEST_CASE("cli: --orientation outward, inward, loops, and other values are usage errors",
          "[cli][orientation]") {
  const Sandbox box;
  const RunResult g = box.run("generate torus --rho 0.5 -o t.mpc");
  CAPTURE(g.err);
  REQUIRE(g.code == 0);
  // The torus generator's loops face outward: outward and loops flip nothing,
  // inward flips all 8 patches, and says why.
  for (const char* mode : {"outward", "inward", "loops"}) {
    CAPTURE(mode);
    const std::string obj = std::string(mode) + ".obj", json = std::string(mode) + ".json";
    const RunResult m = box.run(std::string("mesh t.mpc -o ") + obj + " --orientation " + mode + " --report " + json);
    CAPTURE(m.out, m.err);
    REQUIRE(m.code == 0);
    const std::string report = read_text(box.at(json));
    CHECK(contains(report, std::string("\"orientation\": \"") + mode + "\""));
    CHECK(contains(report, "\"parts\": ["));
    CHECK(contains(report, "\"closed\": true"));
    CHECK(contains(report, "\"volume_before\""));
    CHECK(contains(report, "\"volume_after\""));
    if (std::string(mode) == "inward") {
      CHECK(contains(m.out, "flipped 8 patch(es) (orientation inward): 0 1 2 3 4 5 6 7 (inward)"));
      CHECK(contains(report, "\"reason\": \"inward\""));
    } else {
      CHECK_FALSE(contains(m.out, "flipped"));
      CHECK(contains(report, "\"flipped_patches\": []"));
      CHECK(contains(report, "\"reason\": \"none\""));
    }
    // check infers the flips of a file written in any mode.
    const RunResult c = box.run("check t.mpc " + obj);
    CAPTURE(c.out, c.err);
    CHECK(c.code == 0);
  }
  CHECK(read_text(box.at("outward.obj")) == read_text(box.at("loops.obj")));
  CHECK(read_text(box.at("outward.obj")) != read_text(box.at("inward.obj")));
  CHECK(read_text(box.at("outward.obj")) == (box.run("mesh t.mpc -o default.obj").code == 0
                                                  ? read_text(box.at("default.obj"))
                                                  : std::string()));

  for (const char* args : {"mesh t.mpc -o x.obj --orientation sideways", "mesh t.mpc -o x.obj --orientation",
                           "mesh t.mpc -o x.obj --orientation=Outward", "mesh t.mpc -o x.obj --orientation ''"}) {
    CAPTURE(args);
    const RunResult r = box.run(args);
    require_bad_input(r);
    CHECK(!fs::exists(box.at("x.obj")));
  }
  CHECK(contains(box.run("mesh t.mpc -o x.obj --orientation sideways").err,
                 "option '--orientation' must be outward, inward or loops, got 'sideways'"));

  fs::create_directories(box.at("out"));
  write_text(box.at("l.txt"), "t.mpc\n");
  const RunResult b = box.run("batch l.txt -o out --orientation inward");
  CAPTURE(b.out, b.err);
  REQUIRE(b.code == 0);
  CHECK(read_text(box.at("out/t.obj")) == read_text(box.at("inward.obj")));
  const RunResult bad = box.run("batch l.txt -o out --orientation up");
  require_bad_input(bad);
  CHECK(contains(bad.err, "got 'up'"));

  for (const char* help : {"mesh --help", "batch --help"}) CHECK(contains(box.run(help).out, "--orientation"));
}

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const char* const kDepartureKeys[] = {"repair_flips", "deferred", "reach_growths", "recovered_regions",
                                      "recovered_points"};

/// The unsigned numbers following `"key": ` in text[from, to), in order.
std::vector<std::size_t> json_numbers(const std::string& text, const std::string& key, std::size_t from = 0,
                                      std::size_t to = std::string::npos) {
  std::vector<std::size_t> values;
  const std::string needle = "\"" + key + "\": ";
  for (std::size_t at = text.find(needle, from); at != std::string::npos && at < to;
       at = text.find(needle, at + 1))
    values.push_back(std::stoul(text.substr(at + needle.size())));
  return values;
}

/// The report's top-level "departures" object and the sums of its keys over the
/// per_patch entries (which must each carry every key once).
struct ReportDepartures {
  std::vector<std::size_t> total, per_patch_sum;
};

ReportDepartures report_departures(const std::string& report, std::size_t n_patches) {
  ReportDepartures d;
  const std::size_t begin = report.find("\"departures\": {");
  REQUIRE(begin != std::string::npos);
  const std::size_t end = report.find('}', begin);
  const std::size_t per_patch = report.find("\"per_patch\": [");
  REQUIRE(per_patch != std::string::npos);
  for (const char* key : kDepartureKeys) {
    CAPTURE(key);
    const std::vector<std::size_t> total = json_numbers(report, key, begin, end);
    REQUIRE(total.size() == 1);
    d.total.push_back(total[0]);
    const std::vector<std::size_t> each = json_numbers(report, key, per_patch);
    REQUIRE(each.size() == n_patches);
    std::size_t sum = 0;
    for (std::size_t n : each) sum += n;
    d.per_patch_sum.push_back(sum);
  }
  return d;
}

}  // namespace

TEST_CASE("cli: mesh reports departures from Algorithm 3 per patch and summed, none on a clean cloud",
          "[cli][report]") {
  const Sandbox box;
  // The torus of Fig. 9 (rho 0.35), every point moved along the torus normal by
  // up to a quarter of the spacing: a cloud the mesher must repair, defer or recover on.
  sdmesh::Model bumpy = sdmesh::generate_torus(0.35);
  sdmesh::test::Rng rng(11);
  for (sdmesh::Point3& p : bumpy.points) {
    const double r = std::hypot(p.x, p.y);
    const double nx = p.x - 2 * p.x / r, ny = p.y - 2 * p.y / r, nz = p.z;  // p - c, |p - c| = 1
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    const double t = 0.35 * rng.uniform(-0.25, 0.25) / len;
    p = {p.x + t * nx, p.y + t * ny, p.z + t * nz};
  }
  sdmesh::write_mpc(box.at("bumpy.mpc").string(), bumpy);

  const RunResult m = box.run("mesh bumpy.mpc -o bumpy.obj --report bumpy.json");
  CAPTURE(m.out, m.err);
  REQUIRE(m.code == 0);
  const std::string report = read_text(box.at("bumpy.json"));
  const ReportDepartures d = report_departures(report, bumpy.patches.size());
  const char* const phrases[] = {"repair flip", "deferred segment", "reach growth", "recovered region", nullptr};
  bool any = false;
  for (std::size_t k = 0; k < d.total.size(); ++k) {
    CAPTURE(kDepartureKeys[k], d.total[k], d.per_patch_sum[k]);
    CHECK(d.total[k] == d.per_patch_sum[k]);
    any = any || d.total[k] > 0;
    // The summary line names each non-zero count (recovered points beside the regions).
    if (phrases[k] && d.total[k] > 0) CHECK(contains(m.out, std::to_string(d.total[k]) + " " + phrases[k]));
  }
  // Observed: 40 repair flips. Should the mesher one day mesh this cloud without
  // departing, pick a rougher one: the test is about the non-zero path.
  CHECK(any);
  CHECK(contains(m.out, "; departures from Algorithm 3: ") == any);
  const std::string summary = lines_of(m.out).at(0);
  if (any) CHECK(contains(summary, "-> bumpy.obj; departures from Algorithm 3: "));

  // A clean cloud: every count 0, and the summary line as it always was.
  REQUIRE(box.run("generate sphere-cap -o cap.mpc").code == 0);
  const RunResult c = box.run("mesh cap.mpc -o cap.obj --report cap.json");
  CAPTURE(c.out, c.err);
  REQUIRE(c.code == 0);
  CHECK_FALSE(contains(c.out, "departure"));
  CHECK(ends_with(c.out, "-> cap.obj\n"));
  const ReportDepartures zero = report_departures(read_text(box.at("cap.json")), 3);
  for (std::size_t k = 0; k < zero.total.size(); ++k) {
    CAPTURE(kDepartureKeys[k]);
    CHECK(zero.total[k] == 0);
    CHECK(zero.per_patch_sum[k] == 0);
  }

  // batch marks the input that departed, and only that one.
  fs::create_directories(box.at("out"));
  write_text(box.at("in.txt"), "bumpy.mpc\ncap.mpc\n");
  const RunResult b = box.run("batch in.txt -o out");
  CAPTURE(b.out, b.err);
  REQUIRE(b.code == 0);
  const std::vector<std::string> rows = summary_rows(b.out, {"bumpy.mpc", "cap.mpc"});
  REQUIRE(rows.size() == 2);
  CHECK(contains(rows[0], " ok (departures from Algorithm 3)") == any);
  CHECK(ends_with(rows[1], " ok"));
}

TEST_CASE("cli: mesh counts constraints and regions in its line and its report", "[cli][embedded]") {
  const Sandbox box;
  // A square with a crack of two segments and a single-segment line inside.
  write_text(box.at("crack.poly"),
             "8 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 1 1\n6 2 1.5\n7 3 1\n8 2 3\n"
             "7 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n6 6 7\n7 6 8\n0\n");
  const RunResult r = box.run("mesh crack.poly -o crack.obj --report crack.json");
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(contains(r.out, "8 points, 3 constraint segments in 1 region(s), 10 triangles"));
  const std::string report = read_text(box.at("crack.json"));
  CHECK(contains(report, "\"constraints\": 3"));
  CHECK(contains(report, "\"regions\": 1"));
  CHECK(contains(report, "\"missing_constraints\": 0"));
}

TEST_CASE("cli: --convex-hull and .node files mesh the convex hull", "[cli][hull]") {
  const Sandbox box;
  write_text(box.at("c.poly"), "6 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 1 1\n6 3 3\n1 0\n1 5 6\n0\n");
  write_text(box.at("pts.node"), "5 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 1 2\n");
  const RunResult without = box.run("mesh c.poly -o c.obj");
  CHECK(without.code == 2);
  CHECK(contains(without.err, "segment 1 lies outside the domain"));
  const RunResult with = box.run("mesh c.poly -o c.obj --convex-hull");
  CAPTURE(with.err);
  REQUIRE(with.code == 0);
  CHECK(contains(with.out, "6 points, 1 constraint segments in 1 region(s), 6 triangles"));
  CHECK(box.run("check c.poly c.obj --convex-hull").code == 0);
  const RunResult node = box.run("mesh pts.node -o pts.obj");
  CAPTURE(node.err);
  REQUIRE(node.code == 0);
  CHECK(contains(node.out, "5 points, 4 triangles"));
}
