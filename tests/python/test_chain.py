"""chain.hpp through Python: frames, forward and the point maps against the printed matrices and scipy
rotations, with the pose given as a RearPose, a sequence or not at all. The printed matrices of eqs. (2)-(5)
one by one and the hand-computed configurations are asserted in tests/cpp/test_chain.cpp and
tests/cpp/test_transforms.cpp."""

import math

import asmkin
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from oracles import paper_frames, scipy_forward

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


@given(lengths_st, joints_st, pose_st)
def test_frames_compose(ls, q, pose):
    F = asmkin.frames(chain(ls), joints(q), pose)
    assert F.shape == (5, 4, 4)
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
