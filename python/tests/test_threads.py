"""The GIL while meshing, the progress callback and Ctrl-C."""

import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import sdmesh


def test_the_main_thread_runs_python_while_a_mesh_is_in_progress():
    # A Python thread meshes 8 patches one after the other (threads=1); its progress
    # callback, called after each patch (and polled between) with the GIL, reads a
    # counter the main thread keeps incrementing. Held GIL: the main thread could not run between two
    # callbacks, and the counter would not move from the first to the last.
    model = sdmesh.generate.torus(0.08)
    counter = [0]
    seen = []
    done = threading.Event()

    def progress(p):
        seen.append((p.patches_done, counter[0], threading.get_ident()))

    def work():
        try:
            sdmesh.mesh(model, threads=1, progress=progress)
        finally:
            done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        counter[0] += 1
    t.join()
    done_counts = [s[0] for s in seen]
    assert sorted(set(done_counts) - {0}) == list(range(1, 9))
    assert done_counts == sorted(done_counts)
    assert all(s[2] != threading.get_ident() for s in seen)  # from a worker thread
    assert seen[-1][1] > seen[0][1], seen


def test_progress_is_called_with_the_gil_after_each_patch():
    model = sdmesh.generate.cylinder_cuboid(0.15)
    calls, last = [], []

    def progress(p):
        calls.append((p.fraction, p.patches_done, p.n_patches, p.points_placed, p.n_points))
        last[:] = [repr(p)]

    sdmesh.mesh(model, threads=2, progress=progress)
    # One call as each patch finishes; polls between them repeat a count.
    assert sorted(set(c[1] for c in calls) - {0}) == list(range(1, 11))
    assert all(c[2] == 10 for c in calls)
    assert calls[-1][0] == 1.0
    assert calls[-1][3] == calls[-1][4] >= len(model.points)
    for a, b in zip(calls, calls[1:]):
        assert a[0] <= b[0] and a[1] <= b[1] and a[3] <= b[3]
    assert all(c[0] == pytest.approx(c[3] / c[4]) for c in calls)
    assert f"points_placed={calls[-1][3]}, n_points={calls[-1][4]})" in last[0]


class Stop(Exception):
    pass


def test_an_exception_in_progress_cancels_and_is_raised():
    model = sdmesh.generate.torus(0.1)
    calls = []

    def progress(p):
        calls.append(p.patches_done)
        raise Stop("from the callback")

    with pytest.raises(Stop, match="from the callback"):
        sdmesh.mesh(model, threads=1, progress=progress)
    assert len(calls) == 1  # no call after the one that raised
    # The library is unharmed: the same model meshes afterwards.
    assert sdmesh.check(model, sdmesh.mesh(model))["ok"]


def test_progress_returning_false_cancels():
    model = sdmesh.generate.torus(0.1)
    with pytest.raises(sdmesh.Cancelled) as e:
        sdmesh.mesh(model, threads=1, progress=lambda p: False)
    assert isinstance(e.value, sdmesh.Error)


# The child meshes a torus of about 800000 points patch after patch (threads=1,
# about 6 s in all) and says so from the first progress call, when the front of
# the second patch is advancing: mesh() polls Options::cancel in its front steps
# (its preparation of the whole model, before the first patch, does not poll it).
CHILD = textwrap.dedent("""
    import sys, sdmesh
    model = sdmesh.generate.torus(rho=0.01)
    said = []
    def progress(p):
        if not said:
            said.append(1)
            print("meshing", flush=True)
    result = sdmesh.mesh(model, threads=1, progress=progress)
    result.write(sys.argv[1])
    print("written", flush=True)
""")


def test_ctrl_c_stops_a_long_mesh_within_a_second(tmp_path):
    out = tmp_path / "never.obj"
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(out)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "meshing"
        assert child.poll() is None
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        rest, err = child.communicate(timeout=10)
        took = time.monotonic() - sent
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
    assert "KeyboardInterrupt" in err, err
    assert child.returncode in (-signal.SIGINT, 1, 130), child.returncode
    assert "written" not in rest
    assert not out.exists()
    assert took < 1.0, took
