"""sdmesh.Model, read() and Model.write(): the points without a copy, the library's
own checks and messages, errors with their file and line, every input format."""

import os

import numpy as np
import pytest

import sdmesh
from sdmesh import _sdmesh
from conftest import DATA, run

SQUARE = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.4, 0]], dtype=np.float64)


def square_model(points=SQUARE):
    return sdmesh.Model(points, curves=[[0, 1, 2, 3, 0]], patches=[[[1]]])


def test_c_contiguous_float64_points_are_used_without_a_copy():
    pts = SQUARE.copy()
    m = square_model(pts)
    assert m.points is pts
    # What the C++ side sees through the Eigen::Ref is the array's own buffer.
    assert _sdmesh.points_address(m.points) == pts.__array_interface__["data"][0]
    # ... so a later change is what the library meshes and writes.
    pts[4] = [0.25, 0.75, 0]
    r = sdmesh.mesh(m)
    assert sdmesh.check(m, r)["ok"]
    assert len(r.triangles) == 4


def test_a_change_to_the_points_reaches_the_written_model(tmp_path):
    pts = SQUARE.copy()
    m = square_model(pts)
    pts[4, 1] = 0.625
    m.write(tmp_path / "m.mpc")
    back = sdmesh.read(tmp_path / "m.mpc")
    assert back.points[4, 1] == 0.625
    np.testing.assert_array_equal(back.points, pts)


@pytest.mark.parametrize("points", [SQUARE.astype(np.float32), np.asfortranarray(SQUARE), SQUARE.tolist(),
                                    SQUARE[:, [0, 1, 2]].copy(order="F"), np.repeat(SQUARE, 2, axis=0)[::2]])
def test_other_points_are_converted_once(points):
    m = square_model(points)
    assert m.points is not points
    assert m.points.dtype == np.float64 and m.points.flags.c_contiguous
    np.testing.assert_array_equal(m.points, np.asarray(points, dtype=np.float64))
    # Converted at construction, never again: the C++ side views the model's array.
    assert _sdmesh.points_address(m.points) == m.points.__array_interface__["data"][0]


def test_read_points_view_the_library_buffer():
    m = sdmesh.read(os.path.join(DATA, "square_hole.mpc"))
    assert m.points.shape == (13, 3)
    assert not m.points.flags.owndata  # the base is the library's std::vector<Point3>
    assert m.points[12].tolist() == [2.0, 0.7, 0.0]
    assert m.file.endswith("square_hole.mpc")


def write_bad(tmp_path, text):
    path = tmp_path / "bad.mpc"
    path.write_text(text)
    return str(path)


def test_model_checks_are_the_librarys_with_its_messages(tmp_path, cli):
    # A loop that does not close: check_model()'s message, the same as the CLI gives
    # for the same model read from a file (there with the patch's line, 12).
    with pytest.raises(sdmesh.InputError) as e:
        sdmesh.Model(SQUARE, curves=[[0, 1, 2], [2, 3, 0]], patches=[[[1]]])
    assert e.value.file == "" and e.value.line == 0
    assert e.value.problem == "patch 0, loop 1 does not close: it starts at point 0 but ends at point 2"
    assert str(e.value) == "<model>: " + e.value.problem
    path = write_bad(tmp_path, "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\n1 1 0 -1\n0 1 0 -1\n0.5 0.4 0 0\n"
                               "curves 2\n3 0 1 2\n3 2 3 0\npatches 1\n1 1 1 1\n")
    out = run([cli, "mesh", path, "-o", str(tmp_path / "x.obj")])
    assert out.returncode == 2
    assert out.stderr == f"sdmesh: error: {path}: line 12: {e.value.problem}\n"
    with pytest.raises(sdmesh.InputError) as from_file:
        sdmesh.read(path)
    assert (from_file.value.file, from_file.value.line, from_file.value.problem) == (path, 12, e.value.problem)
    # An owner outside the patches.
    with pytest.raises(sdmesh.InputError, match="owner"):
        sdmesh.Model(SQUARE, [[0, 1, 2, 3, 0]], [[[1]]], owner=[-1, -1, -1, -1, 3])
    # Several patches need owners.
    with pytest.raises(sdmesh.InputError, match="owner is needed"):
        sdmesh.Model(SQUARE, [[0, 1, 2, 3, 0]], [[[1]], [[-1]]])
    # Signed 1-based references: 0 is none.
    with pytest.raises(sdmesh.InputError, match="curve reference 0"):
        sdmesh.Model(SQUARE, [[0, 1, 2, 3, 0]], [[[0]]])
    with pytest.raises(sdmesh.InputError, match="out of range"):
        sdmesh.Model(SQUARE, [[0, 1, 2, -3, 0]], [[[1]]])
    with pytest.raises(ValueError):
        sdmesh.Model(SQUARE[:, :2], [[0, 1, 2, 3, 0]], [[[1]]])


