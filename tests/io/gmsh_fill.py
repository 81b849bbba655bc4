"""Fills the volumes of an sdmesh MSH file with Gmsh's 3D mesher (issue 13, item 3).

Usage: gmsh_fill.py MESH.msh OUT.txt

Gmsh reads the file's volume entities (one per closed shell, bounded by the
shell's surfaces). Gmsh 4.8 does not tetrahedralize a discrete volume it has read
(even one it wrote itself: "No elements in volume 1"), so each is replaced by a
volume of its own kernel over exactly that discrete volume's boundary, which keeps
every surface triangle. Writes to OUT.txt: one line "volume TAG: S1 S2 ..." per
file volume (its bounding surface tags, ascending), a line "tetrahedra N", a line
"nodes N", then every face used by exactly one tetrahedron as three 0-based node
numbers (node tag - 1), ascending in each line.
"""
import sys
from collections import Counter

import gmsh

path, out_path = sys.argv[1], sys.argv[2]
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setNumber("Mesh.MaxNumThreads3D", 1)
# Node tags stay the file's (model point i is node i + 1): no renumbering after meshing.
gmsh.option.setNumber("Mesh.Renumber", 0)
gmsh.open(path)
volumes = gmsh.model.getEntities(3)
lines = []
bounds = []
for dim, tag in volumes:
    surfaces = sorted(abs(t) for _, t in gmsh.model.getBoundary([(dim, tag)], oriented=False))
    bounds.append(surfaces)
    lines.append("volume %d: %s" % (tag, " ".join(map(str, surfaces))))
first = 1 + max([t for _, t in volumes] + [0])
for k, surfaces in enumerate(bounds):
    loop = gmsh.model.geo.addSurfaceLoop(surfaces, first + k)
    gmsh.model.geo.addVolume([loop], first + k)
gmsh.model.geo.synchronize()
gmsh.model.removeEntities(volumes)
gmsh.model.mesh.generate(3)
faces = Counter()
n_tets = 0
for _, tag in gmsh.model.getEntities(3):
    types, _, nodes = gmsh.model.mesh.getElements(3, tag)
    for kind, flat in zip(types, nodes):
        if kind != 4:
            raise SystemExit("element type %d in volume %d, expected tetrahedra (4)" % (kind, tag))
        for i in range(0, len(flat), 4):
            q = [int(v) - 1 for v in flat[i:i + 4]]
            n_tets += 1
            for f in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)):
                faces[tuple(sorted(q[j] for j in f))] += 1
node_tags, _, _ = gmsh.model.mesh.getNodes()
lines.append("tetrahedra %d" % n_tets)
lines.append("nodes %d" % len(node_tags))
lines.extend("%d %d %d" % f for f, n in sorted(faces.items()) if n == 1)
with open(out_path, "w") as out:
    out.write("\n".join(lines) + "\n")
gmsh.finalize()
