#!/usr/bin/env bash
# Regenerates the CAD test meshes with Gmsh (OpenCASCADE kernel): each solid's
# surface mesh in MSH 4.1, ASCII and binary. sdmesh re-meshes the nodes: the
# line elements order the curves, the triangles are ignored. Run from this folder.
set -euo pipefail
make() {  # name, OpenCASCADE commands, mesh size
  printf 'SetFactory("OpenCASCADE");\n%s\nMesh.CharacteristicLengthMax = %s;\n' "$2" "$3" > "$1.geo"
  gmsh -2 "$1.geo" -o "$1.msh" -format msh41 > /dev/null
  gmsh -2 "$1.geo" -o "$1.bin.msh" -format msh41 -bin > /dev/null
  rm "$1.geo"
}
make box 'Box(1) = {0,0,0, 1,2,0.5};' 0.15
make sphere 'Sphere(1) = {0,0,0, 0.7};' 0.15
make torus 'Torus(1) = {0,0,0, 1, 0.3};' 0.12
make cylinder 'Cylinder(1) = {0,0,0, 0,0,1, 0.5};' 0.12
make cone 'Cone(1) = {0,0,0, 0,0,1, 0.5, 0};' 0.1
make bodies 'Box(1) = {0,0,0, 1,2,0.5};
Cylinder(2) = {3,0,0, 0,0,1, 0.5};
Sphere(3) = {6,0,0, 0.7};
Torus(4) = {9,0,0, 1, 0.3};' 0.12
make fused 'Box(1) = {0,0,0, 1,1,1};
Cylinder(2) = {0.5,0.5,0.5, 0,0,1.2, 0.3};
BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; }' 0.1
make plate 'Rectangle(1) = {0,0,0, 2,1};
Disk(2) = {0.5,0.5,0, 0.2};
BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; }' 0.08
