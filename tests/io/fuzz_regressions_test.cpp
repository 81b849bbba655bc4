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
