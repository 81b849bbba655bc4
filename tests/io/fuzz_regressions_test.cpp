// Replays every fuzz seed (tests/fuzz/corpus/<target>/) and every input a fuzzer
// once crashed on (tests/fuzz/regressions/<target>/) through the same target bodies
// the libFuzzer build runs (tests/fuzz/fuzz_targets.cpp), so that the findings stay
// fixed in the ordinary gcc build too. Each input must be accepted or rejected with
// a typed sdmesh::Error; a crash or sanitizer report fails the run itself.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_targets.h"

namespace fs = std::filesystem;

namespace {

const fs::path kFuzzDir = SDMESH_FUZZ_DIR;

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // a stable order for the report
  return files;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs target on every file under root/<target>; returns how many it ran.
std::size_t replay(const fs::path& root) {
  std::size_t n = 0;
  for (const std::string& target : sdmesh::fuzz::target_names()) {
    for (const fs::path& file : files_under(root / target)) {
      CAPTURE(target, file.string());
      const std::string bytes = read_bytes(file);
      try {
        sdmesh::fuzz::run_target(target, bytes);
      } catch (const std::exception& e) {
        FAIL_CHECK("untyped exception or finding: " << e.what());
      }
      ++n;
    }
  }
  return n;
}

}  // namespace

TEST_CASE("fuzz seed corpus: every reader and the mesher accept or reject each seed cleanly",
          "[io][fuzz]") {
  CHECK(replay(kFuzzDir / "corpus") >= sdmesh::fuzz::target_names().size());
}

TEST_CASE("fuzz regressions: inputs that once crashed a fuzz target end cleanly", "[io][fuzz]") {
  replay(kFuzzDir / "regressions");
}

// Open findings outside io/ (described in docs/architecture.md, Reliability): some
// hang, so each runs through the CLI in a child process under `timeout`; it must
// end with exit 0, 2 or 3. [open] keeps them out of the sanitizer runs until fixed.
TEST_CASE("fuzz open findings (not fixed yet) end within 10 s through the CLI",
          "[io][fuzz][open][!mayfail]") {
  const fs::path scratch = fs::temp_directory_path() / ("sdmesh_fuzz_open_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  for (const fs::path& file : files_under(kFuzzDir / "regressions" / "open" / "mesh")) {
    CAPTURE(file.string());
    const std::string command = "timeout 10 '" + std::string(SDMESH_CLI_PATH) + "' mesh '" +
                                file.string() + "' -o '" + (scratch / "out.obj").string() +
                                "' >/dev/null 2>&1";
    const int status = std::system(command.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    CHECK((code == 0 || code == 2 || code == 3));
  }
  fs::remove_all(scratch);
}
