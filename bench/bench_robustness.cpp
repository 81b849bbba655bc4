// The robustness sweep of issue 11: success rate of mesh() + validate() against
// noise amplitude, curvature and spacing ratios, over seeds, on the hard-but-valid
// clouds of generate/hard_clouds.h. Prints a Markdown table (docs/algorithm3.md
// shows it). A success is a mesh that passes the certificate; a failure is a
// MeshError or a failed certificate. Not a timing benchmark.
//   bench_robustness [--seeds N] [--only TEXT]   (default 30 seeds; only the rows
//   whose cloud or parameter contains TEXT; with --why, each failure's reason)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "generate/hard_clouds.h"

using namespace sdmesh;

namespace {

struct Row {
  std::string cloud, parameter;
  std::function<Model(std::uint64_t)> make;
  bool seeded = true;  // false: one model, the same for every seed
};

struct Tally {
  int runs = 0, meshed = 0, certified = 0;
  std::size_t recovered = 0, flips = 0, deferred = 0;
};

bool g_why = false;  // --why: print each failure's reason to stderr

Tally run(const Row& row, int seeds) {
  Tally t;
  for (int s = 1; s <= (row.seeded ? seeds : 1); ++s) {
    ++t.runs;
    try {
      const Model m = row.make(static_cast<std::uint64_t>(s));
      Options options;
      options.threads = 1;
      const MeshResult r = mesh(m, options);
      ++t.meshed;
      for (const PatchReport& p : r.patches) {
        t.recovered += p.n_recovered_regions;
        t.flips += p.n_repair_flips;
        t.deferred += p.n_deferred;
      }
      const ValidationReport v = validate(m, r);
      if (v.ok()) ++t.certified;
      else if (g_why)
        std::fprintf(stderr, "%s %s seed %d: certificate: lost %zu, non-manifold edges %zu, open %zu, "
                     "boundary %zu, Delaunay %zu, degenerate %zu, folds %zu, fans %zu, intersections %zu, "
                     "Euler %zu, area %s\n", row.cloud.c_str(), row.parameter.c_str(), s, v.n_lost_points,
                     v.n_nonmanifold_edges, v.n_open_interior_edges, v.n_missing_boundary, v.n_delaunay_violations,
                     v.n_degenerate, v.n_folds, v.n_nonmanifold_vertices, v.n_intersections, v.n_bad_euler,
                     v.area_matches() ? "ok" : "differs");
    } catch (const Error& e) {
      if (g_why) std::fprintf(stderr, "%s %s seed %d: %s\n", row.cloud.c_str(), row.parameter.c_str(), s, e.what());
    }
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 30;
  std::string only;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--why") == 0) g_why = true;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--seeds") == 0) seeds = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--only") == 0) only = argv[i + 1];
  }
  using namespace sdmesh::detail;
  std::vector<Row> rows;
  for (const char* shape : {"torus", "sphere-cap", "cylinder-sphere", "cylinder-cuboid"}) {
    const std::string name = shape;
    const double rho = name == "torus" ? 0.35 : (name == "sphere-cap" ? 0.1 : (name == "cylinder-sphere" ? 0.09 : 0.15));
    for (double a : {0.0, 0.25, 0.5, 0.7, 1.0}) {
      char p[64];
      std::snprintf(p, sizeof p, "normal noise %.2f spacing", a);
      rows.push_back({shape, p, [=](std::uint64_t s) { return noisy_paper_surface(shape, rho, a, 0, s); }, a > 0});
    }
    rows.push_back({shape, "noise 0.5 + tangential 0.3",
                    [=](std::uint64_t s) { return noisy_paper_surface(shape, rho, 0.5, 0.3, s); }});
  }
  for (int n : {330, 1000, 3000}) {
    rows.push_back({"lifted polygon", std::to_string(n) + " points, z 0.5",
                    [=](std::uint64_t) { return lifted_polygon(n, 0.5, 0, false, 0); }, false});
    // Every point on one circle: the exact incircle decides O(n^2) ties (5 s at
    // 3000), so the largest runs once.
    rows.push_back({"tilted polygon", std::to_string(n) + " points, irregular",
                    [=](std::uint64_t s) { return lifted_polygon(n, 0.3, 1.1, true, s); }, n < 3000});
  }
  for (double L : {8.0, 5.0, 4.0, 3.0}) {
    char p[64];
    std::snprintf(p, sizeof p, "wavelength %.0f spacings, jitter 0.3", L);
    rows.push_back({"height field", p, [=](std::uint64_t s) { return height_field(20, L, 0.3, s); }});
  }
  for (double k : {5.0, 10.0, 20.0}) {
    char p[64];
    std::snprintf(p, sizeof p, "k %.0f, spacing 0.1, jitter 0.3", k);
    rows.push_back({"saddle", p, [=](std::uint64_t s) { return saddle(k, 20, 0.1, 0.3, s); }});
  }
  for (double ratio : {10.0, 100.0})
    rows.push_back({"anisotropic", std::to_string(static_cast<int>(ratio)) + ":1, jitter 0.3",
                    [=](std::uint64_t s) { return anisotropic_sheet(ratio, 0.3, s); }});
  rows.push_back({"graded", "1:100", [](std::uint64_t s) { return graded_sheet(100, s); }});
  for (int w : {1, 2, 3})
    rows.push_back({"curved strip", std::to_string(w) + " spacings wide, radius 1",
                    [=](std::uint64_t s) { return curved_strip(w, 1, 0.3, s); }});
  for (double r : {5.0, 20.0, 50.0})
    rows.push_back({"slot on a cylinder", "radius " + std::to_string(static_cast<int>(r)),
                    [=](std::uint64_t s) { return slot_on_cylinder(r, s); }});
  for (double gap : {2.0, 1.0, 0.5, 0.4, 0.3}) {
    for (double jitter : {0.0, 0.1, 0.2}) {
      char p[64];
      std::snprintf(p, sizeof p, "gap %.1f spacings, jitter %.1f", gap, jitter);
      rows.push_back({"folded sheet", p, [=](std::uint64_t s) { return folded_sheet(gap, jitter, s); }, jitter > 0});
    }
  }

  std::printf("| cloud | parameter | runs | meshed | certified | recovered regions | repair flips | deferred |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const Row& row : rows) {
    if (!only.empty() && (row.cloud + " " + row.parameter).find(only) == std::string::npos) continue;
    const Tally t = run(row, seeds);
    std::printf("| %s | %s | %d | %d | %d | %zu | %zu | %zu |\n", row.cloud.c_str(), row.parameter.c_str(), t.runs,
                t.meshed, t.certified, t.recovered, t.flips, t.deferred);
    std::fflush(stdout);
  }
  return 0;
}