def test_a_malformed_file_raises_input_error_with_file_and_line(tmp_path):
    # Line 5 holds a coordinate that is no number.
    path = write_bad(tmp_path, "mpc 1\npoints 5\n0 0 0 -1\n1 0 0 -1\n1 abc 0 -1\n0 1 0 -1\n0.5 0.4 0 0\n"
                               "curves 1\n5 0 1 2 3 0\npatches 1\n1 1 1 1\n")
    with pytest.raises(sdmesh.InputError) as e:
        sdmesh.read(path)
    assert isinstance(e.value, sdmesh.Error)
    assert e.value.file == path
    assert e.value.line == 5
    assert str(e.value).startswith(f"{path}: line 5: ")
    with pytest.raises(sdmesh.IoError) as e:
        sdmesh.read(tmp_path / "missing.mpc")
    assert e.value.file == str(tmp_path / "missing.mpc")
    assert isinstance(e.value, sdmesh.Error)


def test_every_input_format(tmp_path):
    mpc = sdmesh.read(os.path.join(DATA, "square_hole.mpc"))
    poly = sdmesh.read(os.path.join(DATA, "square_hole.poly"))
    assert mpc.n_points == 13 and poly.n_points == mpc.n_points
    r = sdmesh.mesh(mpc)
    assert len(sdmesh.mesh(poly).triangles) == len(r.triangles)
    # .msh as the library writes it reads back as the model, and meshes alike.
    r.write(tmp_path / "m.msh")
    msh = sdmesh.read(tmp_path / "m.msh")
    np.testing.assert_array_equal(msh.points, mpc.points)
    assert len(sdmesh.mesh(msh).triangles) == len(r.triangles)


def test_model_write_round_trip_and_format(tmp_path):
    t = sdmesh.generate.torus(0.5)
    t.write(tmp_path / "t.mpc")
    back = sdmesh.read(tmp_path / "t.mpc")
    np.testing.assert_array_equal(back.points, t.points)
    np.testing.assert_array_equal(back.owner, t.owner)
    assert back.patches == t.patches
    assert all(np.array_equal(a, b) for a, b in zip(back.curves, t.curves))
    with pytest.raises(sdmesh.InputError) as e:
        t.write(tmp_path / "t.obj")
    assert e.value.file == str(tmp_path / "t.obj")
    assert not (tmp_path / "t.obj").exists()
    with pytest.raises(sdmesh.IoError):
        t.write(tmp_path / "no" / "t.mpc")


GENERATORS = [
    ("plane_holes", {"rho": 0.05, "seed": 3}, ["plane-holes", "--rho", "0.05", "--seed", "3"]),
    ("plane_holes", {}, ["plane-holes"]),
    ("square_lattice", {"n": 7, "h": 0.5}, ["square-lattice", "--n", "7", "--h", "0.5"]),
    ("square_lattice", {}, ["square-lattice"]),
    ("hex_lattice", {"n": 4, "h": 2.0}, ["hex-lattice", "--n", "4", "--h", "2"]),
    ("hex_lattice", {}, ["hex-lattice"]),
    ("torus", {}, ["torus"]),
    ("torus", {"rho": 0.5}, ["torus", "--rho", "0.5"]),
    ("cylinder_sphere", {}, ["cylinder-sphere"]),
    ("cylinder_cuboid", {}, ["cylinder-cuboid"]),
    ("cylinder_cuboid", {"rho": 0.2}, ["cylinder-cuboid", "--rho", "0.2"]),
    ("sphere_cap", {}, ["sphere-cap"]),
    ("sphere_cap", {"rho": 0.2}, ["sphere-cap", "--rho", "0.2"]),
    ("sphere_cap", {"triangles": 2000}, ["sphere-cap", "--triangles", "2000"]),
]


@pytest.mark.parametrize("name,kwargs,args", GENERATORS)
def test_generators_give_the_clis_models(tmp_path, cli, name, kwargs, args):
    model = getattr(sdmesh.generate, name)(**kwargs)
    model.write(tmp_path / "py.mpc")
    out = run([cli, "generate"] + args + ["-o", str(tmp_path / "cli.mpc")])
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "py.mpc").read_bytes() == (tmp_path / "cli.mpc").read_bytes()


def test_generator_parameters_are_checked():
    with pytest.raises(sdmesh.InputError):
        sdmesh.generate.torus(rho=2)
    with pytest.raises(ValueError):
        sdmesh.generate.sphere_cap(rho=0.2, triangles=100)
    assert sdmesh.generate.torus().n_points == 684
    assert sdmesh.generate.sphere_cap().n_points == 5248
