// One run of a CGAL peer on the points of a model file, in a process of its own:
// what an outside harness times beside `sdmesh mesh --report` (a fresh process
// each, its memory faulted in for the first time). bench/cold_peers.py runs the
// two interleaved and prints the ratios; bench_peers times both warm, in one
// process.
//
// Usage: bench_peer_once MODEL
//   Reads MODEL (.mpc, .poly, .node or .msh) with sdmesh's reader, converts the
//   points to CGAL's types, then times CGAL's constrained Delaunay triangulation
//   with the domain marked (a plane model) or its Advancing Front Surface
//   Reconstruction (otherwise), and prints one JSON line:
//   {"peer": ..., "points": ..., "seconds": ..., "triangles": ...}.
#include <cstdio>
#include <exception>
#include <string>

#include <sdmesh/io.h>
#include <sdmesh/model.h>

#include "bench/bench_models.h"
#include "bench/cgal_peers.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench_peer_once MODEL\n");
    return 2;
  }
  try {
    using namespace sdmesh::bench::peers;
    const sdmesh::Model model = sdmesh::read_model(argv[1]);
    const bool plane = sdmesh::is_plane(model);
    const PlaneInput in = plane ? plane_input(model) : PlaneInput{};
    const std::vector<K::Point_3> points = plane ? std::vector<K::Point_3>{} : points_3(model);
    const auto t0 = sdmesh::bench::Clock::now();
    const std::size_t n_triangles = (plane ? cgal_cdt(in) : cgal_afsr(points)).size();
    const double seconds = sdmesh::bench::seconds_since(t0);
    std::printf("{\"peer\": \"%s\", \"points\": %zu, \"seconds\": %.6f, \"triangles\": %zu}\n",
                plane ? "CGAL CDT_2" : "CGAL AFSR", model.points.size(), seconds, n_triangles);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_peer_once: %s\n", e.what());
    return 1;
  }
}
