#!/usr/bin/python3
"""msh_parts_equal.py WHOLE.msh PART.msh...: Gmsh reads WHOLE and merges the PARTs;
exit 0 when both give the same mesh: every node tag with the same coordinates,
every element tag with the same entity, type and nodes, the same entities of
dimension 0 to 2, and each surface bounded by the same signed curves. (The whole
file's volume entities, one per closed shell, bounded by its surfaces, are not in
the parts: no rank holds every patch of a shell.) Prints the comparison."""
import sys

import gmsh


def load(files):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    for f in files:
        gmsh.merge(f)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    nodes = {}
    for k, t in enumerate(tags):  # a seam node is in each part that uses it
        nodes.setdefault(int(t), set()).add(tuple(coords[3 * k:3 * k + 3]))
    elements = {}
    for dim, entity in gmsh.model.getEntities(-1):
        if dim > 2:
            continue
        for kind, etags, enodes in zip(*gmsh.model.mesh.getElements(dim, entity)):
            n = len(enodes) // len(etags)
            for k, e in enumerate(etags):
                elements.setdefault(int(e), set()).add(
                    (dim, entity, int(kind), tuple(int(x) for x in enodes[n * k:n * k + n])))
    entities = sorted(e for e in gmsh.model.getEntities() if e[0] <= 2)
    bounds = {e: [int(b[1]) for b in gmsh.model.getBoundary([e], oriented=True, combined=False)]
              for e in entities if e[0] == 2}
    gmsh.finalize()
    return {"nodes": nodes, "elements": elements, "entities": entities, "boundaries": bounds}


whole, parts = load(sys.argv[1:2]), load(sys.argv[2:])
same = True
for key in whole:
    equal = whole[key] == parts[key]
    same = same and equal
    print(key, len(whole[key]), len(parts[key]), "same" if equal else "DIFFERENT")
sys.exit(0 if same else 1)
