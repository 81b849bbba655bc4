// sdmesh-mpi end to end (distributed/): mpirun --oversubscribe -np 2 and -np 3 on
// loopback against the single-node CLI, byte for byte: mesh of multipatch models
// (and a patch that fails on another rank), batch with a broken input, with and
// without --keep-going, a killed run resumed.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <catch2/catch.hpp>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>

#include "shell_run.h"
#include "test_models.h"
#include "temp_dir.h"

namespace fs = std::filesystem;
using sdmesh::test::file_bytes;
using sdmesh::test::folder_bytes;
using sdmesh::test::quoted;
using sdmesh::test::shell_run;
using sdmesh::test::ShellRun;
using sdmesh::test::table_rows;

namespace {

const std::string kCli = quoted(SDMESH_CLI_PATH);

/// `mpirun ... -np K sdmesh-mpi` on loopback, as root too.
std::string mpi(int k) {
  return "OMPI_MCA_rmaps_base_oversubscribe=1 " + quoted(SDMESH_MPIEXEC) +
         " --allow-run-as-root --oversubscribe --bind-to none --mca btl self,vader -np " + std::to_string(k) + " " +
         quoted(SDMESH_MPI_PATH);
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// Two patches far apart: a 21x21 grid at z = 5 (the larger: rank 0's) and a loop
/// around a ball full of points (rank 1's), which has no surface to mesh.
std::string failing_model() {
  std::string points, grid_loop;
  int n_points = 0;
  const auto point = [&](double x, double y, double z, int owner) {
    points += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " " + std::to_string(owner) + "\n";
    return n_points++;
  };
  const int n = 20;
  std::vector<int> at((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      at[j * (n + 1) + i] = point(1.0 * i / n, 1.0 * j / n, 5, i == 0 || j == 0 || i == n || j == n ? -1 : 0);
  std::vector<int> loop;
  for (int i = 0; i < n; ++i) loop.push_back(at[i]);
  for (int j = 0; j < n; ++j) loop.push_back(at[j * (n + 1) + n]);
  for (int i = n; i > 0; --i) loop.push_back(at[n * (n + 1) + i]);
  for (int j = n; j > 0; --j) loop.push_back(at[j * (n + 1)]);
  std::string curves = std::to_string(loop.size() + 1);
  for (const int v : loop) curves += " " + std::to_string(v);
  curves += " " + std::to_string(loop[0]) + "\n41";
  const int first = n_points;
  for (int i = 0; i < 40; ++i) point(std::cos(i * M_PI / 20), std::sin(i * M_PI / 20), 0, -1);
  for (int i = 0; i < 40; ++i) curves += " " + std::to_string(first + i);
  curves += " " + std::to_string(first) + "\n";
  points += sdmesh::test::ball_cloud_records(300, 7, 1);
  n_points += 300;
  return "mpc 1\npoints " + std::to_string(n_points) + "\n" + points + "curves 2\n" + curves +
         "patches 2\n1 1 1 1\n2 1 1 2\n";
}

/// A batch of small models, a broken one among them, in dir/list.txt.
std::vector<std::string> write_batch(const fs::path& dir) {
  sdmesh::write_mpc((dir / "torus.mpc").string(), sdmesh::generate_torus(0.5));
  sdmesh::write_mpc((dir / "cuboid.mpc").string(), sdmesh::generate_cylinder_cuboid(0.25));
  sdmesh::write_mpc((dir / "holes.mpc").string(), sdmesh::generate_plane_holes(0.06, 3));
  sdmesh::write_file_atomic((dir / "broken.mpc").string(), "mpc 1\npoints 2\n0 0 0 -1\n");
  sdmesh::write_mpc((dir / "cap.mpc").string(), sdmesh::generate_sphere_cap(0.25));
  sdmesh::write_mpc((dir / "cylsph.mpc").string(), sdmesh::generate_cylinder_sphere(0.35));
  const std::vector<std::string> names{"torus.mpc", "cuboid.mpc", "holes.mpc", "broken.mpc", "cap.mpc", "cylsph.mpc"};
  std::string list;
  for (const std::string& name : names) list += name + "\n";
  sdmesh::write_file_atomic((dir / "list.txt").string(), list);
  return names;
}

}  // namespace

TEST_CASE("sdmesh-mpi mesh: the same file as sdmesh mesh, byte for byte, on 2 and 3 ranks", "[mpi]") {
  const sdmesh::test::TempDir box("mpi-mesh");
  sdmesh::write_mpc(box.at("cuboid.mpc"), sdmesh::generate_cylinder_cuboid(0.2));  // 10 patches
  sdmesh::write_mpc(box.at("torus.mpc"), sdmesh::generate_torus(0.4));             // 8 patches
  for (const auto& [model, ext] : std::vector<std::pair<std::string, std::string>>{{"cuboid", ".msh"}, {"torus", ".obj"}}) {
    const ShellRun one = shell_run(box.path(), kCli + " mesh " + model + ".mpc -o " + model + "-1" + ext + " --threads 1");
    REQUIRE(one.code == 0);
    const std::string expected = file_bytes(box.path() / (model + "-1" + ext));
    REQUIRE(!expected.empty());
    for (const int k : {2, 3}) {
      CAPTURE(model, k);
      const std::string out = model + "-" + std::to_string(k) + ext;
      const ShellRun r = shell_run(box.path(), mpi(k) + " mesh " + model + ".mpc -o " + out + " --threads-per-rank 1");
      CAPTURE(r.out, r.err);
      REQUIRE(r.code == 0);
      CHECK(contains(r.out, model + ".mpc: "));
      CHECK(file_bytes(box.path() / out) == expected);
    }
  }
}

TEST_CASE("sdmesh-mpi mesh: a patch failing on another rank, bad input and bad usage fail as sdmesh mesh does",
          "[mpi]") {
  const sdmesh::test::TempDir box("mpi-mesh-fail");
  sdmesh::write_file_atomic(box.at("two.mpc"), failing_model());
  sdmesh::write_file_atomic(box.at("bad.mpc"), "mpc 1\npoints 3\n0 0 0 -1\n");
  const ShellRun one = shell_run(box.path(), kCli + " mesh two.mpc -o one.obj --debug-front one-front.obj");
  REQUIRE(one.code == 3);
  REQUIRE(contains(one.err, "sdmesh: error: meshing failed: patch 1: front could not close"));
  const ShellRun two = shell_run(box.path(), mpi(2) + " mesh two.mpc -o two.obj --debug-front two-front.obj");
  CAPTURE(two.err);
  CHECK(two.code == 3);
  CHECK(two.err.rfind(one.err, 0) == 0);  // the same message first (mpirun adds its notice)
  CHECK(file_bytes(box.path() / "two-front.obj") == file_bytes(box.path() / "one-front.obj"));
  CHECK(!fs::exists(box.path() / "two.obj"));

  const ShellRun bad1 = shell_run(box.path(), kCli + " mesh bad.mpc -o b.obj");
  const ShellRun bad3 = shell_run(box.path(), mpi(3) + " mesh bad.mpc -o b.obj");
  CAPTURE(bad1.err, bad3.err);
  REQUIRE(bad1.code == 2);
  CHECK(bad3.code == 2);
  CHECK(bad3.err.rfind(bad1.err, 0) == 0);
  CHECK(contains(bad3.err, "bad.mpc: line "));

  const ShellRun usage = shell_run(box.path(), mpi(2) + " mesh two.mpc -o u.obj --threads 2");
  CHECK(usage.code == 2);
  CHECK(contains(usage.err, "sdmesh: error: 'mesh': The following arguments were not expected: 2 --threads (see: sdmesh-mpi mesh --help)"));
  CHECK(!fs::exists(box.path() / "b.obj"));
  CHECK(!fs::exists(box.path() / "u.obj"));
}

TEST_CASE("sdmesh-mpi mesh --partitioned: Gmsh merges the parts into the mesh sdmesh mesh writes", "[mpi][gmsh]") {
  const sdmesh::test::TempDir box("mpi-parts");
  REQUIRE(shell_run(box.path(), "/usr/bin/python3 -c 'import gmsh'").code == 0);  // python3-gmsh: scripts/setup.sh
  sdmesh::write_mpc(box.at("cuboid.mpc"), sdmesh::generate_cylinder_cuboid(0.2));
  sdmesh::write_mpc(box.at("torus.mpc"), sdmesh::generate_torus(0.4));
  // inward: every patch of the closed cuboid flipped, so the parts' loops run backwards.
  for (const auto& [model, k, orientation] : std::vector<std::tuple<std::string, int, std::string>>{
           {"cuboid", 3, "inward"}, {"torus", 2, "outward"}}) {
    CAPTURE(model, k, orientation);
    const std::string flags = " --orientation " + orientation;
    REQUIRE(shell_run(box.path(), kCli + " mesh " + model + ".mpc -o " + model + ".msh" + flags).code == 0);
    const ShellRun r = shell_run(box.path(), mpi(k) + " mesh " + model + ".mpc -o " + model + "-p.msh --partitioned" +
                                                 flags + " --threads-per-rank 1");
    CAPTURE(r.out, r.err);
    REQUIRE(r.code == 0);
    std::string parts;
    for (int i = 1; i <= k; ++i) {
      const std::string part = model + "-p_" + std::to_string(i) + ".msh";
      CHECK(fs::is_regular_file(box.path() / part));
      CHECK(contains(r.out, " " + part));
      parts += " " + part;
    }
    CHECK(!fs::exists(box.path() / (model + "-p.msh")));
    CHECK(!fs::exists(box.path() / (model + "-p_" + std::to_string(k + 1) + ".msh")));
    const ShellRun same = shell_run(box.path(), quoted(SDMESH_MSH_PARTS_EQUAL) + " " + model + ".msh" + parts);
    CAPTURE(same.out, same.err);
    CHECK(same.code == 0);
    CHECK(contains(same.out, "elements"));
  }
  // A failing patch: the same error as sdmesh mesh, and no part left.
  sdmesh::write_file_atomic(box.at("two.mpc"), failing_model());
  const ShellRun one = shell_run(box.path(), kCli + " mesh two.mpc -o two.msh");
  const ShellRun failed = shell_run(box.path(), mpi(2) + " mesh two.mpc -o two-p.msh --partitioned");
  CAPTURE(failed.err);
  CHECK(failed.code == 3);
  CHECK(failed.err.rfind(one.err, 0) == 0);
  CHECK(!fs::exists(box.path() / "two-p_1.msh"));
  CHECK(!fs::exists(box.path() / "two-p_2.msh"));
  const ShellRun obj = shell_run(box.path(), mpi(2) + " mesh torus.mpc -o t.obj --partitioned");
  CHECK(obj.code == 2);
  CHECK(contains(obj.err, "sdmesh: error: --partitioned writes .msh parts"));
}

TEST_CASE("sdmesh-mpi batch: every good output as sdmesh batch writes it, with a broken input", "[mpi]") {
  const sdmesh::test::TempDir box("mpi-batch");
  const std::vector<std::string> names = write_batch(box.path());
  fs::create_directories(box.path() / "one");
  const ShellRun one = shell_run(box.path(), kCli + " batch list.txt -o one --keep-going --threads 1");
  REQUIRE(one.code == 2);
  const auto expected_files = folder_bytes(box.path() / "one");
  const auto expected_rows = table_rows(one.out);
  REQUIRE(expected_files.size() == names.size() - 1);
  REQUIRE(expected_rows.size() == names.size());
  for (const int k : {2, 3}) {
    CAPTURE(k);
    const fs::path dir = box.path() / ("k" + std::to_string(k));
    fs::create_directories(dir);
    const ShellRun r = shell_run(box.path(), mpi(k) + " batch list.txt -o " + dir.filename().string() +
                                                 " --keep-going --threads-per-rank 1");
    CAPTURE(r.out, r.err);
    CHECK(r.code == 2);
    CHECK(table_rows(r.out) == expected_rows);
    CHECK(folder_bytes(dir) == expected_files);
    // The failure names the input and the rank that had it.
    CHECK(contains(r.err, "sdmesh: error: broken.mpc: line "));
    CHECK(contains(r.err, " (rank "));
  }
  // Without --keep-going: no input starts after the failure, and whatever was
  // written is whole (the same bytes); the exit code is the failed input's.
  fs::create_directories(box.path() / "stop");
  const ShellRun stop = shell_run(box.path(), mpi(2) + " batch list.txt -o stop --threads-per-rank 1");
  CAPTURE(stop.out, stop.err);
  CHECK(stop.code == 2);
  for (const auto& [name, bytes] : folder_bytes(box.path() / "stop")) {
    CAPTURE(name);
    CHECK(bytes == expected_files.at(name));
  }
}

TEST_CASE("sdmesh-mpi batch --resume: a killed run restarts without redoing finished inputs", "[mpi]") {
  const sdmesh::test::TempDir box("mpi-resume");
  const std::vector<std::string> names = write_batch(box.path());
  fs::create_directories(box.path() / "one");
  REQUIRE(shell_run(box.path(), kCli + " batch list.txt -o one --keep-going --threads 1").code == 2);
  const auto expected_files = folder_bytes(box.path() / "one");

  // A run killed half-way (kill -9 of mpirun, or of one rank, which makes mpirun
  // end the job): some outputs renamed into place, a temporary of one in progress.
  const fs::path out = box.path() / "out";
  fs::create_directories(out);
  const auto past = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const char* done : {"torus.obj", "cap.obj"}) {
    fs::copy_file(box.path() / "one" / done, out / done);
    fs::last_write_time(out / done, past);
  }
  sdmesh::write_file_atomic((out / "cuboid.obj.tmp.777.0").string(), "v 1 2");
  const ShellRun r = shell_run(box.path(), mpi(3) + " batch list.txt -o out --keep-going --resume --threads-per-rank 1");
  CAPTURE(r.out, r.err);
  CHECK(r.code == 2);
  const auto rows = table_rows(r.out);
  REQUIRE(rows.size() == names.size());
  CHECK(rows.at("torus.mpc") == "- - ok (output exists)");
  CHECK(rows.at("cap.mpc") == "- - ok (output exists)");
  CHECK(contains(rows.at("cuboid.mpc"), " ok"));
  for (const char* done : {"torus.obj", "cap.obj"}) CHECK(fs::last_write_time(out / done) == past);
  CHECK(folder_bytes(out) == expected_files);

  // A real kill: -9 to one rank (a child of mpirun) as soon as the first of six
  // inputs is written; mpirun then ends the job. Then --resume. (Inputs big enough
  // that the other five are not all done before the kill lands, on a busy machine
  // too: at 30 000 triangles a loaded run once finished them all first.)
  sdmesh::write_mpc(box.at("cap.mpc"), sdmesh::generate_sphere_cap(sdmesh::sphere_cap_rho_for_triangles(200000)));
  REQUIRE(shell_run(box.path(), kCli + " mesh cap.mpc -o cap.obj --threads 1").code == 0);
  const std::string expected = file_bytes(box.path() / "cap.obj");
  std::string slow;
  for (int i = 1; i <= 6; ++i) {
    fs::copy_file(box.path() / "cap.mpc", box.path() / ("s" + std::to_string(i) + ".mpc"));
    slow += "s" + std::to_string(i) + ".mpc\n";
  }
  sdmesh::write_file_atomic(box.at("slow.txt"), slow);
  const fs::path killed = box.path() / "killed";
  fs::create_directories(killed);
  const ShellRun k = shell_run(box.path(), mpi(2) + " batch slow.txt -o killed --threads-per-rank 1 & pid=$!; "
                                           "for i in $(seq 1 2000); do ls killed | grep -q 'obj$' && break; sleep 0.005; done; "
                                           "rank=$(pgrep -P $pid | tail -n 1); [ -n \"$rank\" ] && kill -9 $rank; "
                                           "wait $pid; echo \"mpirun: $?\"");
  CAPTURE(k.out, k.err);
  REQUIRE(k.code == 0);
  CHECK(contains(k.err, "exited on signal 9"));
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::directory_iterator(killed))
    if (e.path().extension() == ".obj") before[e.path().filename().string()] = e.last_write_time();
  CHECK(!before.empty());
  CHECK(before.size() < 6);  // the kill came mid-batch
  const ShellRun resumed = shell_run(box.path(), mpi(2) + " batch slow.txt -o killed --resume --threads-per-rank 1");
  CAPTURE(resumed.out, resumed.err);
  CHECK(resumed.code == 0);
  const auto after = folder_bytes(killed);
  REQUIRE(after.size() == 6);  // every input, and no temporary left
  for (const auto& [name, bytes] : after) {
    CAPTURE(name);
    CHECK(bytes == expected);
  }
  const auto resumed_rows = table_rows(resumed.out);
  for (const auto& [name, time] : before) {
    CAPTURE(name);
    CHECK(fs::last_write_time(killed / name) == time);  // not redone
    CHECK(resumed_rows.at(fs::path(name).stem().string() + ".mpc") == "- - ok (output exists)");
  }
}
