"""transforms.hpp through Python: Rot, Trans and 0T1 (section 3, eq. (1)) against the printed matrices and
scipy, and what the binding converts (an Axis or its letter, a pose as a sequence or None). The hand values
and the printed expansion of eq. (1) are asserted in tests/cpp/test_transforms.cpp, the error messages in
test_errors_table.py (P-1 to P-8)."""

import math

import asmkin
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracles import Rot, Trans

angle = st.floats(-2 * math.pi, 2 * math.pi, allow_nan=False)
coord = st.floats(-10, 10, allow_nan=False)


@pytest.mark.parametrize("axis", ["x", "y", "z"])
@pytest.mark.parametrize("t", [0.0, 0.3, -1.2, math.pi / 2, math.pi])
def test_rot_matches_printed_matrices(axis, t):
    np.testing.assert_allclose(asmkin.rot(axis, t), Rot(axis, t), rtol=0, atol=1e-15)
    np.testing.assert_allclose(asmkin.rot(getattr(asmkin.Axis, axis), t), Rot(axis, t), rtol=0, atol=1e-15)


def test_rot_returns_float64_4x4():
    R = asmkin.rot("x", 0.1)
    assert isinstance(R, np.ndarray) and R.shape == (4, 4) and R.dtype == np.float64


def test_trans_by_hand():
    T = asmkin.trans(1.5, -2.0, 0.25)
    expected = np.eye(4)
    expected[:3, 3] = [1.5, -2.0, 0.25]
    np.testing.assert_array_equal(T, expected)
    np.testing.assert_array_equal(T, Trans(1.5, -2.0, 0.25))


@given(coord, coord, coord, angle, angle, angle)
def test_T_0_1_matches_scipy_zyx_euler(x1, y1, z1, psi1, theta1, phi1):
    Rotation = pytest.importorskip("scipy.spatial.transform").Rotation
    T = asmkin.T_0_1((x1, y1, z1, psi1, theta1, phi1))  # a plain sequence is accepted too
    np.testing.assert_allclose(T[:3, :3], Rotation.from_euler("ZYX", [phi1, theta1, psi1]).as_matrix(), atol=1e-13)
    np.testing.assert_array_equal(T[:3, 3], [x1, y1, z1])
    np.testing.assert_array_equal(T[3], [0, 0, 0, 1])


def test_T_0_1_of_no_pose_is_the_identity():
    np.testing.assert_array_equal(asmkin.T_0_1(asmkin.RearPose()), np.eye(4))
    np.testing.assert_array_equal(asmkin.T_0_1(None), np.eye(4))
