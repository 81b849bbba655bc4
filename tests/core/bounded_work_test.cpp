// Bounded work (issue 6, item 3): adversarial inputs must end, well before a
// watchdog deadline, with a mesh that validates or a typed error (InputError for
// invalid geometry, MeshError when the front cannot close: the CLI's exit 3).
// Those that are valid clouds, only degenerate (near-collinear, slivers, clustered,
// rough), must end with a mesh (issue 11, item 6: tests that can fail).
// An endless loop would hang ctest, so each mesh() runs on its own thread and the
// process ends at once (std::_Exit) when one is still running at the deadline.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "test_models.h"

using namespace sdmesh;
using sdmesh::test::Rng;

namespace {

constexpr auto kDeadline = std::chrono::seconds(20);

enum class Ending { meshed, input_error, mesh_error };

struct Outcome {
  Ending ending = Ending::meshed;
  std::string message;
  MeshResult result;
  double seconds = 0;
};

// mesh(model) on a worker thread; a typed error is an ending, anything else escapes.
Outcome mesh_with_watchdog(const std::string& name, const Model& model) {
  auto run = [&model] {
    Outcome out;
    Options options;
    options.threads = 1;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      out.result = mesh(model, options);
    } catch (const InputError& e) {
      out.ending = Ending::input_error;
      out.message = e.what();
    } catch (const MeshError& e) {
      out.ending = Ending::mesh_error;
      out.message = e.what();
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  std::future<Outcome> future = std::async(std::launch::async, run);
  if (future.wait_for(kDeadline) == std::future_status::timeout) {
    std::fprintf(stderr, "bounded_work_test: '%s' still meshing after %lld s: a loop without a bound\n",
                 name.c_str(), static_cast<long long>(kDeadline.count()));
    std::fflush(stderr);
    std::_Exit(3);  // the worker cannot be stopped; ctest reports the failure
  }
  return future.get();
}

// What an input may end with: a valid cloud (points on a surface inside their
// loop, however degenerate) must mesh; an adversarial one may end in a typed error.
enum class Expect { mesh, mesh_or_error };

// The property every ending must have: a returned mesh passes validate().
void require_bounded(const std::string& name, const Model& model, Expect expect = Expect::mesh_or_error) {
  const Outcome out = mesh_with_watchdog(name, model);
  CAPTURE(name, out.message, out.seconds);
  if (expect == Expect::mesh) REQUIRE(out.ending == Ending::meshed);
  if (out.ending == Ending::meshed) {
    const ValidationReport report = validate(model, out.result);
    CAPTURE(report.messages.empty() ? std::string() : report.messages.front());
    CHECK(report.n_lost_points == 0);
    CHECK(report.ok());
  } else {
    CHECK_FALSE(out.message.empty());
  }
  // "Well before the deadline": a quarter of it even in a sanitizer build.
  CHECK(out.seconds < 0.25 * kDeadline.count());
}

// One patch: a closed loop (each point -1) and interior points owned by patch 0.
Model loop_model(const std::vector<Point3>& loop, const std::vector<Point3>& interior) {
  Model m;
  test::add_curve(m, loop, /*closed=*/true);
  Patch patch;
  patch.tag = 1;
  patch.loops.push_back(Loop{{CurveRef{0, false}}});
  m.patches.push_back(patch);
  for (const Point3& p : interior) {
    m.points.push_back(p);
    m.owner.push_back(0);
  }
  return m;
}

// The boundary of [-1, 1]^2 at z = 0, counter-clockwise, n points per side.
std::vector<Point3> square_loop(int n, double scale = 1) {
  std::vector<Point3> loop;
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < n; ++i) {
      const double t = -1 + 2.0 * i / n;
      const Point3 p = side == 0 ? Point3{t, -1, 0}
                     : side == 1 ? Point3{1, t, 0}
                     : side == 2 ? Point3{-t, 1, 0}
                                 : Point3{-1, -t, 0};
      loop.push_back({scale * p.x, scale * p.y, scale * p.z});
    }
  }
  return loop;
}

}  // namespace

TEST_CASE("bounded work: a ball-filling 3D cloud inside a surface patch", "[core][bounded]") {
  Rng rng(61);
  std::vector<Point3> ball;
  while (ball.size() < 600) {
    const Point3 p{rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6)};
    if (p.x * p.x + p.y * p.y + p.z * p.z < 0.36) ball.push_back(p);
  }
  require_bounded("ball cloud", loop_model(square_loop(10), ball));
}

TEST_CASE("bounded work: interior points very far off the patch surface", "[core][bounded]") {
  Rng rng(62);
  std::vector<Point3> far, scattered;
  for (int i = 0; i < 200; ++i) far.push_back({rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), 1e6});
  for (int i = 0; i < 200; ++i)
    scattered.push_back({rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(-1e3, 1e3)});
  require_bounded("a layer 1e6 above the loop", loop_model(square_loop(10), far));
  require_bounded("points scattered 1e3 off the loop's plane", loop_model(square_loop(10), scattered));
}

TEST_CASE("bounded work: a thousand points stacked nearly on one line", "[core][bounded]") {
  std::vector<Point3> plane, surface;
  for (int i = 0; i < 1000; ++i) {
    const double x = -0.9 + 1.8 * i / 999;
    plane.push_back({x, 1e-12 * (i % 3), 0});
    surface.push_back({x, 1e-12 * (i % 3), 1e-12 * (i % 2)});
  }
  require_bounded("a plane line of 1000 points", loop_model(square_loop(4), plane), Expect::mesh);
  require_bounded("a surface line of 1000 points", loop_model(square_loop(4), surface), Expect::mesh);
}

