// sdmesh::mesh_files (sdmesh/batch.h): inputs meshed on the library's arena, each
// failure kept as its own input's result, the keep-going and exit-status rules of
// `sdmesh batch`, outputs identical to meshing each input alone.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <sdmesh/batch.h>
#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "temp_dir.h"
#include "test_models.h"

using namespace sdmesh;
namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A loop around the equator of a ball filled with points: no surface to mesh, the
/// front cannot close (MeshError).
Model ball_cloud() {
  Model m;
  Curve loop;
  for (std::uint32_t i = 0; i < 40; ++i) {
    const double a = 2 * M_PI * i / 40;
    m.points.push_back({std::cos(a), std::sin(a), 0});
    m.owner.push_back(-1);
    loop.points.push_back(i);
  }
  loop.points.push_back(0);
  test::Rng rng(7);
  while (m.points.size() < 1040) {
    const Point3 q{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (q.x * q.x + q.y * q.y + q.z * q.z > 0.8) continue;
    m.points.push_back(q);
    m.owner.push_back(0);
  }
  m.curves.push_back(loop);
  m.patches.push_back(Patch{1, {Loop{{CurveRef{0, false}}}}, {}});
  return m;
}

/// Input files in dir: a plane model, a torus, another plane model, a malformed
/// file (bad.mpc) and a cloud that cannot be meshed (ball.mpc).
struct Inputs {
  explicit Inputs(const test::TempDir& dir) : dir(dir) {
    write_mpc(dir.at("a.mpc"), generate_plane_holes(0.05, 1));
    write_mpc(dir.at("t.mpc"), generate_torus(0.5));
    write_mpc(dir.at("c.mpc"), generate_plane_holes(0.04, 2));
    std::ofstream(dir.at("bad.mpc")) << "mpx 1\npoints 1\n0 0 0 -1\ncurves 0\npatches 0\n";
    write_mpc(dir.at("ball.mpc"), ball_cloud());
    fs::create_directories(dir.path() / "out");
  }
  /// Jobs for the stems given, each written to out/STEM.ext.
  std::vector<FileJob> jobs(const std::vector<std::string>& stems, const std::string& ext = ".obj") const {
    std::vector<FileJob> list;
    for (const std::string& s : stems) list.push_back({dir.at(s + ".mpc"), dir.at("out/" + s + ext)});
    return list;
  }
  /// What mesh() + write_mesh() write for the input STEM alone.
  std::string alone(const std::string& stem, const std::string& ext = ".obj") const {
    const Model model = read_model(dir.at(stem + ".mpc"));
    const MeshResult r = mesh(model);
    REQUIRE(validate(model, r).ok());
    const std::string path = dir.at(stem + "-alone" + ext);
    write_mesh(path, model, r);
    return read_text(path);
  }
  const test::TempDir& dir;
};

std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("mesh_files: keep_going meshes around a broken input, outputs as meshed alone", "[parallel][batch]") {
  const test::TempDir dir("mesh-files");
  const Inputs in(dir);
  for (int threads : {1, 2, 3}) {
    CAPTURE(threads);
    fs::remove_all(dir.path() / "out");
    fs::create_directories(dir.path() / "out");
    FilesOptions options;
    options.threads = threads;
    options.keep_going = true;
    const FilesResult r = mesh_files(in.jobs({"t", "bad", "a", "c"}), options);
    REQUIRE(r.files.size() == 4);
    CHECK(r.files[0].status == FileStatus::ok);
    CHECK(r.files[1].status == FileStatus::bad_input);
    CHECK(r.files[2].status == FileStatus::ok);
    CHECK(r.files[3].status == FileStatus::ok);
    CHECK(r.status == FileStatus::bad_input);
    CHECK(r.n_ok() == 3);
    CHECK(r.files[1].message.find("bad.mpc: line 1") != std::string::npos);
    CHECK(r.files[1].n_points == 0);
    CHECK(r.files[0].n_points == read_model(dir.at("t.mpc")).n_points());
    CHECK(r.files[0].message.empty());
    CHECK(r.files[0].n_triangles > r.files[0].n_points);  // a closed torus: 2n triangles
    // The broken input left nothing; the others are what meshing each alone writes.
    CHECK(names_in(dir.path() / "out") == std::vector<std::string>{"a.obj", "c.obj", "t.obj"});
    for (const char* stem : {"t", "a", "c"}) {
      CAPTURE(stem);
      CHECK(read_text(dir.at(std::string("out/") + stem + ".obj")) == in.alone(stem));
    }
  }
}

TEST_CASE("mesh_files: without keep_going no input starts after a failure", "[parallel][batch]") {
  const test::TempDir dir("mesh-files");
  const Inputs in(dir);
  FilesOptions options;
  options.threads = 2;
  options.max_at_once = 1;  // one at a time: which inputs start is then certain
  const FilesResult r = mesh_files(in.jobs({"a", "ball", "c", "t"}), options);
  REQUIRE(r.files.size() == 4);
  CHECK(r.files[0].status == FileStatus::ok);
  CHECK(r.files[1].status == FileStatus::mesh_failed);
  CHECK(r.files[1].message.rfind("meshing failed: patch 0: front could not close", 0) == 0);
  CHECK(r.files[1].n_points == 1040);
  CHECK(r.files[2].status == FileStatus::not_started);
  CHECK(r.files[3].status == FileStatus::not_started);
  CHECK(r.status == FileStatus::mesh_failed);  // the first failed input's
  CHECK(names_in(dir.path() / "out") == std::vector<std::string>{"a.obj"});
  CHECK(read_text(dir.at("out/a.obj")) == in.alone("a"));

  // The first failure in the jobs' order decides, not the most severe one.
  const FilesResult first = mesh_files(in.jobs({"bad", "ball"}), options);
  CHECK(first.files[1].status == FileStatus::not_started);
  CHECK(first.status == FileStatus::bad_input);
}

TEST_CASE("mesh_files: keep_going reports the most severe failure, 1 over 3 over 2", "[parallel][batch]") {
  const test::TempDir dir("mesh-files");
  const Inputs in(dir);
  FilesOptions options;
  options.keep_going = true;
  FilesResult r = mesh_files(in.jobs({"bad", "ball", "a"}), options);
  CHECK(r.files[0].status == FileStatus::bad_input);
  CHECK(r.files[1].status == FileStatus::mesh_failed);
  CHECK(r.files[2].status == FileStatus::ok);
  CHECK(r.status == FileStatus::mesh_failed);

  // An output that cannot be written (its folder is missing) is a failure of its own.
  std::vector<FileJob> jobs = in.jobs({"ball", "c", "bad"}, ".msh");
  jobs[1].output = dir.at("missing/c.msh");
  r = mesh_files(jobs, options);
  CHECK(r.files[0].status == FileStatus::mesh_failed);
  CHECK(r.files[1].status == FileStatus::failed);
  CHECK(r.files[1].message.find("missing") != std::string::npos);
  CHECK(r.files[2].status == FileStatus::bad_input);
  CHECK(r.status == FileStatus::failed);
  CHECK(names_in(dir.path() / "out") == std::vector<std::string>{"a.obj"});  // from the first run
  CHECK(!fs::exists(dir.path() / "missing"));
}

TEST_CASE("mesh_files: refuses colliding or unknown outputs before reading anything", "[parallel][batch]") {
  const test::TempDir dir("mesh-files");
  const Inputs in(dir);
  std::vector<FileJob> jobs = in.jobs({"a", "c"});
  jobs[1].output = jobs[0].output;
  CHECK_THROWS_AS(mesh_files(jobs), InputError);
  jobs = in.jobs({"a", "c"});
  jobs[1].output = jobs[0].input;
  CHECK_THROWS_AS(mesh_files(jobs), InputError);
  jobs = in.jobs({"a"}, ".txt");
  CHECK_THROWS_WITH(mesh_files(jobs), Catch::Contains(".obj, .off, .ply, .stl, .msh or .vtk"));
  FilesOptions options;
  options.threads = -1;
  CHECK_THROWS_AS(mesh_files(in.jobs({"a"}), options), InputError);
  CHECK(names_in(dir.path() / "out").empty());
  CHECK(mesh_files({}).files.empty());
}

TEST_CASE("mesh_files: progress once per input, cancel before the start meshes nothing", "[parallel][batch]") {
  const test::TempDir dir("mesh-files");
  const Inputs in(dir);
  FilesOptions options;
  options.threads = 2;
  options.keep_going = true;
  std::vector<std::size_t> seen, counts;
  std::vector<FileStatus> statuses;
  // Called one at a time (from worker threads): record here, check after the run.
  options.progress = [&](std::size_t i, const FileResult& r, std::size_t n_finished) {
    seen.push_back(i);
    counts.push_back(n_finished);
    statuses.push_back(r.status);
  };
  const FilesResult r = mesh_files(in.jobs({"a", "bad", "c"}), options);
  std::sort(seen.begin(), seen.end());
  CHECK(seen == std::vector<std::size_t>{0, 1, 2});
  CHECK(counts == std::vector<std::size_t>{1, 2, 3});
  CHECK(std::count(statuses.begin(), statuses.end(), FileStatus::ok) == 2);
  CHECK(std::count(statuses.begin(), statuses.end(), FileStatus::bad_input) == 1);
  CHECK(r.status == FileStatus::bad_input);

  const std::atomic<bool> stop{true};
  options.cancel = &stop;
  options.progress = nullptr;
  fs::remove_all(dir.path() / "out");
  fs::create_directories(dir.path() / "out");
  const FilesResult none = mesh_files(in.jobs({"a", "c"}), options);
  CHECK(none.files[0].status == FileStatus::not_started);
  CHECK(none.files[1].status == FileStatus::not_started);
  CHECK(none.status == FileStatus::failed);
  CHECK(names_in(dir.path() / "out").empty());
}

TEST_CASE("describe_failure: the status and message of each error type", "[parallel][batch]") {
  const auto of = [](auto e, bool reading = false) { return describe_failure(std::make_exception_ptr(e), reading); };
  CHECK(of(InputError("f.mpc", 3, "bad")).status == FileStatus::bad_input);
  CHECK(of(InputError("f.mpc", 3, "bad")).message == "f.mpc: line 3: bad");
  CHECK(of(IoError("f.mpc", "cannot open"), true).status == FileStatus::bad_input);
  CHECK(of(IoError("f.obj", "cannot write")).status == FileStatus::failed);
  CHECK(of(MeshError(2, "stuck")).status == FileStatus::mesh_failed);
  CHECK(of(MeshError(2, "stuck")).message == "meshing failed: patch 2: stuck");
  CHECK(of(Cancelled()).status == FileStatus::failed);
  CHECK(of(std::bad_alloc()).message == "out of memory");
  CHECK(of(42).message == "unknown failure");
}
