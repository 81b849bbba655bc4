// Progress of reading (ReadOptions::progress: bytes loaded, then parsed) and of
// writing (WriteOptions::progress: records), over io/progress_ticker.h.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>

#include "io/progress_ticker.h"
#include "temp_dir.h"

using namespace sdmesh;
namespace fs = std::filesystem;

namespace {

bool same_points(const Model& a, const Model& b) {
  if (a.points.size() != b.points.size()) return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].x != b.points[i].x || a.points[i].y != b.points[i].y || a.points[i].z != b.points[i].z)
      return false;
  return true;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Reads path with a progress callback; checks the calls and returns the model.
Model read_watched(const std::string& path, ReadOptions options = {}) {
  std::vector<ReadProgress> seen;
  options.progress = [&](const ReadProgress& r) { seen.push_back(r); };
  Model m = read_model(path, options);
  const std::size_t size = static_cast<std::size_t>(fs::file_size(path));
  CAPTURE(path, size, seen.size());
  REQUIRE(!seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i) {
    CHECK(seen[i].fraction > seen[i - 1].fraction);
    CHECK(seen[i].bytes_loaded >= seen[i - 1].bytes_loaded);
    CHECK(seen[i].bytes_parsed >= seen[i - 1].bytes_parsed);
  }
  for (const ReadProgress& r : seen) {
    CHECK(r.n_bytes == size);
    CHECK(r.bytes_loaded <= size);
    CHECK(r.bytes_parsed <= r.bytes_loaded);
    CHECK(r.fraction == Approx(0.5 * static_cast<double>(r.bytes_loaded + r.bytes_parsed) / static_cast<double>(size)));
  }
  CHECK(seen.back().bytes_parsed == size);
  CHECK(seen.back().bytes_loaded == size);
  CHECK(seen.back().fraction == 1.0);
  // Some call in the middle of the parse.
  CHECK(std::any_of(seen.begin(), seen.end(), [&](const ReadProgress& r) {
    return r.bytes_parsed > 0 && r.bytes_parsed < size;
  }));
  return m;
}

}  // namespace

TEST_CASE("ProgressTicker: never back, about a thousand calls, the last (total, total) once", "[io][progress]") {
  std::vector<std::pair<std::size_t, std::size_t>> seen;
  const detail::ProgressTicker::Report report = [&](std::size_t d, std::size_t t) { seen.emplace_back(d, t); };
  detail::ProgressTicker ticker(&report, 100000);
  for (std::size_t i = 0; i <= 50000; i += 7) ticker.at(i);
  // From two threads at once, on from where at() stood.
  std::thread other([&] {
    for (int i = 0; i < 2500; ++i) ticker.add(10);
  });
  for (int i = 0; i < 2500; ++i) ticker.add(10);
  other.join();
  ticker.finish();
  ticker.finish();
  REQUIRE(seen.size() > 100);
  CHECK(seen.size() <= detail::ProgressTicker::kCalls + 1);
  for (std::size_t i = 1; i < seen.size(); ++i) CHECK(seen[i].first > seen[i - 1].first);
  CHECK(seen.back() == std::make_pair(std::size_t{100000}, std::size_t{100000}));
  CHECK(seen[seen.size() - 2].first < 100000);

  // No callback: nothing called, nothing broken.
  detail::ProgressTicker quiet(nullptr, 10);
  quiet.at(5);
  quiet.add(5);
  quiet.finish();
}

TEST_CASE("read_model reports the bytes loaded and parsed, up to the file's size", "[io][progress]") {
  test::TempDir dir("read-progress");
  const Model plane = generate_plane_holes(0.01, 1);  // about 1e4 points
  SECTION("MPC (points parsed in parallel)") {
    write_mpc(dir.at("a.mpc"), plane);
    const Model m = read_watched(dir.at("a.mpc"));
    CHECK(m.points.size() == plane.points.size());
    CHECK(same_points(m, read_model(dir.at("a.mpc"))));
  }
  SECTION("MPC laid out otherwise (the token reader)") {
    write_mpc(dir.at("a.mpc"), plane);
    std::string text = bytes_of(dir.at("a.mpc"));
    const std::string header = "points " + std::to_string(plane.points.size()) + "\n";
    REQUIRE(text.find(header) != std::string::npos);
    text.replace(text.find(header), header.size(), "points " + std::to_string(plane.points.size()) + "  # x y z o\n");
    write_file_atomic(dir.at("b.mpc"), text);
    CHECK(same_points(read_watched(dir.at("b.mpc")), plane));
    read_watched((fs::path(SDMESH_TEST_DATA) / "square_hole.mpc").string());
  }
  SECTION(".poly and .node") {
    read_watched((fs::path(SDMESH_TEST_DATA) / "square_hole.poly").string());
    std::ostringstream node;
    node << "# vertices only\n" << plane.points.size() << " 2 0 0\n";
    node.precision(17);
    for (std::size_t i = 0; i < plane.points.size(); ++i)
      node << i << " " << plane.points[i].x << " " << plane.points[i].y << "\n";
    write_file_atomic(dir.at("c.node"), node.str());
    CHECK(read_watched(dir.at("c.node")).points.size() == plane.points.size());
  }
  SECTION(".msh, ASCII and binary") {
    const Model torus = generate_torus(0.3);
    write_mesh(dir.at("t.msh"), torus, mesh(torus));
    CHECK(read_watched(dir.at("t.msh")).points.size() == torus.points.size());
    read_watched((fs::path(SDMESH_TEST_DATA) / "cad" / "box.bin.msh").string());
  }
}

TEST_CASE("write_mesh reports its records up to points + triangles, and writes the same bytes", "[io][progress]") {
  test::TempDir dir("write-progress");
  const Model m = generate_torus(0.1);
  const MeshResult r = mesh(m);
  for (const char* ext : {".obj", ".off", ".ply", ".stl", ".msh", ".vtk"}) {
    CAPTURE(ext);
    std::vector<std::pair<std::size_t, std::size_t>> seen;
    WriteOptions options;
    options.progress = [&](std::size_t done, std::size_t total) { seen.emplace_back(done, total); };
    write_mesh(dir.at(std::string("watched") + ext), m, r, options);
    write_mesh(dir.at(std::string("plain") + ext), m, r);
    CHECK(bytes_of(dir.at(std::string("watched") + ext)) == bytes_of(dir.at(std::string("plain") + ext)));
    const std::size_t total = (std::string(ext) == ".stl" ? 0 : m.points.size()) + r.triangles.size();
    REQUIRE(seen.size() > 10);
    for (std::size_t i = 1; i < seen.size(); ++i) CHECK(seen[i].first > seen[i - 1].first);
    for (const auto& s : seen) CHECK(s.second == total);
    CHECK(seen.back().first == total);
    // Past the points, into the triangles (STL: triangles only).
    CHECK(std::any_of(seen.begin(), seen.end(), [&](const auto& s) {
      return s.first > total - r.triangles.size() && s.first < total;
    }));
  }
}
