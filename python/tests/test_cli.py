"""python3 -m sdmesh: the CLI's commands, output and exit codes."""

import os

from conftest import DATA, run, run_module


def summary_head(text):
    """The summary line of `sdmesh mesh` up to its timings."""
    return text.split(" s (read")[0].rsplit(", ", 1)[0]


def test_python_m_sdmesh_mesh_is_the_cli(tmp_path, cli):
    src = os.path.join(DATA, "square_hole.mpc")
    mod = run_module(["mesh", src, "-o", str(tmp_path / "a.obj"), "--threads", "1"])
    ref = run([cli, "mesh", src, "-o", str(tmp_path / "b.obj"), "--threads", "1"])
    assert mod.returncode == ref.returncode == 0, mod.stderr
    assert summary_head(mod.stdout) == summary_head(ref.stdout).replace("b.obj", "a.obj")
    assert "13 points, 18 triangles" in mod.stdout
    assert (tmp_path / "a.obj").read_bytes() == (tmp_path / "b.obj").read_bytes()


def test_python_m_sdmesh_error_exit_codes_are_the_clis(tmp_path, cli):
    missing = str(tmp_path / "missing.mpc")
    mod = run_module(["mesh", missing, "-o", str(tmp_path / "x.obj")])
    ref = run([cli, "mesh", missing, "-o", str(tmp_path / "x.obj")])
    assert mod.returncode == ref.returncode == 2
    assert mod.stderr == ref.stderr and mod.stderr.startswith("sdmesh: error: ")
    assert not (tmp_path / "x.obj").exists()
    bad = run_module(["mesh", "--orientation", "up"])
    assert bad.returncode == 2
    check = run_module(["check", os.path.join(DATA, "square_hole.mpc"), str(tmp_path / "none.obj")])
    assert check.returncode == 2


def test_python_m_sdmesh_version_and_generate(tmp_path, cli):
    mod = run_module(["--version"])
    assert mod.returncode == 0 and mod.stdout == run([cli, "--version"]).stdout
    assert run_module(["generate", "torus", "-o", str(tmp_path / "t.mpc")]).returncode == 0
    import sdmesh
    assert sdmesh.read(tmp_path / "t.mpc").n_points == 684
    assert mod.stdout.strip() == "sdmesh " + sdmesh.__version__
