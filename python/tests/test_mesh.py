"""sdmesh.mesh(), Result and check(): the CLI's triangles, every point a vertex, the
certificate as `sdmesh check` prints it, meshio, errors with their facts."""

import os
import re

import meshio
import numpy as np
import pytest

import sdmesh
from conftest import DATA, run, used_all_points


@pytest.mark.parametrize("make", [lambda: sdmesh.read(os.path.join(DATA, "square_hole.mpc")),
                                  lambda: sdmesh.generate.torus(0.35),
                                  lambda: sdmesh.generate.cylinder_sphere(0.2),
                                  lambda: sdmesh.generate.plane_holes(0.05)])
def test_mesh_gives_the_clis_mesh(tmp_path, cli, make):
    model = make()
    model.write(tmp_path / "in.mpc")
    r = sdmesh.mesh(model)
    r.write(tmp_path / "py.obj")
    out = run([cli, "mesh", str(tmp_path / "in.mpc"), "-o", str(tmp_path / "cli.obj")])
    assert out.returncode == 0, out.stderr
    n_cli = int(re.search(r"(\d+) triangles", out.stdout).group(1))
    assert len(r.triangles) == n_cli
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()
    assert used_all_points(r.triangles, model.n_points)
    assert sdmesh.check(model, r)["ok"]


def test_result_arrays_and_reports():
    model = sdmesh.generate.torus(0.35)
    r = sdmesh.mesh(model, threads=2)
    assert r.triangles.shape == (len(r.triangles), 3) and r.triangles.dtype == np.int32
    assert r.triangle_patch.shape == (len(r.triangles),)
    assert np.all(np.diff(r.triangle_patch) >= 0)  # patch p before patch p + 1
    assert len(r.patches) == len(model.patches) == 8
    assert [p["tag"] for p in r.patches] == list(range(1, 9))
    assert sum(p["triangles"] for p in r.patches) == len(r.triangles)
    assert all(p["error"] == "" for p in r.patches)
    np.testing.assert_array_equal(np.bincount(r.triangle_patch), [p["triangles"] for p in r.patches])
    # The closed torus: one part, 2n - 0 triangles (Euler characteristic 0).
    assert len(r.triangles) == 2 * model.n_points
    assert len(r.parts) == 1 and r.parts[0]["closed"] and r.parts[0]["volume_after"] > 0
    # The same triangles on one thread (determinism).
    np.testing.assert_array_equal(sdmesh.mesh(model, threads=1).triangles, r.triangles)


def test_orientation_modes():
    model = sdmesh.generate.torus(0.5)
    out = sdmesh.mesh(model, orientation="outward")
    inward = sdmesh.mesh(model, orientation="inward")
    assert inward.parts[0]["volume_after"] == pytest.approx(-out.parts[0]["volume_after"])
    assert sorted(set(inward.flipped_patches) ^ set(out.flipped_patches)) == list(range(8))
    assert sdmesh.check(model, inward)["ok"]
    with pytest.raises(ValueError, match="orientation"):
        sdmesh.mesh(model, orientation="sideways")
    with pytest.raises(ValueError, match="threads"):
        sdmesh.mesh(model, threads=-1)


def cli_check_counts(text):
    """The `sdmesh check` table (a 22-column name, a space, the value) as
    {property: count}, for the rows whose value is a count."""
    counts = {}
    for line in text.splitlines():
        m = re.match(r"(-?\d+)(\s|$)", line[23:])
        if len(line) > 23 and line[22] == " " and m:
            counts[line[:22].strip()] = int(m.group(1))
    return counts


NAMES = {"points lost": "lost_points", "badly oriented": "bad_orientation", "missing boundary": "missing_boundary",
         "missing embedded": "missing_constraints",
         "non-manifold edges": "nonmanifold_edges", "open interior edges": "open_interior_edges",
         "Delaunay violations": "delaunay_violations", "degenerate triangles": "degenerate", "folds": "folds",
         "vertices, several fans": "nonmanifold_vertices", "intersecting pairs": "intersections",
         "foreign triangles": "foreign_triangles", "bad Euler patches": "bad_euler",
         "patches with genus": "patches_with_genus", "sharp edges": "sharp_edges", "free edges": "free_edges",
         "Euler characteristic": "euler_characteristic"}


