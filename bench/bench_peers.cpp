// sdmesh beside CGAL on the very same points, in one run (built only when CGAL
// is found). Surfaces: CGAL's Advancing Front Surface Reconstruction (default
// parameters: radius_ratio_bound 5, beta 0.52) on sphere-cap and torus clouds.
// Plane domains: CGAL's Constrained_Delaunay_triangulation_2 (EPICK kernel,
// Exact_predicates_tag) with every loop segment as a constraint, then the domain
// marked by nesting level as CGAL's polygon_triangulation example does, on
// plane-holes and the square lattice.
//
// Timed, for both, on one thread, runs interleaved (ours, peer, ours, ...) so that
// the machine's noise hits both alike; the figure to quote is the ratio peer / ours:
//   ours: sdmesh::mesh(model, {threads 1, validate false}): model checks, each
//         patch's domain set-up (plane: exact loop checks), meshing, assembly.
//   mesh, triangles (the report's figures, from a second run with stitch on):
//         MeshResult::seconds_mesh (the above plus each patch's half-edges) and
//         the sum of PatchReport::seconds (the patches' meshing alone); "ratio m"
//         is peer / mesh. Triangle 1.6 is not packaged in Debian 12: an outside
//         harness runs it on the same points.
//   AFSR: advancing_front_surface_reconstruction(points) -> index triples,
//         including its 3D Delaunay triangulation.
//   CDT:  inserting the points (with their index), the constraints, marking the
//         domain and listing the domain's faces as index triples.
// Converting points to CGAL's types is outside the timing.
//
// Usage: bench_peers [--runs N] [--max-points N] [--only TEXT] [--json FILE]
//   --only TEXT: only the cases whose name contains TEXT (e.g. "plane-holes").

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>

#include "bench/bench_models.h"
#include "bench/cgal_peers.h"

