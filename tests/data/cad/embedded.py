#!/usr/bin/python3
"""Regenerates the Gmsh models with embedded entities (Curve/Point In Surface, via
gmsh.model.mesh.embed): OpenCASCADE plane, cylinder, sphere and box, meshed in 2D
and written as MSH 4.1 (ASCII). sdmesh re-meshes their nodes; the embedded curves
must come out as edges. Run from this folder: /usr/bin/python3 embedded.py"""
import math
import gmsh

def surface_at(box_test):
    for dim, tag in gmsh.model.getEntities(2):
        if box_test(gmsh.model.getBoundingBox(dim, tag)):
            return tag
    raise RuntimeError("no such surface")

def finish(name, size, embeds, points=()):
    occ = gmsh.model.occ
    occ.synchronize()
    for surface, curves in embeds:
        gmsh.model.mesh.embed(1, curves, 2, surface)
    for surface, pts in points:
        gmsh.model.mesh.embed(0, pts, 2, surface)
    gmsh.option.setNumber("Mesh.CharacteristicLengthMax", size)
    gmsh.model.mesh.generate(2)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.write(name + ".msh")

def model(name):
    gmsh.clear()
    gmsh.model.add(name)
    return gmsh.model.occ

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)

# A plane rectangle: a crack, a T of three lines, a closed circle (not a hole), a point.
occ = model("embedded_plane")
occ.addRectangle(0, 0, 0, 2, 1, 1)
p = [occ.addPoint(x, y, 0) for x, y in [(0.2, 0.5), (0.8, 0.55), (1.2, 0.2), (1.2, 0.5), (1.2, 0.8), (1.5, 0.5), (0.5, 0.85)]]
lines = [occ.addLine(p[0], p[1]), occ.addLine(p[2], p[3]), occ.addLine(p[3], p[4]), occ.addLine(p[3], p[5])]
circle = occ.addCircle(1.65, 0.3, 0, 0.12)
finish("embedded_plane", 0.08, [(1, lines + [circle])], [(1, [p[6]])])

# A cylinder (radius 0.5, height 1): on its side, away from its seam (at angle 0),
# an arc nearly round it at mid-height, a shorter arc and an axial line.
occ = model("embedded_cylinder")
occ.addCylinder(0, 0, 0, 0, 0, 1, 0.5)
occ.synchronize()
side = surface_at(lambda b: b[2] < 1e-6 and b[5] > 1 - 1e-6)
ring = occ.addCircle(0, 0, 0.5, 0.5, angle1=0.4, angle2=5.9)
arc = occ.addCircle(0, 0, 0.25, 0.5, angle1=0.5, angle2=2.5)
a = occ.addPoint(0, 0.5, 0.62)
b = occ.addPoint(0, 0.5, 0.9)
axial = occ.addLine(a, b)
finish("embedded_cylinder", 0.07, [(side, [ring, arc, axial])])

# A sphere (radius 0.7): a parallel arc away from the seam and a meridian arc.
occ = model("embedded_sphere")
occ.addSphere(0, 0, 0, 0.7)
occ.synchronize()
sphere = gmsh.model.getEntities(2)[0][1]
z = 0.3
arc = occ.addCircle(0, 0, z, math.sqrt(0.49 - z * z), angle1=0.8, angle2=4.5)
meridian = occ.addCircle(0, 0, 0, 0.7, angle1=1.4, angle2=2.55)
occ.rotate([(1, meridian)], 0, 0, 0, 0, 1, 0, -math.pi / 2)  # (x, y, 0) -> (0, y, x)
finish("embedded_sphere", 0.08, [(sphere, [arc, meridian])])

# A box: a crack in its top face, a closed rectangle in its front face.
occ = model("embedded_box")
occ.addBox(0, 0, 0, 1, 2, 0.5)
occ.synchronize()
top = surface_at(lambda b: b[2] > 0.5 - 1e-6)
front = surface_at(lambda b: b[4] < 1e-6)
c1 = occ.addLine(occ.addPoint(0.2, 0.3, 0.5), occ.addPoint(0.7, 1.6, 0.5))
q = [occ.addPoint(x, 0, zz) for x, zz in [(0.3, 0.1), (0.7, 0.1), (0.7, 0.4), (0.3, 0.4)]]
rect = [occ.addLine(q[i], q[(i + 1) % 4]) for i in range(4)]
finish("embedded_box", 0.08, [(top, [c1]), (front, rect)])
gmsh.finalize()
