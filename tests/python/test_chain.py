"""chain.hpp: eqs. (2)-(6), frames, forward and the point maps against the printed matrices,
scipy rotations and hand-computed configurations."""

import math

import asmkin
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracles import eq2, eq3, eq4, eq5, paper_frames, scipy_forward

angle = st.floats(-math.pi, math.pi, allow_nan=False)
length = st.floats(0.01, 2.0, allow_nan=False)
coord = st.floats(-5, 5, allow_nan=False)
lengths_st = st.tuples(length, length, length, length)
joints_st = st.tuples(angle, angle, angle, angle)
pose_st = st.tuples(coord, coord, coord, angle, angle, angle)

L = (0.55, 0.11, 0.17, 0.62)


def chain(ls=L):
    return asmkin.ChainLengths(*ls)


def joints(q):
    return asmkin.JointAngles(*q)


@pytest.mark.parametrize(
    "fn, printed",
    [(asmkin.T_1_2, eq2), (asmkin.T_2_3, eq3), (asmkin.T_3_4, eq4), (asmkin.T_4_5, eq5)],
    ids=["eq2", "eq3", "eq4", "eq5"],
)
@pytest.mark.parametrize("t", [0.0, 0.4, -0.9, 2.5])
def test_link_transforms_match_printed_matrices(fn, printed, t):
    np.testing.assert_allclose(fn(0.37, t), printed(0.37, t), rtol=0, atol=1e-15)


def test_T_4_5_rotates_before_translating():
    # Eq. (5): Rot(y, theta_f) Trans(l4, 0, 0): O5 sits at l4 along the *rotated* x axis.
    T = asmkin.T_4_5(2.0, math.pi / 2)
    np.testing.assert_allclose(T[:3, 3], [0, 0, -2.0], atol=1e-15)
    # whereas eq. (2) translates first: O2 at l1 along x whatever theta_r.
    np.testing.assert_allclose(asmkin.T_1_2(2.0, math.pi / 2)[:3, 3], [2.0, 0, 0], atol=0)


# Hand-computed centres of the front unit, l = (l1, l2, l3, l4).
l1, l2, l3, l4 = L
HAND = [
    ((0, 0, 0, 0), (l1 + l2 + l3 + l4, 0, 0)),
    ((0, math.pi / 2, 0, 0), (l1 + l2, l3 + l4, 0)),  # steer left a quarter turn
    ((0, -math.pi / 2, 0, 0), (l1 + l2, -(l3 + l4), 0)),
    ((math.pi / 2, 0, 0, 0), (l1, 0, -(l2 + l3 + l4))),  # Rot(y, pi/2): x -> -z
    ((0, 0, 0, math.pi / 2), (l1 + l2 + l3, 0, -l4)),
    ((0, 0, 1.0, 0), (l1 + l2 + l3 + l4, 0, 0)),  # roll about the chain axis moves nothing
    ((0, math.pi / 2, math.pi / 2, math.pi / 2), (l1 + l2 - l4, l3, 0)),  # Ry: x -> -z, Rx: -z -> y, Rz: y -> -x
]


@pytest.mark.parametrize("q, expected", HAND)
def test_front_center_by_hand(q, expected):
    np.testing.assert_allclose(asmkin.front_center(chain(), joints(q)), expected, atol=1e-15)
    np.testing.assert_allclose(asmkin.forward(chain(), joints(q))[:3, 3], expected, atol=1e-15)


@given(lengths_st, joints_st, pose_st)
def test_frames_match_printed_product(ls, q, pose):
    F = asmkin.frames(chain(ls), joints(q), asmkin.RearPose(*pose))
    assert F.shape == (5, 4, 4)
    np.testing.assert_allclose(F, paper_frames(ls, q, pose), rtol=0, atol=1e-12)


@given(lengths_st, joints_st, pose_st)
def test_frames_compose(ls, q, pose):
    F = asmkin.frames(chain(ls), joints(q), pose)
    links = [
        asmkin.T_1_2(ls[0], q[0]),
        asmkin.T_2_3(ls[1], q[1]),
        asmkin.T_3_4(ls[2], q[2]),
        asmkin.T_4_5(ls[3], q[3]),
    ]
    np.testing.assert_allclose(F[0], asmkin.T_0_1(pose), rtol=0, atol=0)
    for i in range(1, 5):
        np.testing.assert_allclose(F[i], F[i - 1] @ links[i - 1], rtol=0, atol=1e-13)
    np.testing.assert_array_equal(asmkin.forward(chain(ls), joints(q), pose), F[4])


@given(lengths_st, joints_st, pose_st)
def test_forward_matches_scipy_formulation(ls, q, pose):
    pytest.importorskip("scipy")
    T = asmkin.forward(chain(ls), joints(q), asmkin.RearPose(*pose))
    np.testing.assert_allclose(T, scipy_forward(ls, q, pose), rtol=0, atol=1e-12)


@given(lengths_st, joints_st, st.tuples(coord, coord, coord), pose_st)
def test_point_maps_match_printed_product(ls, q, p, pose):
    F = paper_frames(ls, q, pose)
    T15 = np.linalg.inv(F[0]) @ F[4]
    ph = np.array([*p, 1.0])
    np.testing.assert_allclose(asmkin.point_in_rear(chain(ls), joints(q), p), (T15 @ ph)[:3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(
        asmkin.point_in_world(chain(ls), joints(q), p, pose), (F[4] @ ph)[:3], rtol=0, atol=1e-11
    )
    np.testing.assert_allclose(asmkin.front_center(chain(ls), joints(q)), T15[:3, 3], rtol=0, atol=1e-12)


def test_point_in_world_without_pose_is_point_in_rear():
    q = joints((0.1, -0.2, 0.3, -0.4))
    p = (0.3, -0.2, 0.1)
    np.testing.assert_array_equal(asmkin.point_in_world(chain(), q, p), asmkin.point_in_rear(chain(), q, p))


def test_frames_default_pose_is_identity():
    F = asmkin.frames(chain(), joints((0.1, 0.2, 0.3, 0.4)))
    np.testing.assert_array_equal(F[0], np.eye(4))


def test_point_in_rear_rejects_non_finite_point():
    with pytest.raises(ValueError, match=r"point\[1\]"):
        asmkin.point_in_rear(chain(), joints((0, 0, 0, 0)), (0.0, math.nan, 0.0))


def test_forward_rejects_non_finite_pose():
    with pytest.raises(ValueError, match="theta1"):
        asmkin.forward(chain(), joints((0, 0, 0, 0)), asmkin.RearPose(theta1=math.inf))