namespace {

using sdmesh::bench::Triangle;
using namespace sdmesh::bench::peers;

// --- the cases -------------------------------------------------------------

struct Case {
  std::string name;
  sdmesh::Model model;
  bool plane = false;
  int runs = 3;
};

struct Outcome {
  std::string name, peer;
  std::size_t points = 0;
  int runs = 0;
  double ours_s = 0, peer_s = 0;
  // The report's figures (stitch on): "mesh" = MeshResult::seconds_mesh (model checks,
  // domain set-up, meshing and each patch's half-edges), "triangles" = the sum of
  // the patches' meshing times (PatchReport::seconds).
  double mesh_s = 0, triangles_s = 0;
  sdmesh::bench::MeshFigures ours, theirs;
};

Outcome run_case(const Case& c) {
  Outcome o;
  o.name = c.name;
  o.peer = c.plane ? "CGAL CDT_2" : "CGAL AFSR";
  o.points = c.model.n_points();
  o.runs = c.runs;
  const std::vector<K::Point_3> points3 = c.plane ? std::vector<K::Point_3>{} : points_3(c.model);
  const PlaneInput plane = c.plane ? plane_input(c.model) : PlaneInput{};
  sdmesh::Options opt;
  opt.threads = 1;
  opt.validate = false;
  opt.stitch = false;  // the triangles, oriented across seams, as CGAL gives its faces
  std::vector<double> t_ours, t_peer, t_mesh, t_triangles;
  sdmesh::Options with_half_edges = opt;
  with_half_edges.stitch = true;
  std::vector<Triangle> ours, theirs;
  for (int r = 0; r < c.runs; ++r) {
    auto t0 = sdmesh::bench::Clock::now();
    sdmesh::MeshResult res = sdmesh::mesh(c.model, opt);
    t_ours.push_back(sdmesh::bench::seconds_since(t0));
    if (r == 0) ours = std::move(res.triangles);
    {
      const sdmesh::MeshResult full = sdmesh::mesh(c.model, with_half_edges);
      t_mesh.push_back(full.seconds_mesh);
      double sum = 0;
      for (const auto& p : full.patches) sum += p.seconds;
      t_triangles.push_back(sum);
    }
    t0 = sdmesh::bench::Clock::now();
    std::vector<Triangle> peer = c.plane ? cgal_cdt(plane) : cgal_afsr(points3);
    t_peer.push_back(sdmesh::bench::seconds_since(t0));
    if (r == 0) theirs = std::move(peer);
  }
  o.ours_s = sdmesh::bench::median(t_ours);
  o.peer_s = sdmesh::bench::median(t_peer);
  o.mesh_s = sdmesh::bench::median(t_mesh);
  o.triangles_s = sdmesh::bench::median(t_triangles);
  o.ours = sdmesh::bench::mesh_figures(c.model, ours);
  o.theirs = sdmesh::bench::mesh_figures(c.model, theirs);
  return o;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

void print_row(const Outcome& o) {
  std::printf("%-22s %-10s %9zu %4d %10s %10s %10s %10s %8s %8s %10zu %10zu %6zu/%-6zu %6zu/%-6zu %6.2f %6.2f\n",
              o.name.c_str(), o.peer.c_str(), o.points, o.runs, fmt("%.4f", o.ours_s).c_str(),
              fmt("%.4f", o.mesh_s).c_str(), fmt("%.4f", o.triangles_s).c_str(), fmt("%.4f", o.peer_s).c_str(),
              fmt("%.2fx", o.peer_s / o.ours_s).c_str(), fmt("%.2fx", o.peer_s / o.mesh_s).c_str(), o.ours.n_triangles, o.theirs.n_triangles, o.ours.n_holes,
              o.ours.n_open_edges, o.theirs.n_holes, o.theirs.n_open_edges, o.ours.min_angle_deg,
              o.theirs.min_angle_deg);
  std::fflush(stdout);
}

std::string figures_json(const sdmesh::bench::MeshFigures& f) {
  std::ostringstream j;
  j << "{\"triangles\": " << f.n_triangles << ", \"holes\": " << f.n_holes << ", \"open_edges\": " << f.n_open_edges
    << ", \"unused_points\": " << f.n_unused_points << ", \"nonmanifold_edges\": " << f.n_nonmanifold_edges
    << ", \"min_angle_deg\": " << f.min_angle_deg << "}";
  return j.str();
}

}  // namespace

int main(int argc, char** argv) {
  int runs_override = 0;
  double max_points = 1e6;
  std::string json_path = "bench_peers.json";
  std::vector<std::string> only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--runs" && has_value) {
      runs_override = std::atoi(argv[++i]);
    } else if (a == "--max-points" && has_value) {
      max_points = std::atof(argv[++i]);
    } else if (a == "--only" && has_value) {
      only.emplace_back(argv[++i]);
    } else if (a == "--json" && has_value) {
      json_path = argv[++i];
    } else {
      std::cerr << "usage: bench_peers [--runs N] [--max-points N] [--only TEXT]... [--json FILE]\n";
      return 2;
    }
  }

  std::vector<Case> cases;
  const auto add = [&](std::string name, double points, bool plane, int runs, auto make) {
    if (points > max_points) return;
    if (!only.empty() && std::none_of(only.begin(), only.end(),
                                      [&](const std::string& t) { return name.find(t) != std::string::npos; }))
      return;
    cases.push_back(Case{std::move(name), make(), plane, runs_override > 0 ? runs_override : runs});
  };
  for (const auto& [n, runs] : {std::pair{1e4, 7}, std::pair{1e5, 3}, std::pair{1e6, 1}})
    add("sphere-cap " + fmt("%.0e", n), n, false, runs,
        [n = n] { return sdmesh::generate_sphere_cap(sdmesh::sphere_cap_rho_for_triangles(2 * n)); });
  add("torus 1e+05", 1e5, false, 3, [] { return sdmesh::generate_torus(std::sqrt(79.7 / 1e5)); });
  for (const auto& [n, runs] : {std::pair{1e5, 5}, std::pair{1e6, 3}}) {
    add("plane-holes " + fmt("%.0e", n), n, true, runs,
        [n = n] { return sdmesh::generate_plane_holes(std::sqrt(0.985 / n), 1); });
    add("square-lattice " + fmt("%.0e", n), n, true, runs, [n = n] {
      return sdmesh::generate_square_lattice(static_cast<int>(std::lround(std::sqrt(n))) - 1, 0.1);
    });
  }

  std::printf("sdmesh vs CGAL %d.%d on the same points, 1 thread, medians (seconds); ratio = peer / ours.\n"
              "holes: loops of edges used once that are not free input boundary (open edges after the /).\n\n",
              CGAL_VERSION_NR / 10000000 % 100, CGAL_VERSION_NR / 100000 % 100);
  std::printf("%-22s %-10s %9s %4s %10s %10s %10s %10s %8s %8s %10s %10s %13s %13s %6s %6s\n", "case", "peer",
              "points", "runs", "ours s", "mesh s", "tri s", "peer s", "ratio", "ratio m", "tri ours", "tri peer", "holes ours", "holes peer", "min∠ o", "min∠ p");
  std::vector<Outcome> outcomes;
  for (const Case& c : cases) {
    outcomes.push_back(run_case(c));
    print_row(outcomes.back());
  }

  std::ostringstream j;
  j << "{\n  \"benchmark\": \"peers\",\n  \"threads\": 1,\n  \"cgal_version\": \"" << CGAL_VERSION_STR << "\",\n"
    << "  \"ours_times\": \"sdmesh::mesh(), validate false: model checks, domain set-up, meshing, assembly\",\n"
    << "  \"mesh_times\": \"MeshResult::seconds_mesh with stitch on: checks, set-up, meshing, each patch's half-edges\",\n"
    << "  \"triangles_times\": \"the sum of PatchReport::seconds with stitch on: the patches' meshing alone\",\n"
    << "  \"afsr_times\": \"advancing_front_surface_reconstruction(points), default parameters, incl. 3D Delaunay\",\n"
    << "  \"cdt_times\": \"insert points with index, insert loop segments as constraints, mark domain, list faces\",\n"
    << "  \"cases\": [\n";
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const Outcome& o = outcomes[i];
    j << "    {\"case\": \"" << o.name << "\", \"peer\": \"" << o.peer << "\", \"points\": " << o.points
      << ", \"runs\": " << o.runs << ", \"ours_seconds\": " << o.ours_s << ", \"mesh_seconds\": " << o.mesh_s
      << ", \"triangles_seconds\": " << o.triangles_s << ", \"peer_seconds\": " << o.peer_s
      << ", \"peer_over_ours\": " << o.peer_s / o.ours_s << ", \"peer_over_mesh\": " << o.peer_s / o.mesh_s
      << ",\n     \"ours\": " << figures_json(o.ours)
      << ",\n     \"peer_mesh\": " << figures_json(o.theirs) << "}" << (i + 1 < outcomes.size() ? ",\n" : "\n");
  }
  j << "  ]\n}\n";
  std::ofstream(json_path) << j.str();
  std::printf("\nwritten: %s\n", json_path.c_str());
  return 0;
}
