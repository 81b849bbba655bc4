#!/usr/bin/env python3
"""An MPC 1 model for the distributed benchmarks: the height field
z = 0.2 sin(x) sin(y) over [0, P]^2 cut into P x P unit patches that share their
edges as seam curves (each patch's loop counter-clockwise seen from +z), about
N points in all on a grid of spacing P / n, interior points jittered by up to a
tenth of the spacing (fixed seed). Usage: patch_grid.py P N OUT.mpc
(docs/performance.md: P = 8, N = 10^6 gives the 64-patch model of 10^6 points)."""
import math
import random
import sys


def main():
    patches, n_points, out = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
    per = max(2, round(math.sqrt(n_points) / patches))  # grid steps per patch edge
    n = per * patches
    h = patches / n
    rng = random.Random(1)
    index = {}
    lines = []
    for j in range(n + 1):
        for i in range(n + 1):
            seam = i % per == 0 or j % per == 0
            x, y = i * h, j * h
            if not seam:
                x += rng.uniform(-0.1, 0.1) * h
                y += rng.uniform(-0.1, 0.1) * h
            owner = -1 if seam else (j // per) * patches + (i // per)
            index[(i, j)] = len(lines)
            lines.append("%r %r %r %d" % (x, y, 0.2 * math.sin(x) * math.sin(y), owner))
    curves = []
    horizontal, vertical = {}, {}
    for j in range(patches + 1):  # horizontal edges y = j, x from i to i + 1
        for i in range(patches):
            horizontal[(i, j)] = len(curves) + 1
            curves.append([index[(i * per + k, j * per)] for k in range(per + 1)])
    for i in range(patches + 1):  # vertical edges x = i, y from j to j + 1
        for j in range(patches):
            vertical[(i, j)] = len(curves) + 1
            curves.append([index[(i * per, j * per + k)] for k in range(per + 1)])
    with open(out, "w") as f:
        f.write("mpc 1\npoints %d\n" % len(lines))
        f.write("\n".join(lines))
        f.write("\ncurves %d\n" % len(curves))
        for c in curves:
            f.write("%d %s\n" % (len(c), " ".join(map(str, c))))
        f.write("patches %d\n" % (patches * patches))
        for j in range(patches):
            for i in range(patches):
                f.write("%d 1 4 %d %d %d %d\n" % (j * patches + i + 1, horizontal[(i, j)], vertical[(i + 1, j)],
                                                 -horizontal[(i, j + 1)], -vertical[(i, j)]))


if __name__ == "__main__":
    main()