@pytest.mark.parametrize("drop", [0, 3])
def test_check_is_the_clis_certificate(tmp_path, cli, drop):
    model = sdmesh.generate.cylinder_cuboid(0.25)
    model.write(tmp_path / "m.mpc")
    r = sdmesh.mesh(model)
    triangles = r.triangles[drop:]  # dropping triangles must fail the check
    sdmesh.Result(model, triangles, r.triangle_patch[drop:]).write(tmp_path / "m.obj")
    out = run([cli, "check", str(tmp_path / "m.mpc"), str(tmp_path / "m.obj")])
    assert out.returncode == (0 if drop == 0 else 3), out.stderr
    printed = cli_check_counts(out.stdout)
    assert set(printed) == set(NAMES)
    # A bare array: the patches and flips found as `sdmesh check` finds them.
    cert = sdmesh.check(model, triangles)
    for name, key in NAMES.items():
        assert cert[key] == printed[name], name
    assert cert["ok"] == (drop == 0)
    assert cert["ok"] == ("verdict: ok" in out.stdout)
    if drop:
        assert cert["open_interior_edges"] > 0 and cert["failures"]
    else:
        assert cert == {**sdmesh.check(model, r), "flipped_patches": cert["flipped_patches"]}
    # The mesh file read back gives the same certificate.
    assert sdmesh.check(model, sdmesh.read_mesh(tmp_path / "m.obj", model)) == cert


def test_to_meshio_carries_the_patch_tags(tmp_path):
    model = sdmesh.read(os.path.join(DATA, "square_hole.mpc"))  # tag 5
    model2 = sdmesh.generate.cylinder_sphere(0.25)
    for m, tags in ((model, {5}), (model2, {1, 2, 3, 4})):
        r = sdmesh.mesh(m)
        mesh = r.to_meshio()
        assert isinstance(mesh, meshio.Mesh)
        np.testing.assert_array_equal(mesh.points, m.points)
        np.testing.assert_array_equal(mesh.cells_dict["triangle"], r.triangles)
        r.write(tmp_path / "m.vtk")
        back = meshio.read(tmp_path / "m.vtk")
        np.testing.assert_array_equal(mesh.cell_data["patch_tag"][0], back.cell_data["patch_tag"][0].ravel())
        assert set(mesh.cell_data["patch_tag"][0].tolist()) == tags


def ball_cloud():
    """A loop around the equator of a ball filled with points: no surface, the front
    cannot close (tests/parallel/mesh_files_test.cpp's ball_cloud, numpy's points)."""
    a = 2 * np.pi * np.arange(40) / 40
    loop = np.stack([np.cos(a), np.sin(a), np.zeros(40)], axis=1)
    rng = np.random.default_rng(7)
    q = rng.uniform(-1, 1, size=(4000, 3))
    q = q[(q ** 2).sum(axis=1) <= 0.8][:1000]
    points = np.vstack([loop, q])
    owner = np.r_[np.full(40, -1), np.zeros(len(q), dtype=int)]
    return sdmesh.Model(points, [list(range(40)) + [0]], [{"tag": 4, "loops": [[1]]}], owner)


def test_mesh_error_carries_the_patch():
    model = ball_cloud()
    with pytest.raises(sdmesh.MeshError) as e:
        sdmesh.mesh(model)
    assert isinstance(e.value, sdmesh.Error)
    assert e.value.patch == 0
    assert str(e.value).startswith("patch 0: ")
    r = sdmesh.mesh(model, keep_going=True)
    assert r.patches[0]["error"] != "" and len(r.triangles) == 0


def test_an_invalid_geometry_is_an_input_error():
    # A bow tie: the loop crosses itself.
    pts = np.array([[0, 0, 0], [1, 1, 0], [1, 0, 0], [0, 1, 0]], dtype=float)
    with pytest.raises(sdmesh.InputError):
        sdmesh.mesh(sdmesh.Model(pts, [[0, 1, 2, 3, 0]], [[[1]]]))
