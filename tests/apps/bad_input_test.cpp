// The bad-input corpus (tests/data/bad, written by make_corpus.py there): every case
// is fed to `sdmesh mesh CASE -o OUT` and must exit with the code of its .expect
// sidecar, print the case's file name and the sidecar's fragment (location and
// problem) on stderr, and leave no output file behind. Then the CLI-level cases:
// unreadable inputs, a missing output folder and a full disk.
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "shell_run.h"

#ifndef SDMESH_CLI_PATH
#error "SDMESH_CLI_PATH must name the sdmesh binary"
#endif
#ifndef SDMESH_TEST_DATA
#error "SDMESH_TEST_DATA must name tests/data"
#endif

namespace fs = std::filesystem;

namespace {

using sdmesh::test::quoted;
const auto slurp = sdmesh::test::file_bytes;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

struct Outcome {
  int code = -1;
  std::string out, err;
};

/// A fresh folder: work/ is the CLI's current folder and holds only what the test
/// and the CLI put there; stdout and stderr are captured beside it.
class Scratch {
 public:
  Scratch() {
    static std::atomic<int> counter{0};
    root_ = fs::temp_directory_path() /
            ("sdmesh-bad-input-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(work());
  }
  ~Scratch() {
    std::error_code ec;
    fs::permissions(root_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(root_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  fs::path work() const { return root_ / "work"; }
  fs::path at(const std::string& name) const { return work() / name; }

  /// Runs `sdmesh ARGS` (already shell-quoted) inside work().
  /// Runs `sdmesh ARGS` in work(); shell_prefix (e.g. a ulimit) runs first in the same shell.
  Outcome run(const std::string& args, const std::string& shell_prefix = "") const {
    const sdmesh::test::ShellRun run = sdmesh::test::shell_run(work(), shell_prefix + quoted(SDMESH_CLI_PATH) + " " + args);
    Outcome r;
    r.code = run.code;
    r.out = run.out;
    r.err = run.err;
    return r;
  }

  /// The names under dir (default work()), recursively, relative to it.
  std::set<std::string> files(const fs::path& dir = {}) const {
    const fs::path d = dir.empty() ? work() : dir;
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(d))
      names.insert(e.path().lexically_relative(d).string());
    return names;
  }

 private:
  fs::path root_;
};

/// One corpus case: reader folder, file, and what its sidecar expects.
struct Case {
  std::string reader;  // mpc, poly, msh-ascii, msh-binary
  std::string name;    // file name, e.g. "nan.mpc"
  fs::path path;
  int code = -1;
  std::string fragment;
};

fs::path corpus_root() { return fs::path(SDMESH_TEST_DATA) / "bad"; }

const char* const kReaders[] = {"mpc", "poly", "msh-ascii", "msh-binary"};

/// The cases of one reader folder, sorted by name.
std::vector<Case> corpus(const std::string& reader) {
  std::vector<Case> cases;
  const fs::path dir = corpus_root() / reader;
  if (!fs::is_directory(dir)) return cases;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || e.path().extension() == ".expect") continue;
    Case c;
    c.reader = reader;
    c.name = name;
    c.path = e.path();
    std::ifstream sidecar(e.path().string() + ".expect");
    std::string code;
    std::getline(sidecar, code);
    std::getline(sidecar, c.fragment);
    c.code = code.empty() ? -1 : std::atoi(code.c_str());
    cases.push_back(std::move(c));
  }
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.name < b.name; });
  return cases;
}

/// Meshes one case in a fresh folder and checks code, message and that nothing was written.
void check_case(const Case& c) {
  CAPTURE(c.path.string(), c.code, c.fragment);
  // Every sidecar names a location: a line for text, a byte offset for binary data.
  REQUIRE(c.code == 2);
  REQUIRE((contains(c.fragment, "line ") || contains(c.fragment, "byte ")));
  const Scratch box;
  const Outcome r = box.run("mesh " + quoted(c.path.string()) + " -o out.obj");
  CAPTURE(r.err, r.out);
  CHECK(r.code == c.code);
  CHECK(r.err.rfind("sdmesh: error: " + c.path.string() + ": ", 0) == 0);
  CHECK(contains(r.err, c.fragment));
  // Exactly one message line: no crash report, no warnings before it.
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.out.empty());
  CHECK(box.files().empty());  // neither out.obj nor a temporary beside it
}

void check_reader(const std::string& reader) {
  const std::vector<Case> cases = corpus(reader);
  REQUIRE(!cases.empty());
  for (const Case& c : cases) {
    DYNAMIC_SECTION(reader << "/" << c.name) { check_case(c); }
  }
}

