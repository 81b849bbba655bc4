// `sdmesh` restarts itself with glibc's heap on transparent huge pages
// (apps/cli.h: restart_with_huge_heap): the restart happens where the kernel gives
// huge pages on request, and changes nothing else (arguments, exit codes, messages,
// output bytes); GLIBC_TUNABLES naming the tunable keeps the caller's choice.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>

#include "shell_run.h"
#include "temp_dir.h"

#ifndef SDMESH_CLI_PATH
#error "SDMESH_CLI_PATH must name the sdmesh binary"
#endif

namespace {

const std::string kCli = sdmesh::test::quoted(SDMESH_CLI_PATH);

// The CLI is built as this test is: a sanitizer's allocator ignores the tunable.
constexpr bool kSanitized =
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    true;
#else
    false;
#endif

bool kernel_gives_on_request() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  return std::getline(in, mode) && mode.find("[madvise]") != std::string::npos;
}

std::string flag(bool on) { return std::string("\"heap_huge_pages\": ") + (on ? "true" : "false"); }

}  // namespace

TEST_CASE("cli: sdmesh restarts with its heap on huge pages, and the restart changes nothing else",
          "[cli][memory]") {
  const sdmesh::test::TempDir box("huge");
  sdmesh::write_mpc((box.path() / "holes.mpc").string(), sdmesh::generate_plane_holes(0.02, 3));
  sdmesh::write_file_atomic((box.path() / "bad.mpc").string(), "mpc 1\npoints 2\n0 0 0 -1\n1 x 0 -1\n");
  const bool expected = kernel_gives_on_request() && !kSanitized;

  const auto mesh = [&](const std::string& env, const std::string& name) {
    return sdmesh::test::shell_run(box.path(), env + " " + kCli + " mesh holes.mpc -o " + name +
                                                   ".obj --threads 2 --report " + name + ".json");
  };
  const auto ran = mesh("env -u GLIBC_TUNABLES", "restarted");
  const auto kept = mesh("env GLIBC_TUNABLES=glibc.malloc.hugetlb=0", "kept");
  // Another tunable of the caller's: the restart adds ours beside it.
  const auto beside = mesh("env GLIBC_TUNABLES=glibc.malloc.arena_max=8", "beside");
  REQUIRE(ran.code == 0);
  REQUIRE(kept.code == 0);
  REQUIRE(beside.code == 0);
  const std::string obj = sdmesh::test::file_bytes(box.path() / "restarted.obj");
  CHECK(obj.size() > 1000);
  CHECK(sdmesh::test::file_bytes(box.path() / "kept.obj") == obj);
  CHECK(sdmesh::test::file_bytes(box.path() / "beside.obj") == obj);
  // One summary line, as without the restart.
  CHECK(std::count(ran.out.begin(), ran.out.end(), '\n') == 1);
  CHECK(std::count(kept.out.begin(), kept.out.end(), '\n') == 1);
  CHECK(sdmesh::test::file_bytes(box.path() / "restarted.json").find(flag(expected)) != std::string::npos);
  CHECK(sdmesh::test::file_bytes(box.path() / "beside.json").find(flag(expected)) != std::string::npos);
  CHECK(sdmesh::test::file_bytes(box.path() / "kept.json").find(flag(false)) != std::string::npos);

  // Bad input after the restart: the same exit code, the message naming the file
  // and line, no output.
  const auto bad = sdmesh::test::shell_run(box.path(), "env -u GLIBC_TUNABLES " + kCli + " mesh bad.mpc -o bad.obj");
  CHECK(bad.code == 2);
  CHECK(bad.err.find("bad.mpc") != std::string::npos);
  CHECK(bad.err.find("line 4") != std::string::npos);
  CHECK(!std::filesystem::exists(box.path() / "bad.obj"));
}
