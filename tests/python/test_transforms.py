"""transforms.hpp: Rot, Trans and 0T1 (section 3, eq. (1)) against the printed matrices and scipy."""

import math

import asmkin
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracles import Rot, Trans, eq1_expanded

angle = st.floats(-2 * math.pi, 2 * math.pi, allow_nan=False)
coord = st.floats(-10, 10, allow_nan=False)


@pytest.mark.parametrize("axis", ["x", "y", "z"])
@pytest.mark.parametrize("t", [0.0, 0.3, -1.2, math.pi / 2, math.pi])
def test_rot_matches_printed_matrices(axis, t):
    np.testing.assert_allclose(asmkin.rot(axis, t), Rot(axis, t), rtol=0, atol=1e-15)
    np.testing.assert_allclose(asmkin.rot(getattr(asmkin.Axis, axis), t), Rot(axis, t), rtol=0, atol=1e-15)


def test_rot_by_hand():
    # Rot(z, pi/2) maps x to y; Rot(y, pi/2) maps x to -z; Rot(x, pi/2) maps y to z.
    ex, ey = np.array([1.0, 0, 0, 0]), np.array([0, 1.0, 0, 0])
    np.testing.assert_allclose(asmkin.rot("z", math.pi / 2) @ ex, [0, 1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(asmkin.rot("y", math.pi / 2) @ ex, [0, 0, -1, 0], atol=1e-15)
    np.testing.assert_allclose(asmkin.rot("x", math.pi / 2) @ ey, [0, 0, 1, 0], atol=1e-15)


def test_rot_returns_float64_4x4():
    R = asmkin.rot("x", 0.1)
    assert isinstance(R, np.ndarray) and R.shape == (4, 4) and R.dtype == np.float64


def test_trans_by_hand():
    T = asmkin.trans(1.5, -2.0, 0.25)
    expected = np.eye(4)
    expected[:3, 3] = [1.5, -2.0, 0.25]
    np.testing.assert_array_equal(T, expected)
    np.testing.assert_array_equal(T, Trans(1.5, -2.0, 0.25))


@given(angle, angle, st.sampled_from("xyz"))
def test_rot_composes_about_one_axis(a, b, axis):
    np.testing.assert_allclose(asmkin.rot(axis, a) @ asmkin.rot(axis, b), Rot(axis, a + b), atol=1e-12)


@given(coord, coord, coord, angle, angle, angle)
def test_T_0_1_is_eq1_both_forms(x1, y1, z1, psi1, theta1, phi1):
    T = asmkin.T_0_1(asmkin.RearPose(x1, y1, z1, psi1, theta1, phi1))
    # the printed expansion, element by element
    np.testing.assert_allclose(T, eq1_expanded(x1, y1, z1, psi1, theta1, phi1), rtol=0, atol=1e-13)
    # the printed product Trans Rot(z) Rot(y) Rot(x)
    product = Trans(x1, y1, z1) @ Rot("z", phi1) @ Rot("y", theta1) @ Rot("x", psi1)
    np.testing.assert_allclose(T, product, rtol=0, atol=1e-13)


@given(coord, coord, coord, angle, angle, angle)
def test_T_0_1_matches_scipy_zyx_euler(x1, y1, z1, psi1, theta1, phi1):
    Rotation = pytest.importorskip("scipy.spatial.transform").Rotation
    T = asmkin.T_0_1((x1, y1, z1, psi1, theta1, phi1))  # a plain sequence is accepted too
    np.testing.assert_allclose(T[:3, :3], Rotation.from_euler("ZYX", [phi1, theta1, psi1]).as_matrix(), atol=1e-13)
    np.testing.assert_array_equal(T[:3, 3], [x1, y1, z1])
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])


def test_T_0_1_by_hand():
    # yaw pi/2 only: x1 axis along y0
    T = asmkin.T_0_1(asmkin.RearPose(phi1=math.pi / 2, x1=1.0))
    np.testing.assert_allclose(T[:3, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(T[:3, 3], [1, 0, 0], atol=0)
    # zero pose is the identity
    np.testing.assert_array_equal(asmkin.T_0_1(asmkin.RearPose()), np.eye(4))
    np.testing.assert_array_equal(asmkin.T_0_1(None), np.eye(4))


@given(coord, coord, coord, angle, angle, angle)
def test_T_0_1_is_a_rigid_motion(x1, y1, z1, psi1, theta1, phi1):
    R = asmkin.T_0_1(asmkin.RearPose(x1, y1, z1, psi1, theta1, phi1))[:3, :3]
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-13)
    assert abs(np.linalg.det(R) - 1) < 1e-13


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_rot_trans_reject_non_finite(bad):
    with pytest.raises(ValueError, match="angle"):
        asmkin.rot("x", bad)
    for i, name in enumerate("xyz"):
        args = [0.0, 0.0, 0.0]
        args[i] = bad
        with pytest.raises(ValueError, match=f"^{name} ="):
            asmkin.trans(*args)


def test_rot_rejects_unknown_axis():
    with pytest.raises(ValueError, match="axis"):
        asmkin.rot("w", 0.1)
    with pytest.raises(ValueError, match="axis"):
        asmkin.rot(3, 0.1)


@pytest.mark.parametrize("field", ["x1", "y1", "z1", "psi1", "theta1", "phi1"])
def test_T_0_1_rejects_non_finite_pose(field):
    with pytest.raises(ValueError, match=f"rear_pose.{field}"):
        asmkin.T_0_1(asmkin.RearPose(**{field: math.nan}))


def test_T_0_1_rejects_a_pose_of_the_wrong_length():
    with pytest.raises(ValueError, match="rear_pose"):
        asmkin.T_0_1((0.0, 0.0, 0.0))