const char* const kSquareMpc =
    "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\n1 1 0 -1\n0 1 0 -1\n0.5 0.4 0 0\n"
    "curves 1\n5 0 1 2 3 0\npatches 1\n7 1  1 1\n";

}  // namespace

TEST_CASE("bad input: MPC corpus", "[cli][bad]") { check_reader("mpc"); }
TEST_CASE("bad input: .poly corpus", "[cli][bad]") { check_reader("poly"); }
TEST_CASE("bad input: MSH ASCII corpus", "[cli][bad]") { check_reader("msh-ascii"); }
TEST_CASE("bad input: MSH binary corpus", "[cli][bad]") { check_reader("msh-binary"); }

TEST_CASE("bad input: the corpus covers every category for every reader", "[cli][bad]") {
  // Case names start with their category. Where a format has no such record the
  // nearest problem stands in (docs/formats.md, "Errors"): .poly has no owners, so
  // owner-missing is a vertex outside the domain and curve-point-owner a free vertex
  // on a segment; a "curve" of .poly is a segment.
  const std::vector<std::string> common = {
      "empty", "magic", "version", "count-large", "count-small", "non-numeric", "nan", "inf",
      "index-range", "index-negative", "curve-one-point", "loop-open", "curves-no-chain",
      "curve-three-uses", "curve-twice-same-patch", "owner-missing", "curve-point-owner",
      "patch-no-loops", "duplicate-points", "self-intersect", "loops-intersect", "hole-outside",
      "huge-count"};
  std::map<std::string, std::vector<std::string>> required;
  for (const char* reader : kReaders) required[reader] = common;
  for (const char* s : {"truncated-header", "truncated-points", "truncated-curves", "truncated-patches"})
    required["mpc"].push_back(s);
  for (const char* s : {"truncated-header", "truncated-vertices", "truncated-segments", "truncated-holes",
                        "truncated-regions"})
    required["poly"].push_back(s);
  for (const char* s : {"truncated-format", "truncated-entities", "truncated-nodes", "truncated-elements",
                        "data-size"}) {
    required["msh-ascii"].push_back(s);
    required["msh-binary"].push_back(s);
  }
  for (const char* s : {"truncated-block", "data-size-block", "data-size-endianness", "huge-count-block"})
    required["msh-binary"].push_back(s);

  std::size_t total = 0;
  for (const char* reader : kReaders) {
    const std::vector<Case> cases = corpus(reader);
    total += cases.size();
    for (const std::string& category : required[reader]) {
      CAPTURE(reader, category);
      const bool found = std::any_of(cases.begin(), cases.end(), [&](const Case& c) {
        return c.name.rfind(category + "-", 0) == 0 || c.name.rfind(category + ".", 0) == 0;
      });
      CHECK(found);
    }
    for (const Case& c : cases) {
      CAPTURE(c.path.string());
      CHECK(fs::exists(c.path.string() + ".expect"));
      CHECK(c.code == 2);
      CHECK(!c.fragment.empty());
    }
  }
  CHECK(total >= 180);
}

TEST_CASE("bad input: unreadable inputs exit 2 and name the file", "[cli][bad]") {
  const Scratch box;
  SECTION("a missing file") {
    const Outcome r = box.run("mesh no-such.mpc -o out.obj");
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, "no-such.mpc: cannot open: No such file or directory"));
    CHECK(box.files().empty());
  }
  SECTION("a missing folder on the way") {
    const Outcome r = box.run("mesh no-such-dir/in.poly -o out.obj");
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, "no-such-dir/in.poly: cannot open"));
    CHECK(box.files().empty());
  }
  SECTION("a directory") {
    fs::create_directories(box.at("folder.mpc"));
    const Outcome r = box.run("mesh folder.mpc -o out.obj");
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, "folder.mpc: cannot read: it is a directory"));
    CHECK(box.files() == std::set<std::string>{"folder.mpc"});
  }
  SECTION("a path through a file, which nobody can open (not even root)") {
    { std::ofstream(box.at("plain")) << kSquareMpc; }
    const Outcome r = box.run("mesh plain/in.mpc -o out.obj");
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, "plain/in.mpc: cannot open: Not a directory"));
    CHECK(box.files() == std::set<std::string>{"plain"});
  }
  // Root reads any file whatever its mode, so this case only runs for other users;
  // the section above is the unreadable input every user meets.
  if (::geteuid() != 0) SECTION("a file without read permission") {
    {
      std::ofstream(box.at("locked.mpc")) << kSquareMpc;
    }
    fs::permissions(box.at("locked.mpc"), fs::perms::none);
    const Outcome r = box.run("mesh locked.mpc -o out.obj");
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, "locked.mpc: cannot open: Permission denied"));
    CHECK(box.files() == std::set<std::string>{"locked.mpc"});
  }
  SECTION("an unknown extension") {
    { std::ofstream(box.at("in.txt")) << kSquareMpc; }
    const Outcome r = box.run("mesh in.txt -o out.obj");
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(contains(r.err, "in.txt: unknown input format '.txt'"));
    CHECK(box.files() == std::set<std::string>{"in.txt"});
  }
}

