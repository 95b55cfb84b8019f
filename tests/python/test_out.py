"""out= and threads= of the batch kernels (front_center, point_in_rear, point_in_world, forward), and the
vectorised sin/cos behind them (asmkin._core._simd_backend(), docs/performance.md)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import asmkin
import numpy as np
import pytest

M = asmkin.Mechanism.reference()
R = M.joint_ranges()


def joints(n, seed=0):
    rng = np.random.default_rng(seed)
    lo = np.array([R.rear_pitch.lo, R.steer.lo, M.roll_limits.lo, R.front_pitch.lo])
    hi = np.array([R.rear_pitch.hi, R.steer.hi, M.roll_limits.hi, R.front_pitch.hi])
    return tuple(rng.uniform(lo[k], hi[k], n) for k in range(4))


def poses(n, seed=1):
    return np.random.default_rng(seed).uniform(-1.0, 1.0, (n, 6))


def points(n, seed=2):
    return np.random.default_rng(seed).uniform(-1.0, 1.0, (n, 3))


# Each call as f(q, **kw) on n configurations, with its result's trailing shape.
CALLS = {
    "front_center": (lambda q, n, **kw: M.front_center(*q, **kw), (3,)),
    "point_in_rear": (lambda q, n, **kw: M.point_in_rear(points(n), *q, **kw), (3,)),
    "point_in_world": (lambda q, n, **kw: M.point_in_world(points(n), *q, rear_pose=poses(n), **kw), (3,)),
    "point_in_world_no_pose": (lambda q, n, **kw: M.point_in_world(points(n), *q, **kw), (3,)),
    "forward": (lambda q, n, **kw: M.forward(*q, **kw), (4, 4)),
    "forward_pose": (lambda q, n, **kw: M.forward(*q, rear_pose=poses(n), **kw), (4, 4)),
}


@pytest.mark.parametrize("name", CALLS)
def test_out_is_filled_and_returned(name):
    call, core = CALLS[name]
    n = 1000
    q = joints(n)
    expected = call(q, n)
    out = np.full((n, *core), np.nan)
    got = call(q, n, out=out)
    assert got is out
    np.testing.assert_array_equal(out, expected)
    # Reusing the same array again, and with limits off.
    assert call(q, n, out=out, limits="ignore") is out
    np.testing.assert_array_equal(out, expected)


def test_out_scalar_call_and_broadcast_shapes():
    # A scalar call's result has the bare core shape; out must have it too.
    q1 = (0.1, -0.2, 0.05, 0.3)
    for call, core in ((M.front_center, (3,)), (M.forward, (4, 4))):
        out = np.empty(core)
        assert call(*q1, out=out) is out
        np.testing.assert_array_equal(out, call(*q1))
    out = np.empty(3)
    assert M.point_in_world((0.1, 0.2, 0.3), *q1, rear_pose=(1, 2, 3, 0.1, 0.2, 0.3), out=out) is out
    np.testing.assert_array_equal(out, M.point_in_world((0.1, 0.2, 0.3), *q1, rear_pose=(1, 2, 3, 0.1, 0.2, 0.3)))
    # Broadcast (3, 1) against (4,): out is (3, 4) + core.
    tr = np.linspace(R.rear_pitch.lo, R.rear_pitch.hi, 3)[:, None]
    phi = np.linspace(R.steer.lo, R.steer.hi, 4)
    out = np.empty((3, 4, 3))
    assert M.front_center(tr, phi, 0.0, 0.1, out=out) is out
    np.testing.assert_array_equal(out, M.front_center(tr, phi, 0.0, 0.1))
    out = np.empty((3, 4, 4, 4))
    assert M.forward(tr, phi, 0.0, 0.1, out=out) is out
    np.testing.assert_array_equal(out, M.forward(tr, phi, 0.0, 0.1))
    # An empty batch.
    out = np.empty((0, 3))
    assert M.front_center(np.empty(0), 0.0, 0.0, 0.0, out=out) is out


def test_out_refuses_big_endian_and_unaligned_arrays_and_leaves_them_alone():
    # The other refusals (type, dtype, shape, layout, read-only) are rows P-46 to P-50 of the errors table.
    q = joints(10)
    with pytest.raises(TypeError, match=r"out.*>f8"):
        M.front_center(*q, out=np.empty((10, 3), ">f8"))
    unaligned = np.frombuffer(bytearray(10 * 3 * 8 + 1), np.uint8)[1:].view(np.float64).reshape(10, 3)
    if not unaligned.flags.aligned:
        with pytest.raises(ValueError, match=r"out.*not aligned"):
            M.front_center(*q, out=unaligned)
    # A failed out check leaves the array alone.
    keep = np.full((10, 4), 7.0)
    with pytest.raises(ValueError):
        M.front_center(*q, out=keep)
    assert (keep == 7.0).all()


def test_out_may_alias_an_input():
    n = 500
    q = joints(n)
    p = points(n)
    expected = M.point_in_rear(p, *q)
    assert M.point_in_rear(p, *q, out=p) is p
    np.testing.assert_array_equal(p, expected)
    pose = poses(n)
    expected = M.point_in_world(pose[:, :3].copy(), *q, rear_pose=pose)
    target = np.ascontiguousarray(pose[:, :3])
    assert M.point_in_world(target, *q, rear_pose=pose, out=target) is target
    np.testing.assert_array_equal(target, expected)


def test_errors_still_name_the_element_with_out():
    q = [x.copy() for x in joints(100)]
    q[1][37] = np.nan
    out = np.full((100, 3), 5.0)
    with pytest.raises(ValueError, match=r"phi\[37\] = nan"):
        M.front_center(*q, out=out)
    assert (out == 5.0).all()  # every element is checked before anything is written
    q[1][37] = 0.0
    q[2][80] = M.roll_limits.hi + 0.1
    with pytest.raises(ValueError, match=r"psi\[80\] = .*roll limits"):
        M.forward(*q, out=np.empty((100, 4, 4)))
    M.forward(*q, out=np.empty((100, 4, 4)), limits="ignore")
    pose = poses(100)
    pose[3, 5] = np.inf
    q[2][80] = 0.0
    with pytest.raises(ValueError, match=r"rear_pose\[3\]\.phi1"):
        M.point_in_world(points(100), *q, rear_pose=pose, out=np.empty((100, 3)))


def test_large_batch_error_names_the_first_bad_element_whatever_the_threads():
    n = 200_000
    q = [x.copy() for x in joints(n)]
    q[0][150_001] = R.rear_pitch.hi + 1.0  # in the second thread's half
    q[3][199_999] = np.nan
    for threads in (None, 1, 2):
        with pytest.raises(ValueError, match=r"theta_r\[150001\]"):
            M.front_center(*q, threads=threads)
        with pytest.raises(ValueError, match=r"theta_f\[199999\] = nan"):
            M.front_center(*q, limits="ignore", threads=threads)


@pytest.mark.parametrize("name", ["front_center", "forward"])
def test_splitting_the_batch_anywhere_gives_the_same_bits(name):
    # The thread count changing no bit is test_threads.py's.
    call, _ = CALLS[name]
    n = 3 * 32768 + 11
    q = joints(n, seed=5)
    whole = call(q, n)
    parts = [call(tuple(x[a:b] for x in q), b - a) for a, b in ((0, 1), (1, 67), (67, 40_000), (40_000, n))]
    np.testing.assert_array_equal(np.concatenate(parts), whole)


def test_simd_backend_and_the_scalar_fallback_agree():
    backend = asmkin._core._simd_backend()
    assert backend in ("scalar", "avx2", "avx512")
    code = (
        "import json, numpy as np, asmkin\n"
        "m = asmkin.Mechanism.reference()\n"
        "q = [np.linspace(-0.2, 0.2, 1001) * s for s in (1.0, 2.0, 1.5, 2.2)]\n"
        "print(json.dumps([asmkin._core._simd_backend(), m.forward(*q).tolist()]))\n"
    )
    results = {}
    for choice in ("scalar", "avx2", "avx512"):
        env = dict(os.environ, ASMKIN_SIMD=choice)
        run = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
        got_backend, T = json.loads(run.stdout)
        if choice == "scalar":
            assert got_backend == "scalar"
        results[got_backend] = np.array(T)
    for name, T in results.items():
        # A few ulp of sin/cos apart at most: entries are of order 1 m.
        np.testing.assert_allclose(T, results["scalar"], rtol=0, atol=4e-15, err_msg=name)
    if "avx2" in results and "avx512" in results:  # the two vector paths give the same bits
        np.testing.assert_array_equal(results["avx2"], results["avx512"])