TEST_CASE("bounded work: a sliver loop with interior points 1e-13 from it", "[core][bounded]") {
  // A triangle 1 long and 1e-3 high, boundary points along its base.
  std::vector<Point3> loop;
  for (int i = 0; i <= 20; ++i) loop.push_back({i / 20.0, 0, 0});
  loop.push_back({0.5, 1e-3, 0});
  std::vector<Point3> near_base, near_base_3d;
  for (int i = 1; i < 40; ++i) {
    near_base.push_back({0.0125 + i / 40.0 * 0.975, 1e-13, 0});
    near_base_3d.push_back({0.0125 + i / 40.0 * 0.975, 1e-13, 1e-13});
  }
  require_bounded("plane sliver", loop_model(loop, near_base), Expect::mesh);
  require_bounded("surface sliver", loop_model(loop, near_base_3d), Expect::mesh);
}

TEST_CASE("bounded work: interior points on the wrong side of the loop", "[core][bounded]") {
  Rng rng(63);
  std::vector<Point3> outside, outside_3d;
  for (int i = 0; i < 100; ++i) {
    outside.push_back({rng.uniform(2, 3), rng.uniform(-1, 1), 0});
    outside_3d.push_back({rng.uniform(2, 3), rng.uniform(-1, 1), rng.uniform(-0.05, 0.05)});
  }
  require_bounded("plane, points outside", loop_model(square_loop(8), outside));
  require_bounded("surface, points outside", loop_model(square_loop(8), outside_3d));
  // The loop clockwise with its points inside: a surface whose normal is reversed.
  std::vector<Point3> cw = square_loop(8);
  std::reverse(cw.begin(), cw.end());
  std::vector<Point3> inside_3d;
  for (int i = 0; i < 100; ++i)
    inside_3d.push_back({rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), rng.uniform(-0.05, 0.05)});
  require_bounded("surface, clockwise loop", loop_model(cw, inside_3d), Expect::mesh);
}

TEST_CASE("bounded work: two sheets, noise and extreme coordinates", "[core][bounded]") {
  Rng rng(64);
  std::vector<Point3> sheets, noise;
  for (int i = 0; i < 300; ++i)
    sheets.push_back({rng.uniform(-0.9, 0.9), rng.uniform(-0.9, 0.9), i % 2 ? 0.01 : -0.01});
  for (int i = 0; i < 300; ++i) noise.push_back({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
  require_bounded("two sheets 0.02 apart", loop_model(square_loop(10), sheets));
  require_bounded("a cube of noise", loop_model(square_loop(10), noise));
  // Squared lengths overflow to infinity.
  std::vector<Point3> huge;
  for (int i = 0; i < 50; ++i) huge.push_back({1e200 * rng.uniform(-0.9, 0.9), 1e200 * rng.uniform(-0.9, 0.9), 0});
  require_bounded("coordinates near 1e200", loop_model(square_loop(4, 1e200), huge));
}

// Once a finding: 200 plane points within 2e-13 of each other, nearly on the line
// x + y = 0.5, came back as a mesh that was not locally Delaunay (the plane
// mesher's floating-point "circle within the disk" test; now a certificate).
TEST_CASE("bounded work: 200 points within 2e-13 mesh to the exact CDT",
          "[core][bounded]") {
  std::vector<Point3> clustered;
  for (int i = 0; i < 200; ++i) clustered.push_back({0.25 + 1e-15 * i, 0.25 - 1e-15 * i, 0});
  require_bounded("200 points within 2e-13", loop_model(square_loop(4), clustered), Expect::mesh);
}

// Once a finding: the surface mesher's radius loop never ended when |AB|
// overflowed to infinity (both exit tests compared inf > inf). check_model() now
// refuses coordinates beyond 1e75 (exit 2); run through the CLI under `timeout` so
// that a regression shows as a failure, not a hang.
TEST_CASE("bounded work: surface coordinates near 1e200, through the CLI",
          "[core][bounded]") {
  Rng rng(65);
  std::vector<Point3> huge_3d;
  for (int i = 0; i < 50; ++i)
    huge_3d.push_back({1e200 * rng.uniform(-0.9, 0.9), 1e200 * rng.uniform(-0.9, 0.9), 1e199});
  const std::string dir = "bounded_work_" + std::to_string(::getpid());
  REQUIRE(std::system(("mkdir -p " + dir).c_str()) == 0);
  write_mpc(dir + "/huge.mpc", loop_model(square_loop(4, 1e200), huge_3d));
  // 10 s: the CLI meshes 66 points in milliseconds when the loop is bounded.
  const std::string command = "timeout 10 '" + std::string(SDMESH_CLI_PATH) +
                              "' mesh " + dir + "/huge.mpc -o " + dir + "/huge.obj >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  std::system(("rm -rf " + dir).c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  CHECK(code == 2);  // refused as input; 124 would be: still meshing at the deadline
}

TEST_CASE("bounded work: an interior point millions of loop segments away (a fuzz input that hung)",
          "[core][bounded]") {
  // The fuzz input: a hexagonal loop of 13 points, 5 inner points, one point at
  // (3e6, 5.3e6, 2e6). Once the reach grew to the whole patch, a segment to the far
  // point entered every cube of the front grid its box meets (about 1e17): the
  // mesher never ended. It must now end at once, with a mesh or a typed error.
  const std::string path = std::string(SDMESH_FUZZ_DIR) + "/regressions/mesh/surface_far_point_segment_cubes_hang.mpc";
  require_bounded("far point", read_model(path));
}
