"""NumPy broadcasting of the Mechanism calls: output shapes, the bare shape of a scalar call, integer
dtypes, lists, and shapes that do not broadcast. Every element is compared with a Python loop over the
scalar chain functions asmkin.forward(chain, JointAngles(...)) & co. The float dtypes, strided views,
empty arrays and the dtype and core-dimension errors are test_errors_table.py's rows P-39 to P-44."""

import asmkin
import numpy as np
import oracles
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

M = oracles.local_mechanism()
R = M.joint_ranges()
CHAIN = M.chain
LIMITS = [R.rear_pitch, R.steer, M.roll_limits, R.front_pitch]
NAMES = ["theta_r", "phi", "psi", "theta_f"]


def inside(i, shape, seed):
    """Angles of joint i spread over its range, of the given shape."""
    lo, hi = LIMITS[i][0], LIMITS[i][1]
    rng = np.random.default_rng(seed)
    return lo + (hi - lo) * rng.uniform(0.0, 1.0, size=shape)


def loop_forward(tr, phi, psi, tf, pose=None):
    tr, phi, psi, tf = np.broadcast_arrays(*(np.asarray(x, float) for x in (tr, phi, psi, tf)))
    out = np.empty((*tr.shape, 4, 4))
    for idx in np.ndindex(tr.shape):
        p = None if pose is None else asmkin.RearPose(*np.broadcast_to(pose, (*tr.shape, 6))[idx])
        out[idx] = asmkin.forward(CHAIN, asmkin.JointAngles(tr[idx], phi[idx], psi[idx], tf[idx]), p)
    return out


def loop_frames(tr, phi, psi, tf):
    tr, phi, psi, tf = np.broadcast_arrays(*(np.asarray(x, float) for x in (tr, phi, psi, tf)))
    out = np.empty((*tr.shape, 5, 4, 4))
    for idx in np.ndindex(tr.shape):
        out[idx] = asmkin.frames(CHAIN, asmkin.JointAngles(tr[idx], phi[idx], psi[idx], tf[idx]))
    return out


def loop_points(point, tr, phi, psi, tf, pose=None):
    shape = np.broadcast_shapes(
        np.shape(point)[:-1], *(np.shape(x) for x in (tr, phi, psi, tf)), () if pose is None else np.shape(pose)[:-1]
    )
    point = np.broadcast_to(point, (*shape, 3))
    tr, phi, psi, tf = (np.broadcast_to(x, shape) for x in (tr, phi, psi, tf))
    out = np.empty((*shape, 3))
    for idx in np.ndindex(shape):
        q = asmkin.JointAngles(tr[idx], phi[idx], psi[idx], tf[idx])
        if pose is None:
            out[idx] = asmkin.point_in_rear(CHAIN, q, point[idx])
        else:
            out[idx] = asmkin.point_in_world(
                CHAIN, q, point[idx], asmkin.RearPose(*np.broadcast_to(pose, (*shape, 6))[idx])
            )
    return out


# ---- scalars give bare shapes ---------------------------------------------------------------------


def test_scalar_shapes():
    q = (0.1, -0.2, 0.05, 0.1)
    assert M.forward(*q).shape == (4, 4)
    assert M.frames(*q).shape == (5, 4, 4)
    assert M.front_center(*q).shape == (3,)
    assert M.point_in_rear((0.1, 0.2, 0.3), *q).shape == (3,)
    assert M.point_in_world((0.1, 0.2, 0.3), *q, rear_pose=np.zeros(6)).shape == (3,)
    assert M.forward(*q, rear_pose=(1, 2, 3, 0.1, 0.2, 0.3)).shape == (4, 4)
    for out in (M.forward(*q), M.frames(*q), M.front_center(*q)):
        assert out.dtype == np.float64
    lengths = M.cylinder_lengths(0.1, -0.2, 0.1)
    for x in lengths:
        assert isinstance(x, np.float64) and not isinstance(x, np.ndarray)
    a = M.joint_angles(lengths.steer_right, None, lengths.rear_pitch, lengths.front_pitch)
    for x in a:
        assert isinstance(x, np.float64) and not isinstance(x, np.ndarray)
    np.testing.assert_allclose(M.forward(*q), loop_forward(*q), rtol=0, atol=1e-15)


