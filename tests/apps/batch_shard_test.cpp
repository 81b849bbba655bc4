// `sdmesh batch --shard I/N` (job arrays without MPI) and `--resume` (a killed run
// restarted): each runs the built CLI and compares its files and table with one
// whole batch.
#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>

#include "shell_run.h"
#include "temp_dir.h"

#ifndef SDMESH_CLI_PATH
#error "SDMESH_CLI_PATH must name the sdmesh binary"
#endif

namespace fs = std::filesystem;
using sdmesh::test::ShellRun;

namespace {

const std::string kCli = sdmesh::test::quoted(SDMESH_CLI_PATH);

/// Six small models of different sizes and a broken one in dir, listed in
/// dir/list.txt in this order: torus, cuboid, holes1, cap, holes2, bad, lattice.
std::vector<std::string> write_inputs(const fs::path& dir) {
  sdmesh::write_mpc((dir / "torus.mpc").string(), sdmesh::generate_torus(0.6));
  sdmesh::write_mpc((dir / "cuboid.mpc").string(), sdmesh::generate_cylinder_cuboid(0.25));
  sdmesh::write_mpc((dir / "holes1.mpc").string(), sdmesh::generate_plane_holes(0.08, 1));
  sdmesh::write_mpc((dir / "cap.mpc").string(), sdmesh::generate_sphere_cap(0.3));
  sdmesh::write_mpc((dir / "holes2.mpc").string(), sdmesh::generate_plane_holes(0.06, 2));
  sdmesh::write_file_atomic((dir / "bad.mpc").string(), "mpc 1\npoints 2\n0 0 0 -1\n");
  sdmesh::write_mpc((dir / "lattice.mpc").string(), sdmesh::generate_square_lattice(6, 1));
  const std::vector<std::string> names{"torus.mpc", "cuboid.mpc", "holes1.mpc", "cap.mpc",
                                       "holes2.mpc", "bad.mpc",    "lattice.mpc"};
  std::string list = "# the inputs\n";
  for (const std::string& n : names) list += n + "\n";
  sdmesh::write_file_atomic((dir / "list.txt").string(), list);
  return names;
}

}  // namespace

TEST_CASE("batch --shard: the shards mesh every input exactly once, as the whole batch does",
          "[cli][batch][shard]") {
  const sdmesh::test::TempDir box("shard");
  const std::vector<std::string> names = write_inputs(box.path());
  fs::create_directories(box.path() / "whole");
  const ShellRun whole = sdmesh::test::shell_run(box.path(), kCli + " batch list.txt -o whole --keep-going --threads 1");
  CAPTURE(whole.out, whole.err);
  REQUIRE(whole.code == 2);  // bad.mpc
  const auto whole_rows = sdmesh::test::table_rows(whole.out);
  REQUIRE(whole_rows.size() == names.size());
  const auto whole_files = sdmesh::test::folder_bytes(box.path() / "whole");
  REQUIRE(whole_files.size() == names.size() - 1);

  for (const int n : {1, 3, 4}) {
    CAPTURE(n);
    const fs::path dir = box.path() / ("shards" + std::to_string(n));
    fs::create_directories(dir);
    std::map<std::string, int> shard_of;  // input -> the shard whose table holds it
    std::map<std::string, std::string> rows;
    for (int i = 0; i < n; ++i) {
      const std::string shard = std::to_string(i) + "/" + std::to_string(n);
      const ShellRun r = sdmesh::test::shell_run(
          box.path(), kCli + " batch list.txt -o " + dir.filename().string() + " --keep-going --threads 1 --shard " + shard);
      CAPTURE(shard, r.out, r.err);
      const auto mine = sdmesh::test::table_rows(r.out);
      REQUIRE(!mine.empty());
      // Exit codes as for a batch of the shard's inputs: 2 only where bad.mpc is.
      CHECK(r.code == (mine.count("bad.mpc") ? 2 : 0));
      for (const auto& [input, row] : mine) {
        CHECK(shard_of.emplace(input, i).second);  // in no other shard
        rows[input] = row;
      }
    }
    CHECK(rows == whole_rows);  // every input once, with the whole batch's figures
    CHECK(sdmesh::test::folder_bytes(dir) == whole_files);  // byte for byte
  }
  for (const char* bad : {"3/3", "1", "a/2", "0/0", "-1/2", "1/2x", "/"}) {
    CAPTURE(bad);
    const ShellRun r = sdmesh::test::shell_run(box.path(), kCli + " batch list.txt -o whole --shard '" + bad + "'");
    CHECK(r.code == 2);
    CHECK(r.err.rfind("sdmesh: error: option '--shard' must be I/N with 0 <= I < N", 0) == 0);
  }
}

TEST_CASE("batch --resume: complete outputs are kept, the rest meshed, stale temporaries removed",
          "[cli][batch][resume]") {
  const sdmesh::test::TempDir box("resume");
  const std::vector<std::string> names = write_inputs(box.path());
  fs::create_directories(box.path() / "whole");
  fs::create_directories(box.path() / "out");
  const ShellRun whole = sdmesh::test::shell_run(box.path(), kCli + " batch list.txt -o whole --keep-going --threads 1");
  REQUIRE(whole.code == 2);
  const auto whole_files = sdmesh::test::folder_bytes(box.path() / "whole");

  // What a run killed half-way leaves: some outputs complete (renamed into place),
  // one input's temporary, the others nothing. The kept outputs get a time stamp in
  // the past: a rewrite would renew it.
  const fs::path out = box.path() / "out";
  const auto past = fs::file_time_type::clock::now() - std::chrono::hours(24);
  for (const char* kept : {"torus.obj", "holes1.obj", "lattice.obj"}) {
    fs::copy_file(box.path() / "whole" / kept, out / kept);
    fs::last_write_time(out / kept, past);
  }
  sdmesh::write_file_atomic((out / "cuboid.obj.tmp.4242.0").string(), "v 0 0");

  const ShellRun r = sdmesh::test::shell_run(box.path(), kCli + " batch list.txt -o out --keep-going --resume --threads 1");
  CAPTURE(r.out, r.err);
  CHECK(r.code == 2);  // bad.mpc is redone, and fails again
  const auto rows = sdmesh::test::table_rows(r.out);
  REQUIRE(rows.size() == names.size());
  for (const char* kept : {"torus.mpc", "holes1.mpc", "lattice.mpc"}) CHECK(rows.at(kept) == "- - ok (output exists)");
  CHECK(rows.at("cuboid.mpc") == sdmesh::test::table_rows(whole.out).at("cuboid.mpc"));
  CHECK(r.out.find("6 of 7 inputs ok") != std::string::npos);
  for (const char* kept : {"torus.obj", "holes1.obj", "lattice.obj"}) CHECK(fs::last_write_time(out / kept) == past);
  CHECK(sdmesh::test::folder_bytes(out) == whole_files);  // the temporary is gone too

  // Everything done: nothing is meshed again.
  const ShellRun again = sdmesh::test::shell_run(box.path(), kCli + " batch list.txt -o out --resume --threads 1");
  CHECK(again.code == 2);
  for (const auto& [input, row] : sdmesh::test::table_rows(again.out))
    if (input != "bad.mpc") CHECK(row == "- - ok (output exists)");
}
