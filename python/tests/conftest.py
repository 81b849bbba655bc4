"""Shared fixtures of the Python tests (run by ctest: python/CMakeLists.txt sets the
environment). A skipped test counts as failed: a missing tool is a failure here."""

import os
import subprocess
import sys

import pytest

DATA = os.environ.get("SDMESH_TEST_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "tests", "data"))


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Turns a skip into a failure: nothing in these tests may be skipped."""
    outcome = yield
    report = outcome.get_result()
    if report.skipped:
        report.outcome = "failed"
        report.longrepr = f"skipped tests fail here (the suite must not skip): {report.longrepr}"


@pytest.fixture(scope="session")
def cli():
    """The sdmesh CLI binary of this build."""
    path = os.environ["SDMESH_CLI"]
    assert os.access(path, os.X_OK), path
    return path


def run(args, **kw):
    """Runs a command, capturing text output."""
    return subprocess.run(args, capture_output=True, text=True, timeout=120, **kw)


def run_module(args, **kw):
    """python3 -m sdmesh ARGS with this interpreter."""
    return run([sys.executable, "-m", "sdmesh"] + list(args), **kw)


def used_all_points(triangles, n_points):
    """True when every point 0..n_points-1 is a vertex of some triangle."""
    import numpy as np

    return np.array_equal(np.unique(triangles), np.arange(n_points))