def test_zero_d_arrays_give_bare_shapes():
    q = tuple(np.float64(x) for x in (0.1, -0.2, 0.05, 0.1))
    assert M.forward(*q).shape == (4, 4)
    assert M.forward(*(np.array(x) for x in q)).shape == (4, 4)
    assert isinstance(M.cylinder_lengths(np.array(0.1), np.array(0.0), np.array(0.1)).rear_pitch, np.float64)


# ---- arrays broadcast ------------------------------------------------------------------------------


def test_column_with_row_broadcasts():
    tr = inside(0, (3, 1), 1)
    phi = inside(1, (4,), 2)
    psi, tf = 0.05, inside(3, (1, 4), 3)
    T = M.forward(tr, phi, psi, tf)
    assert T.shape == (3, 4, 4, 4)
    np.testing.assert_allclose(T, loop_forward(tr, phi, psi, tf), rtol=0, atol=1e-14)
    F = M.frames(tr, phi, psi, tf)
    assert F.shape == (3, 4, 5, 4, 4)
    np.testing.assert_allclose(F, loop_frames(tr, phi, psi, tf), rtol=0, atol=1e-14)
    C = M.front_center(tr, phi, psi, tf)
    assert C.shape == (3, 4, 3)
    np.testing.assert_allclose(C, loop_points(np.zeros(3), tr, phi, psi, tf), rtol=0, atol=1e-14)
    L = M.cylinder_lengths(tr, phi, tf)
    for name, x in zip(L._fields, L):
        assert x.shape == (3, 4), name
    right, left = M.linkage(asmkin.Cylinder.steer_right), M.linkage(asmkin.Cylinder.steer_left)
    for idx in np.ndindex(3, 4):
        s = M.cylinder_lengths(float(tr[idx[0], 0]), float(phi[idx[1]]), float(tf[0, idx[1]]))
        assert (L.steer_right[idx], L.steer_left[idx], L.rear_pitch[idx], L.front_pitch[idx]) == tuple(s)
        assert L.steer_right[idx] == pytest.approx(
            oracles.steer_lengths(oracles.LOCAL_STEER, phi[idx[1]])[0], abs=1e-12
        )
        assert L.steer_left[idx] == left.length(float(phi[idx[1]]))
        assert L.steer_right[idx] == right.length(float(phi[idx[1]]))


def test_rear_pose_broadcasts_as_trailing_six():
    tr = inside(0, (3, 1), 4)
    phi = inside(1, (4,), 5)
    pose = np.array([[0.5, -1.0, 0.2, 0.1, -0.2, 0.3], [1.0, 2.0, -0.5, -0.3, 0.25, -1.0], [0, 0, 0, 0, 0, 0]])[
        :, None, :
    ]
    T = M.forward(tr, phi, 0.0, 0.1, rear_pose=pose)  # pose (3, 1, 6) against (3, 4)
    assert T.shape == (3, 4, 4, 4)
    np.testing.assert_allclose(T, loop_forward(tr, phi, 0.0, 0.1, pose), rtol=0, atol=1e-14)
    one = pose[1, 0]
    T1 = M.forward(tr, phi, 0.0, 0.1, rear_pose=one)  # a single (6,) pose for every element
    np.testing.assert_allclose(T1, loop_forward(tr, phi, 0.0, 0.1, one), rtol=0, atol=1e-14)
    # pose alone sets the shape
    T2 = M.forward(0.0, 0.0, 0.0, 0.0, rear_pose=pose[:, 0, :])
    assert T2.shape == (3, 4, 4)
    for i in range(3):
        np.testing.assert_allclose(
            T2[i], oracles.paper_frames(oracles.LOCAL_CHAIN, (0, 0, 0, 0), pose[i, 0])[4], atol=1e-13
        )
    F = M.frames(tr, phi, 0.0, 0.1, rear_pose=pose)
    assert F.shape == (3, 4, 5, 4, 4)
    np.testing.assert_allclose(F[..., 4, :, :], T, rtol=0, atol=0)


def test_points_broadcast_as_trailing_three():
    tr = inside(0, (3, 1), 6)
    phi = inside(1, (4,), 7)
    points = np.array([[0.3, 0.0, 0.1], [-0.2, 0.1, 0.0]]).reshape(2, 1, 1, 3)
    P = M.point_in_rear(points, tr, phi, 0.0, 0.0)
    assert P.shape == (2, 3, 4, 3)
    np.testing.assert_allclose(P, loop_points(points, tr, phi, 0.0, 0.0), rtol=0, atol=1e-14)
    pose = np.array([0.5, -1.0, 0.2, 0.1, -0.2, 0.3])
    W = M.point_in_world(points, tr, phi, 0.0, 0.0, rear_pose=pose)
    assert W.shape == (2, 3, 4, 3)
    np.testing.assert_allclose(W, loop_points(points, tr, phi, 0.0, 0.0, pose), rtol=0, atol=1e-14)
    # many points, one configuration
    pts = np.arange(15.0).reshape(5, 3) / 10
    assert M.point_in_rear(pts, 0.1, 0.0, 0.0, 0.0).shape == (5, 3)