TEST_CASE("bad input: an output folder that does not exist fails with a message, writes nothing",
          "[cli][bad]") {
  const Scratch box;
  { std::ofstream(box.at("in.mpc")) << kSquareMpc; }
  for (const char* args : {"mesh in.mpc -o no-such-dir/out.obj",
                           "mesh in.mpc -o out.obj --report no-such-dir/report.json",
                           "generate square-lattice --n 4 -o no-such-dir/lattice.mpc"}) {
    CAPTURE(args);
    const Outcome r = box.run(args);
    CAPTURE(r.err);
    CHECK((r.code == 1 || r.code == 2));
    CHECK(contains(r.err, "no-such-dir/"));
    CHECK(contains(r.err, "does not exist"));
    CHECK(box.files() == std::set<std::string>{"in.mpc"});
  }
}

TEST_CASE("bad input: a full disk (/dev/full) fails with a message, leaves no partial file",
          "[cli][bad]") {
  REQUIRE(fs::exists("/dev/full"));  // every Linux has it
  const Scratch box;
  { std::ofstream(box.at("in.mpc")) << kSquareMpc; }
  // The output name must end in a mesh extension: a link to /dev/full.
  fs::create_symlink("/dev/full", box.at("full.obj"));
  SECTION("the mesh") {
    const Outcome r = box.run("mesh in.mpc -o full.obj");
    CAPTURE(r.err);
    CHECK(r.code == 1);
    CHECK(contains(r.err, "full.obj: cannot write: No space left on device"));
    CHECK(box.files() == std::set<std::string>{"in.mpc", "full.obj"});
  }
  SECTION("the report, after the mesh was written: the mesh is taken back") {
    const Outcome r = box.run("mesh in.mpc -o out.obj --report /dev/full");
    CAPTURE(r.err);
    CHECK(r.code == 1);
    CHECK(contains(r.err, "/dev/full: cannot write: No space left on device"));
    CHECK(box.files() == std::set<std::string>{"in.mpc", "full.obj"});
  }
  SECTION("a generated model") {
    fs::create_symlink("/dev/full", box.at("full.mpc"));
    const Outcome r = box.run("generate square-lattice --n 20 -o full.mpc");
    CAPTURE(r.err);
    CHECK(r.code == 1);
    CHECK(contains(r.err, "full.mpc: cannot write: No space left on device"));
    CHECK(box.files() == std::set<std::string>{"in.mpc", "full.obj", "full.mpc"});
  }
}

TEST_CASE("bad input: a full file system fails with a message, leaves no file or temporary",
          "[cli][bad]") {
  // A 64 KiB tmpfs when this process may mount one (root in a container usually
  // may); otherwise a 32 KiB file-size limit (ulimit -f, SIGXFSZ ignored so that
  // the write fails with EFBIG) stands in for the full file system.
  const Scratch box;
  const fs::path small = box.at("small");
  fs::create_directories(small);
  const bool mounted = ::geteuid() == 0 && ::mount("tmpfs", small.c_str(), "tmpfs", 0, "size=64k") == 0;
  struct Unmount {
    fs::path dir;
    bool mounted;
    ~Unmount() {
      if (mounted) ::umount2(dir.c_str(), MNT_DETACH);
    }
  } unmount{small, mounted};
  const std::string limit = mounted ? "" : "trap '' XFSZ; ulimit -f 64; ";
  const std::string why = mounted ? "No space left on device" : "File too large";
  const Outcome big = box.run("generate square-lattice --n 100 -o lattice.mpc");
  REQUIRE(big.code == 0);
  // About 10^4 points: the MPC text is well over 64 KiB, and so is its mesh.
  const Outcome g = box.run("generate square-lattice --n 100 -o small/lattice.mpc", limit);
  CAPTURE(g.err);
  CHECK(g.code == 1);
  CHECK(contains(g.err, "small/lattice.mpc: cannot write: " + why));
  CHECK(box.files(small).empty());

  const Outcome r = box.run("mesh lattice.mpc -o small/out.obj", limit);
  CAPTURE(r.err);
  CHECK(r.code == 1);
  CHECK(contains(r.err, "small/out.obj: cannot write: " + why));
  CHECK(box.files(small).empty());
}
