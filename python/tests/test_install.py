"""cmake --install puts the package where Debian's python3 finds it under the
prefix, with its stubs, and python3 -m sdmesh finds the installed CLI."""

import os
import subprocess
import sys

from conftest import run


def test_installed_package_imports_meshes_and_runs_the_cli(tmp_path):
    build = os.environ["SDMESH_BUILD"]
    prefix = tmp_path / "prefix"
    out = run([os.environ.get("CMAKE_COMMAND", "cmake"), "--install", build, "--prefix", str(prefix)])
    assert out.returncode == 0, out.stderr
    site = prefix / "lib" / f"python3.{sys.version_info.minor}" / "dist-packages"
    for f in ("__init__.py", "__init__.pyi", "generate.pyi", "py.typed", "_cli.py", "__main__.py"):
        assert (site / "sdmesh" / f).is_file(), f
    assert (prefix / "bin" / "sdmesh").is_file()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import sdmesh; m = sdmesh.generate.torus(); r = sdmesh.mesh(m); "
            "print(sdmesh.__file__); print(len(r.triangles), sdmesh.check(m, r)['ok'])")
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert got.returncode == 0, got.stderr
    where, counts = got.stdout.splitlines()
    assert where.startswith(str(site))
    assert counts == "1368 True"
    cli = subprocess.run([sys.executable, "-m", "sdmesh", "--version"], capture_output=True, text=True, env=env,
                         cwd=tmp_path)
    assert cli.returncode == 0 and cli.stdout.startswith("sdmesh ")