def test_joint_angles_broadcast():
    phi = inside(1, (2, 3), 8)
    L = M.cylinder_lengths(0.0, phi, 0.0)
    out = M.joint_angles(
        steer_right=L.steer_right, steer_left=L.steer_left, rear_pitch=np.full((4,), float(L.rear_pitch[0, 0]))
    )
    assert out.phi.shape == (2, 3) and out.theta_r.shape == (4,) and out.theta_f is None
    np.testing.assert_allclose(out.phi, phi, atol=1e-9)
    # steer_right (2, 3) against steer_left (3,): the right of each row with the same left row
    out = M.joint_angles(steer_right=L.steer_right[:1], steer_left=L.steer_left[0])
    assert out.phi.shape == (1, 3)


shapes4 = hnp.mutually_broadcastable_shapes(num_shapes=4, min_dims=0, max_dims=3, max_side=3)


@given(shapes4, st.integers(0, 2**32 - 1))
def test_any_broadcast_matches_the_scalar_loop(shapes, seed):
    args = [inside(i, s, seed + i) for i, s in enumerate(shapes.input_shapes)]
    T = M.forward(*args)
    assert T.shape == (*shapes.result_shape, 4, 4)
    np.testing.assert_allclose(T, loop_forward(*args), rtol=0, atol=1e-14)
    C = M.front_center(*args)
    assert C.shape == (*shapes.result_shape, 3)
    np.testing.assert_allclose(C, T[..., :3, 3], rtol=0, atol=1e-14)


# ---- dtypes -----------------------------------------------------------------------------------------


@pytest.mark.parametrize("dtype", [np.int8, np.int32, np.int64, np.uint16])
def test_integer_dtypes_are_promoted(dtype):
    zeros = np.zeros(3, dtype=dtype)
    np.testing.assert_array_equal(M.forward(zeros, zeros, zeros, zeros), M.forward(*(np.zeros(3),) * 4))
    np.testing.assert_array_equal(M.forward(0, 0, 0, 0), M.forward(0.0, 0.0, 0.0, 0.0))
    pts = np.array([[1, 0, 0], [0, 2, 0]], dtype=dtype)
    np.testing.assert_array_equal(
        M.point_in_rear(pts, 0.0, 0.1, 0.0, 0.0), M.point_in_rear(pts.astype(float), 0.0, 0.1, 0.0, 0.0)
    )
    pose = np.array([1, 2, 3, 0, 0, 0], dtype=dtype)
    np.testing.assert_array_equal(
        M.forward(0.0, 0.0, 0.0, 0.0, rear_pose=pose), M.forward(0.0, 0.0, 0.0, 0.0, rear_pose=pose.astype(float))
    )
    l1, l2, l3, l4 = oracles.LOCAL_CHAIN
    np.testing.assert_allclose(
        M.forward(0.0, 0.0, 0.0, 0.0, rear_pose=pose)[:3, 3], [1 + l1 + l2 + l3 + l4, 2, 3], atol=1e-15
    )


def test_lists_and_tuples_are_arrays():
    phi = [0.0, 0.1, -0.1]
    np.testing.assert_array_equal(M.forward(0.0, phi, 0.0, 0.0), M.forward(0.0, np.array(phi), 0.0, 0.0))
    np.testing.assert_array_equal(
        M.front_center((0.0, 0.1), 0.0, 0.0, 0.0), M.front_center(np.array([0.0, 0.1]), 0.0, 0.0, 0.0)
    )


# ---- shape errors ------------------------------------------------------------------------------


def test_shapes_that_do_not_broadcast_name_the_arguments():
    # The messages of the batch methods and cylinder_lengths are matched in test_errors_table.py (P-38).
    with pytest.raises(ValueError) as info:
        M.joint_angles(steer_right=np.full(3, 0.17), steer_left=np.full(2, 0.17))
    assert "steer_right" in str(info.value) and "steer_left" in str(info.value)
