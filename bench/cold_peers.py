#!/usr/bin/env python3
"""sdmesh beside CGAL as an outside harness times them: each run a fresh process.

For every model, runs `sdmesh mesh MODEL --threads 1 --report` and
`bench_peer_once MODEL` (CGAL's constrained Delaunay triangulation for a plane
model, its Advancing Front Surface Reconstruction otherwise) interleaved, and
prints the medians: sdmesh's "mesh" (the report's seconds.mesh: model checks,
set-up, meshing, each patch's half-edges), "triangles" (the sum of the patches'
meshing times), the peer's seconds (from its converted points), and peer / mesh.
bench_peers times the same work warm, in one process; a fresh process also pays
for faulting its memory in (docs/performance.md).

Usage: cold_peers.py [--runs N] [--sdmesh PATH] [--peer PATH] [MODEL ...]
Without models: plane-holes of 10^5 and 10^6 points and sphere caps of 10^5 and
10^6 triangles, generated with `sdmesh generate` into a temporary folder.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

DEFAULT_MODELS = [
    ("plane-holes-1e5.mpc", ["plane-holes", "--rho", "0.00312"]),
    ("plane-holes-1e6.mpc", ["plane-holes", "--rho", "0.00099"]),
    ("sphere-cap-1e5.mpc", ["sphere-cap", "--triangles", "100000"]),
    ("sphere-cap-1e6.mpc", ["sphere-cap", "--triangles", "1000000"]),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--sdmesh", default=os.path.join(here, "..", "build", "bin", "sdmesh"))
    ap.add_argument("--peer", default=os.path.join(here, "..", "build", "bin", "bench_peer_once"))
    ap.add_argument("models", nargs="*")
    args = ap.parse_args()
    for exe in (args.sdmesh, args.peer):
        if not os.access(exe, os.X_OK):
            sys.exit(f"cold_peers.py: {exe}: not an executable (build the project with CGAL first)")
    with tempfile.TemporaryDirectory(prefix="sdmesh-cold-") as tmp:
        models = args.models
        if not models:
            models = []
            for name, gen in DEFAULT_MODELS:
                path = os.path.join(tmp, name)
                subprocess.run([args.sdmesh, "generate", *gen, "-o", path], check=True, stdout=subprocess.DEVNULL)
                models.append(path)
        print(f"load average {os.getloadavg()[0]:.2f}; {args.runs} interleaved runs each, 1 thread; medians (s)")
        print(f"{'model':28} {'points':>9} {'mesh':>8} {'triangles':>9} {'peer':>10} {'peer s':>8} {'peer/mesh':>9}")
        for model in models:
            mesh, tri, peer, name, points = [], [], [], "", 0
            for _ in range(args.runs):
                report = os.path.join(tmp, "report.json")
                subprocess.run([args.sdmesh, "mesh", model, "-o", os.path.join(tmp, "out.ply"), "--threads", "1",
                                "--report", report], check=True, stdout=subprocess.DEVNULL)
                with open(report) as f:
                    r = json.load(f)
                mesh.append(r["seconds"]["mesh"])
                tri.append(sum(p["seconds"] for p in r["per_patch"]))
                points = r["input_points"]
                out = subprocess.run([args.peer, model], check=True, capture_output=True, text=True).stdout
                p = json.loads(out)
                peer.append(p["seconds"])
                name = p["peer"]
            m, t, q = statistics.median(mesh), statistics.median(tri), statistics.median(peer)
            print(f"{os.path.basename(model):28} {points:9d} {m:8.3f} {t:9.3f} {name:>10} {q:8.3f} {q / m:8.2f}x")
        print(f"load average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
